# SPDX-License-Identifier: BSD-3-Clause
"""Pictures of a correction, rendered by ParaView: for one joint of a recording,

- <OUT>/trajectory.png: a line chart of one coordinate of the joint (or its speed) over
  time, the input in grey and the corrected trajectory in blue, with the input samples
  that were corrected marked in red;
- <OUT>/skeleton.png: the skeleton in 3D at a pose where that joint was corrected: the
  input in dark grey, the corrected skeleton coloured by ArtifactType, with its legend;
- <OUT>/speed-percentiles.png: the filter's Speed Percentiles output in a line chart, every
  joint's 50th to 99.9th percentile and maximum speed beside its velocity threshold;
- <OUT>/before-after.png: ParaView's own Plot Selection Over Time of the joint, the filter
  run with Keep Input Positions: the InputPosition and the corrected point coordinate of
  the chosen axis in one chart, as a user gets it in the client.

    xvfb-run -a pvpython Utilities/make_pictures.py --plugin PLUGIN [--recording FILE]
        [--joint NAME] [--axis X|Y|Z|speed] [--pose N] [--out FOLDER]

Defaults: the committed sample recording, its Head joint, the Y axis, the first pose where
the joint was corrected, and Documentation/Images. The filter runs with its default
properties. `bash Utilities/make-pictures.sh` makes the README's pictures with this.
"""
import argparse
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
AXES = {"x": 0, "y": 1, "z": 2}
INPUT_GREY = [0.55, 0.55, 0.55]
CORRECTED_BLUE = [0.0, 0.45, 0.70]
ARTIFACT_RED = [0.84, 0.22, 0.0]
INPUT_SHADOW = [0.12, 0.12, 0.14]  # the input skeleton, behind the corrected one


