# SPDX-License-Identifier: BSD-3-Clause
"""Run inside the real ParaView client (paraview --script=...) by test_gui_window.py:
loads the plugin, opens the sample recording, applies Jitter Correction, colours the
skeleton by ArtifactType at a pose with a twitch, saves a screenshot, counts the reader's
executions, and writes what it found to the result file. Arguments come through the environment (the client's own
command line is ParaView's)."""
import json
import os

result = {"errors": []}
try:
    from paraview import servermanager
    import paraview.simple as simple
    from paraview.simple import (ColorBy, GetActiveViewOrCreate, LoadPlugin, Render, ResetCamera,
                                 SaveScreenshot, Show)
    LoadPlugin(os.environ["JITTER_PLUGIN"], ns=vars(simple))
    reader = simple.JointSequenceReader(FileName=os.environ["JITTER_SAMPLE"])
    runs = []
    reader.GetClientSideObject().AddObserver("StartEvent", lambda *_: runs.append(1))
    corrector = simple.JitterCorrection(Input=reader)
    pose = reader.TimestepValues[95]  # the head twitches here
    corrector.UpdatePipeline(pose)
    data = servermanager.Fetch(corrector)
    field = data.GetFieldData()
    result["counts"] = [field.GetArray(name).GetValue(0) for name in
                        ("NumberOfJumps", "NumberOfTwitches", "NumberOfCorrectedPoints")]
    result["lines"] = data.GetNumberOfLines()
    labels = data.GetPointData().GetArray("ArtifactType")
    result["labels"] = [int(labels.GetValue(i)) for i in range(labels.GetNumberOfTuples())]
    prototype = servermanager.ProxyManager().SMProxyManager.GetPrototypeProxy(
        "filters", "JitterCorrection")
    result["menu"] = prototype.GetHints().FindNestedElementByName("ShowInMenu").GetAttribute("category")
    result["groups"] = [corrector.SMProxy.GetPropertyGroup(i).GetXMLLabel()
                        for i in range(corrector.SMProxy.GetNumberOfPropertyGroups())]
    view = GetActiveViewOrCreate("RenderView")
    result["reader_point_size"] = Show(reader, view).PointSize
    simple.Hide(reader, view)
    display = Show(corrector, view)
    # What ParaView does by default with the plugin's output: no styling here.
    result["point_size"] = display.PointSize
    ColorBy(display, ("POINTS", "ArtifactType"))
    lut = simple.GetColorTransferFunction("ArtifactType")
    result["categorical"] = lut.InterpretValuesAsCategories
    result["annotations"] = list(lut.Annotations)
    result["colours"] = list(lut.IndexedColors)
    display.SetScalarBarVisibility(view, True)
    view.ViewTime = pose
    ResetCamera()
    Render()
    SaveScreenshot(os.environ["JITTER_SCREENSHOT"], view, ImageResolution=[900, 600])
    # Shown, played to the last pose and back: the whole recording came with one read.
    for time in (reader.TimestepValues[-1], reader.TimestepValues[0]):
        view.ViewTime = time
        Render()
    result["reader_executions"] = len(runs)
except BaseException as error:  # reported to the test, which fails on it
    result["errors"].append(repr(error))
finally:
    with open(os.environ["JITTER_RESULT"], "w") as handle:
        json.dump(result, handle)
    os._exit(0)  # leave the client at once, whatever happened: the test has what it needs
