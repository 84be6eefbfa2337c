# SPDX-License-Identifier: BSD-3-Clause
"""Run inside the real ParaView client (paraview --script=...) by test_gui_window.py:
loads the plugin, opens the sample recording, applies Jitter Correction, colours the
skeleton by ArtifactType at a pose with a twitch, saves a screenshot, counts the reader's
executions; sees the stages' progress texts reach the session's progress handler (what the
progress bar shows), stops a correction half way, keeps the input positions beside the
corrected ones, saves a state and the corrected recording; and writes what it found to the
result file. Arguments come through the environment (the client's own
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

    # Progress as the client's progress bar gets it: from the session's handler, which
    # passes on one report per 10 ms at most (the filter is slowed down to see each).
    import time
    algorithm = corrector.GetClientSideObject()
    handler = servermanager.ActiveConnection.Session.GetProgressHandler()
    handler.SetProgressInterval(0.01)
    texts = []
    watching = handler.AddObserver("ProgressEvent",
                                   lambda h, _: texts.append(h.GetLastProgressText()))
    slowing = algorithm.AddObserver("ProgressEvent", lambda *_: time.sleep(0.02))
    corrector.VelocityThreshold = 0.9
    corrector.UpdatePipeline(pose)
    handler.RemoveObserver(watching)
    result["progress_texts"] = sorted(set(texts))

    # Stopped half way by an observer (as an abort does): empty, then whole on the next
    # update.
    stops = []

    def stop_at_half(caller, _event):
        if not stops and caller.GetProgressText() == "Correcting jitter" and \
                caller.GetProgress() >= 0.5:
            stops.append(1)
            caller.SetAbortExecute(1)

    stopping = algorithm.AddObserver("ProgressEvent", stop_at_half)
    corrector.VelocityThreshold = 1.0
    corrector.UpdatePipeline(pose)
    result["stopped_points"] = algorithm.GetOutputDataObject(0).GetNumberOfPoints()
    algorithm.RemoveObserver(stopping)
    algorithm.RemoveObserver(slowing)
    corrector.UpdatePipeline(pose)
    again = servermanager.Fetch(corrector)
    result["points_after_stop"] = again.GetNumberOfPoints()
    result["counts_after_stop"] = [again.GetFieldData().GetArray(name).GetValue(0) for name in
                                   ("NumberOfJumps", "NumberOfTwitches",
                                    "NumberOfCorrectedPoints")]

    # Before and after in one dataset.
    corrector.KeepInputPositions = 1
    corrector.UpdatePipeline(pose)
    both = servermanager.Fetch(corrector)
    before = both.GetPointData().GetArray("InputPosition")
    result["input_positions"] = [list(before.GetTuple3(i))
                                 for i in range(before.GetNumberOfTuples())] if before else None
    reader.UpdatePipeline(pose)
    read = servermanager.Fetch(reader)
    result["read_positions"] = [list(read.GetPoint(i)) for i in range(read.GetNumberOfPoints())]

    # A state of the reader and the filter with properties of its own, for a new client to
    # load; and what this client saves from it.
    corrector.WindowUnit = "Seconds"
    corrector.Window = 0.2
    corrector.InterpolationMethod = "Cubic"
    corrector.CorrectJumps = 0
    simple.SaveData(os.environ["JITTER_SAVED"], proxy=corrector)
    simple.SaveState(os.environ["JITTER_STATE"])

    # Kinect frames: the file dialog lists a numbered series as one entry, and opening it
    # passes every file of it to the reader, which reads them as one recording.
    import tempfile
    from paraview.modules.vtkRemotingCore import vtkPVFileInformation, vtkPVFileInformationHelper
    frames = tempfile.mkdtemp(prefix="jitter-gui-frames-")
    for i in range(12):
        frame = {"FrameID": i, "Timestamp": 637641867152956553 + 333333 * i, "Bodies": [
            {"Joints": [{"JointType": "Head", "TrackingState": "Inferred" if i == 3 else "Tracked",
                         "Position": {"X": 0.1 * i, "Y": 0.5, "Z": 2.0}}]}]}
        with open(os.path.join(frames, "frame_%d.json" % i), "wb") as handle:
            handle.write(json.dumps(frame).encode("utf-16-le"))
    helper = vtkPVFileInformationHelper()
    helper.SetPath(frames)
    helper.SetDirectoryListing(1)
    helper.SetGroupFileSequences(1)
    listing = vtkPVFileInformation()
    listing.CopyFromObject(helper)
    entries = [listing.GetContents().GetItemAsObject(i)
               for i in range(listing.GetContents().GetNumberOfItems())]
    result["dialog_entries"] = [(e.GetName(), e.GetType() == vtkPVFileInformation.FILE_GROUP)
                                for e in entries]
    group = [e.GetContents().GetItemAsObject(i).GetFullPath()
             for e in entries for i in range(e.GetContents().GetNumberOfItems())]
    series = simple.OpenDataFile(group)
    series_runs = []
    series.GetClientSideObject().AddObserver("StartEvent", lambda *_: series_runs.append(1))
    series.UpdatePipeline(series.TimestepValues[3])
    result["series_reader"] = series.GetXMLName()
    result["series_poses"] = len(series.TimestepValues)
    states = series.PointData["TrackingState"]
    result["series_tracking"] = list(states.GetRange()) if states else None
    result["series_executions"] = len(series_runs)
    import shutil
    simple.Delete(series)
    shutil.rmtree(frames)
except BaseException as error:  # reported to the test, which fails on it
    result["errors"].append(repr(error))
finally:
    with open(os.environ["JITTER_RESULT"], "w") as handle:
        json.dump(result, handle)
    os._exit(0)  # leave the client at once, whatever happened: the test has what it needs