def parse_arguments(argv):
    parser = argparse.ArgumentParser(prog="pvpython make_pictures.py", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--plugin", required=True, help="the JitterCorrection plugin")
    parser.add_argument("--recording",
                        default=os.path.join(ROOT, "Testing", "Data", "sample_recording.tsv"))
    parser.add_argument("--joint", default="Head")
    parser.add_argument("--axis", default="y", type=str.lower, choices=["x", "y", "z", "speed"])
    parser.add_argument("--pose", type=int, help="pose of the 3D view (default: the first "
                        "pose where the joint was corrected)")
    parser.add_argument("--out", default=os.path.join(ROOT, "Documentation", "Images"))
    return parser.parse_args(argv)


def over_time(simple, servermanager, source, joint_index):
    """Every time step of one point of `source`, as a table (one row per pose)."""
    selection = simple.IDSelectionSource(IDs=[0, joint_index], FieldType="POINT")
    extract = simple.PlotSelectionOverTime(Input=source, Selection=selection,
                                           OnlyReportSelectionStatistics=0)
    extract.UpdatePipeline()
    table = servermanager.Fetch(extract).GetBlock(0)
    for proxy in (extract, selection):
        simple.Delete(proxy)
    return table


def column(table, name):
    array = table.GetColumnByName(name)
    if array is None:
        raise SystemExit("make_pictures: the output has no column %s" % name)
    return array


def series(table, axis, metres_per_unit):
    """Times and the chosen coordinate (m) or speed (m/s) of the joint, NaN where missing."""
    times = column(table, "Time")
    points = column(table, "Point Coordinates")
    t = [times.GetValue(i) for i in range(times.GetNumberOfTuples())]
    xyz = [points.GetTuple3(i) for i in range(points.GetNumberOfTuples())]
    if axis != "speed":
        return t, [p[AXES[axis]] * metres_per_unit for p in xyz]
    speeds = [0.0]
    for i in range(1, len(t)):
        step = math.dist(xyz[i], xyz[i - 1]) * metres_per_unit
        speeds.append(step / (t[i] - t[i - 1]))
    return t, speeds


def chart_table(times, raw, corrected, labels):
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    from vtkmodules.vtkCommonDataModel import vtkTable
    table = vtkTable()
    for name, values in (("time", times), ("input", raw), ("corrected", corrected),
                         ("corrected samples (input)",
                          [v if label else float("nan") for v, label in zip(raw, labels)])):
        array = vtkDoubleArray()
        array.SetName(name)
        for v in values:
            array.InsertNextValue(v)
        table.AddColumn(array)
    return table


def main(argv):
    options = parse_arguments(argv)
    from paraview import servermanager, simple
    simple.LoadPlugin(options.plugin, ns=vars(simple))
    os.makedirs(options.out, exist_ok=True)

    reader = simple.JointSequenceReader(FileName=options.recording)
    corrector = simple.JitterCorrection(Input=reader)
    times = list(reader.TimestepValues)
    corrector.UpdatePipeline(times[0])
    first = servermanager.Fetch(corrector)
    names = first.GetPointData().GetAbstractArray("JointName")
    joints = [names.GetValue(j) for j in range(names.GetNumberOfValues())]
    if options.joint not in joints:
        raise SystemExit("make_pictures: no joint %s in %s (joints: %s)"
                         % (options.joint, options.recording, ", ".join(joints)))
    joint = joints.index(options.joint)
    unit = first.GetFieldData().GetAbstractArray("LengthUnit")
    metres_per_unit = {"m": 1.0, "cm": 0.01, "mm": 0.001}.get(unit.GetValue(0) if unit else "m")

    raw_table = over_time(simple, servermanager, reader, joint)
    corrected_table = over_time(simple, servermanager, corrector, joint)
    labels_array = column(corrected_table, "ArtifactType")
    labels = [int(labels_array.GetValue(i)) for i in range(labels_array.GetNumberOfTuples())]
    t, raw = series(raw_table, options.axis, metres_per_unit)
    _, corrected = series(corrected_table, options.axis, metres_per_unit)

    # The line chart.
    producer = simple.TrivialProducer()
    producer.GetClientSideObject().SetOutput(chart_table(t, raw, corrected, labels))
    chart = simple.CreateView("XYChartView")
    chart.ViewSize = [1000, 420]
    quantity = "speed (m/s)" if options.axis == "speed" else "%s (m)" % options.axis.upper()
    chart.ChartTitle = "%s, %s: input and corrected" % (options.joint, quantity)
    chart.BottomAxisTitle = "time (s)"
    chart.LeftAxisTitle = quantity
    chart.LegendLocation = "TopRight"
    line = simple.Show(producer, chart)
    line.UseIndexForXAxis = 0
    line.XArrayName = "time"
    marked = "corrected samples (input)"
    line.SeriesVisibility = ["input", "corrected", marked]
    line.SeriesColor = (["input"] + [str(c) for c in INPUT_GREY] +
                        ["corrected"] + [str(c) for c in CORRECTED_BLUE] +
                        [marked] + [str(c) for c in ARTIFACT_RED])
    line.SeriesLineThickness = ["input", "2", "corrected", "2", marked, "1"]
    line.SeriesLineStyle = ["input", "1", "corrected", "1", marked, "0"]
    line.SeriesMarkerStyle = ["input", "0", "corrected", "0", marked, "4"]
    line.SeriesMarkerSize = [marked, "9"]
    simple.Render(chart)
    trajectory = os.path.join(options.out, "trajectory.png")
    simple.SaveScreenshot(trajectory, chart, ImageResolution=[1000, 420])

    # The skeleton at a corrected pose.
    pose = options.pose
    if pose is None:
        pose = next((p for p, label in enumerate(labels) if label in (1, 2)), 0)
    if not 0 <= pose < len(times):
        raise SystemExit("make_pictures: --pose must be in 0..%d" % (len(times) - 1))
    view = simple.CreateView("RenderView")
    view.ViewSize = [700, 600]
    view.ViewTime = times[pose]
    view.OrientationAxesVisibility = 0
    ghost = simple.Show(reader, view)
    simple.ColorBy(ghost, ("POINTS", None))
    ghost.DiffuseColor = INPUT_SHADOW
    ghost.AmbientColor = INPUT_SHADOW
    ghost.LineWidth = 2.0
    ghost.PointSize = 7.0
    ghost.RenderPointsAsSpheres = 1
    ghost.Position = [0.0, 0.0, 0.05]  # just behind, so that where both agree it stays hidden
    skeleton = simple.Show(corrector, view)  # coloured by ArtifactType, as in ParaView
    simple.ColorBy(skeleton, ("POINTS", "ArtifactType"))
    skeleton.SetScalarBarVisibility(view, True)
    bar = simple.GetScalarBar(simple.GetColorTransferFunction("ArtifactType"), view)
    bar.Title = "ArtifactType"
    bar.ComponentTitle = ""
    text = simple.Text(Text="%s at pose %d (t = %.3f s): input dark, corrected coloured"
                       % (os.path.basename(options.recording), pose, times[pose]))
    caption = simple.Show(text, view)
    caption.FontSize = 14
    caption.WindowLocation = "Upper Center"
    view.CameraPosition = [0, 0, -10]  # Kinect looks along +z: face the subject
    view.CameraViewUp = [0, 1, 0]
    simple.ResetCamera(view)
    simple.Render(view)
    picture = os.path.join(options.out, "skeleton.png")
    simple.SaveScreenshot(picture, view, ImageResolution=[700, 600])
    print(trajectory)
    print(picture)
    print(speed_chart(simple, corrector, joints, options.out))
    print(before_after_chart(simple, reader, joint, options))


def before_after_chart(simple, reader, joint, options):
    """Before and after in one view, the way the README tells users to get it: Keep Input
    Positions on, the joint selected, Filters > Data Analysis > Plot Selection Over Time,
    the two arrays' components shown in its line chart."""
    axis = "Y" if options.axis == "speed" else options.axis.upper()
    corrector = simple.JitterCorrection(Input=reader, KeepInputPositions=1)
    selection = simple.IDSelectionSource(IDs=[0, joint], FieldType="POINT")
    plot = simple.PlotSelectionOverTime(Input=corrector, Selection=selection,
                                        OnlyReportSelectionStatistics=0)
    chart = simple.CreateView("XYChartView")
    chart.ViewSize = [1000, 420]
    chart.ChartTitle = "%s, %s: Plot Selection Over Time with Keep Input Positions" % (
        options.joint, axis)
    chart.BottomAxisTitle = "time (s)"
    chart.LeftAxisTitle = "%s (file units)" % axis
    chart.LegendLocation = "TopRight"
    lines = simple.Show(plot, chart)
    before = "InputPosition_%s (originalId=%d)" % (axis, joint)
    after = "Point Coordinates_%s (originalId=%d)" % (axis, joint)
    lines.SeriesVisibility = [before, after]
    lines.SeriesLabel = [before, "InputPosition_%s (input)" % axis,
                         after, "Points_%s (corrected)" % axis]
    lines.SeriesColor = ([before] + [str(c) for c in INPUT_GREY] +
                         [after] + [str(c) for c in CORRECTED_BLUE])
    lines.SeriesLineThickness = [before, "2", after, "2"]
    simple.Render(chart)
    path = os.path.join(options.out, "before-after.png")
    simple.SaveScreenshot(path, chart, ImageResolution=[1000, 420])
    return path


# Series of the speed percentiles chart, lowest first, with their legend and colour: the
# percentiles in blues that darken upwards, the maximum in red, the threshold in black.
SPEED_SERIES = (("Percentile50", "50th percentile", [0.74, 0.84, 0.93]),
                ("Percentile90", "90th percentile", [0.42, 0.68, 0.84]),
                ("Percentile99", "99th percentile", [0.13, 0.44, 0.71]),
                ("Percentile99_9", "99.9th percentile", [0.03, 0.19, 0.42]),
                ("Maximum", "maximum", ARTIFACT_RED),
                ("VelocityThreshold", "velocity threshold", [0.0, 0.0, 0.0]))


def speed_chart(simple, corrector, joints, out):
    """The Speed Percentiles output in a line chart view, as a user shows it in ParaView:
    per joint, how fast it moves, on a log scale, beside its threshold."""
    from paraview import servermanager
    corrector.UpdatePipeline()
    table = servermanager.Fetch(corrector, None, None, 2)
    values = [table.GetColumnByName(name).GetValue(r) for name, _, _ in SPEED_SERIES
              for r in range(table.GetNumberOfRows())]
    values = [v for v in values if v > 0]  # a joint that never moves has no log
    smallest, largest = min(values, default=0.1), max(values, default=10.0)
    chart = simple.CreateView("XYChartView")
    chart.ViewSize = [1000, 460]
    chart.ChartTitle = "Speed Percentiles: how fast each joint moves in the input"
    chart.LeftAxisTitle = "speed (m/s)"
    chart.LeftAxisLogScale = 1
    chart.LeftAxisUseCustomRange = 1  # whole decades, the fastest artifact inside
    chart.LeftAxisRangeMinimum = 0.1 ** math.ceil(-math.log10(max(smallest, 1e-6)))
    chart.LeftAxisRangeMaximum = 10.0 ** math.ceil(math.log10(max(largest, 1e-6)) + 0.01)
    chart.BottomAxisTitle = "joint"
    chart.BottomAxisUseCustomLabels = 1
    chart.BottomAxisLabels = [v for j, name in enumerate(joints) for v in (str(j), name)]
    chart.BottomAxisUseCustomRange = 1  # room for the markers, and for the legend on the right
    chart.BottomAxisRangeMinimum = -0.5
    chart.BottomAxisRangeMaximum = len(joints) + 1.0
    chart.LegendLocation = "TopRight"
    marks = simple.Show(simple.OutputPort(corrector, 2), chart)
    marks.UseIndexForXAxis = 1
    names = [name for name, _, _ in SPEED_SERIES]
    marks.SeriesVisibility = names
    marks.SeriesLabel = [v for name, label, _ in SPEED_SERIES for v in (name, label)]
    marks.SeriesColor = [v for name, _, rgb in SPEED_SERIES for v in [name] + [str(c) for c in rgb]]
    # Percentiles and maximum as markers (a joint is a category, not a point on a line);
    # the thresholds as a dashed line, so that what lies above it stands out.
    marks.SeriesLineStyle = [v for name in names
                             for v in (name, "2" if name == "VelocityThreshold" else "0")]
    marks.SeriesLineThickness = ["VelocityThreshold", "2"]
    marks.SeriesMarkerStyle = [v for name in names
                               for v in (name, {"Maximum": "5", "VelocityThreshold": "0"}
                                         .get(name, "4"))]
    marks.SeriesMarkerSize = [v for name in names for v in (name, "12")]
    simple.Render(chart)
    path = os.path.join(out, "speed-percentiles.png")
    simple.SaveScreenshot(path, chart, ImageResolution=[1000, 460])
    return path


if __name__ == "__main__":
    main(sys.argv[1:])
