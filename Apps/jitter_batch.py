# SPDX-License-Identifier: BSD-3-Clause
"""Corrects every recording in a folder with the JitterCorrection plugin.

    pvbatch jitter_batch.py INPUT_DIR OUTPUT_DIR [options]
    mpirun -np N pvbatch --symmetric jitter_batch.py INPUT_DIR OUTPUT_DIR [options]

Every .tsv, .csv, .txt, .trc, .c3d, .json, .xlsx and .mat file of INPUT_DIR, and every
folder in it holding frames (one pose per file, named <name>_<index>.<ext>, as Kinect
leaves them), is read, corrected and written to OUTPUT_DIR under the same name (.csv stays
comma separated; a .c3d stays a C3D, with only the corrected samples changed; .json, .xlsx
and .mat stay themselves; a folder of frames becomes a folder of frames of the same names;
the other formats become tab separated .tsv tables). One
progress line per file, then a summary table; a file that takes long also gets a line when it
enters each stage (reading, correcting, writing) and at each quarter of it. A file that cannot be read, corrected or
written is reported and skipped; the others are still written. The exit status is 0 when every file was corrected, 1 otherwise, 2 on bad usage.

With --symmetric, every MPI process runs this script and takes its share of the files
(file i goes to process i mod N), each corrected whole by the process that holds it.
Without it, files are corrected one after the other, each split across all processes
(a block of joints per process). The results are the same either way.
"""
import argparse
import json
import os
import re
import sys
import time

RECORDING_EXTENSIONS = (".tsv", ".csv", ".txt", ".trc", ".c3d", ".json", ".xlsx", ".mat")
# What a folder of frames may hold, as the reference toolbox takes them.
FRAME_EXTENSIONS = (".json", ".csv", ".tsv", ".txt", ".xlsx", ".mat")
FRAME_NAME = re.compile(r"^(.*_)(\d+)(\.[^.]+)$")
WINDOW_UNITS = {"poses": "Poses", "s": "Seconds", "ms": "Milliseconds"}
METHODS = {"default": "Default", "linear": "Linear", "cubic": "Cubic", "pchip": "PCHIP",
           "akima": "Akima", "nearest": "Nearest", "nearest-up": "Nearest Up",
           "previous": "Previous", "next": "Next", "zero": "Zero", "slinear": "SLinear",
           "quadratic": "Quadratic"}
# The reference toolbox's spellings of interp1d's kinds: interp1d_linear, interp1d_nearest, ...
METHODS.update({"interp1d_" + name: label for name, label in list(METHODS.items())
                if name not in ("default", "pchip", "akima")})
LENGTH_UNITS = {"auto": "Auto", "m": "Meters", "cm": "Centimeters", "mm": "Millimeters"}
TIME_UNITS = {"auto": "Auto", "s": "Seconds", "ms": "Milliseconds", "us": "Microseconds",
              "100ns": "100 Nanoseconds"}
# Filled in by the build with the plugin it made; --plugin or PV_PLUGIN_PATH otherwise.
DEFAULT_PLUGIN = "@JITTER_PLUGIN_FILE@"


def positive(text):
    value = float(text)
    if not value > 0:
        raise argparse.ArgumentTypeError("must be a number > 0, got %s" % text)
    return value


def not_negative(text):
    # A window of 0 is valid, as jitter-correct takes it: every artifact is held.
    value = float(text)
    if not value >= 0:
        raise argparse.ArgumentTypeError("must be a number >= 0, got %s" % text)
    return value


def parse_arguments(argv):
    parser = argparse.ArgumentParser(
        prog="pvbatch jitter_batch.py",
        description="Correct twitches and jumps in every recording of a folder.")
    parser.add_argument("input_dir", metavar="INPUT_DIR")
    parser.add_argument("output_dir", metavar="OUTPUT_DIR")
    parser.add_argument("--threshold", type=positive, default=1.0,
                        help="velocity threshold in m/s (default 1)")
    parser.add_argument("--window", type=not_negative, default=5.0,
                        help="window, in the window unit (default 5)")
    parser.add_argument("--window-unit", choices=sorted(WINDOW_UNITS), default="poses")
    parser.add_argument("--method", choices=sorted(METHODS), default="default")
    parser.add_argument("--no-twitches", action="store_true",
                        help="leave twitches as they are (labelled, not corrected)")
    parser.add_argument("--no-jumps", action="store_true",
                        help="leave jumps as they are (labelled, not corrected)")
    parser.add_argument("--length-unit", choices=sorted(LENGTH_UNITS), default="auto",
                        help="unit of the coordinates (default: what the file says, else m)")
    parser.add_argument("--time-unit", choices=sorted(TIME_UNITS), default="auto",
                        help="unit of the timestamps (default: seconds for Qualisys and TRC; "
                             "for tables, from the step between the first two poses)")
    parser.add_argument("--zeros-missing", action="store_true",
                        help="a joint at (0, 0, 0) is missing, like a NaN coordinate")
    parser.add_argument("--joints", type=joint_list, default=[],
                        help="correct only these joints, comma separated (default: every joint)")
    parser.add_argument("--joint-threshold", action="append", default=[], type=joint_value,
                        metavar="NAME=V", help="the velocity threshold of joint NAME, in m/s")
    parser.add_argument("--joint-window", action="append", default=[], type=joint_value,
                        metavar="NAME=W", help="the window of joint NAME, in the window unit")
    parser.add_argument("--joint-parameters", metavar="FILE",
                        help="a table of columns Joint, VelocityThreshold, Window (tab or comma "
                             "separated; an empty cell is the global value)")
    parser.add_argument("--stages-after", type=float, default=2.0, metavar="SECONDS",
                        help="show the stages of a file once it has taken this long "
                             "(default 2; 0: always)")
    parser.add_argument("--plugin", help="the JitterCorrection plugin to load")
    options = parser.parse_args(argv)
    if not os.path.isdir(options.input_dir):
        parser.error("INPUT_DIR %s is not a folder" % options.input_dir)
    if os.path.realpath(options.input_dir) == os.path.realpath(options.output_dir):
        parser.error("OUTPUT_DIR must not be INPUT_DIR: the recordings would be replaced")
    # Per joint: the file's rows, then the options, so that an option wins over the file.
    options.joint_values = []
    if options.joint_parameters:
        try:
            options.joint_values = read_joint_parameters(options.joint_parameters)
        except (OSError, ValueError) as error:
            parser.error(str(error))
    options.joint_values += [[name, value, ""] for name, value in options.joint_threshold]
    options.joint_values += [[name, "", value] for name, value in options.joint_window]
    return options


def joint_list(text):
    names = text.split(",")
    if not all(names):
        raise argparse.ArgumentTypeError("expects joint names separated by commas, got %r" % text)
    return names


def joint_value(text):
    name, _, value = text.rpartition("=")
    try:
        float(value)
    except ValueError:
        name = ""
    if not name:
        raise argparse.ArgumentTypeError("expects NAME=VALUE with VALUE a number, got %r" % text)
    return name, value


def read_joint_parameters(path):
    """[joint, threshold, window] per row of a joint parameters table, the values as written;
    ValueError naming the file and the line for anything malformed."""
    with open(path, newline="") as handle:
        lines = handle.read().splitlines()
    rows, columns = [], None
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        cells = [cell.strip() for cell in line.split("\t" if "\t" in line else ",")]
        if columns is None:
            keys = [cell.lower() for cell in cells]
            columns = [keys.index(k) if k in keys else None
                       for k in ("joint", "velocitythreshold", "window")]
            if columns[0] is None or (columns[1] is None and columns[2] is None):
                raise ValueError("%s: line %d: expected a header with the columns Joint, "
                                 "VelocityThreshold and Window" % (path, number))
            width = len(cells)
            continue
        if len(cells) != width:
            raise ValueError("%s: line %d: expected %d cells, as in the header, found %d"
                             % (path, number, width, len(cells)))
        row = ["" if c is None else cells[c] for c in columns]
        if not row[0]:
            raise ValueError("%s: line %d: the joint name is empty" % (path, number))
        for value, what in ((row[1], "VelocityThreshold"), (row[2], "Window")):
            try:
                if value:
                    float(value)
            except ValueError:
                raise ValueError("%s: line %d: %s of '%s': '%s' is not a number"
                                 % (path, number, what, row[0], value))
        rows.append(row)
    if columns is None:
        raise ValueError("%s: the file is empty: expected a header with the columns Joint, "
                         "VelocityThreshold and Window" % path)
    return rows


def frame_pattern(folder):
    """The frames' name with '*' for the index ("frame_*.json"), or None when `folder` holds
    no frame."""
    frames = []
    for name in os.listdir(folder):
        match = FRAME_NAME.match(name)
        if match and match.group(3).lower() in FRAME_EXTENSIONS and os.path.isfile(
                os.path.join(folder, name)):
            frames.append((int(match.group(2)), match.group(1), match.group(3)))
    if not frames:
        return None
    _, stem, extension = min(frames)
    return stem + "*" + extension


def output_name(name, input_dir):
    folder = os.path.join(input_dir, name)
    if os.path.isdir(folder):
        return os.path.join(name, frame_pattern(folder))
    stem, extension = os.path.splitext(name)
    if extension.lower() in (".csv", ".c3d", ".json", ".xlsx", ".mat"):
        return stem + extension
    return stem + ".tsv"


class ErrorCollector:
    """Keeps the error messages a VTK object reports, to show them in the summary, and its
    warnings, to show them under the file's line (each once) instead of VTK's raw log."""

    def __init__(self):
        self.messages = []
        self.warnings = []

    def watch(self, proxy):
        from vtkmodules.util.misc import calldata_type
        from vtkmodules.util.vtkConstants import VTK_STRING

        def plain(message):
            # "ERROR: In <source file>, line <n>\n<class> (<address>): <message>"
            text = message.strip().split("\n", 1)[-1].strip()
            return re.sub(r"^\w+ \(0x[0-9a-fA-F]+\): ", "", text)

        @calldata_type(VTK_STRING)
        def on_error(_caller, _event, message):
            self.messages.append(plain(message))

        @calldata_type(VTK_STRING)
        def on_warning(_caller, _event, message):
            if plain(message) not in self.warnings:
                self.warnings.append(plain(message))

        proxy.GetClientSideObject().AddObserver("ErrorEvent", on_error)
        proxy.GetClientSideObject().AddObserver("WarningEvent", on_warning)


class StageReporter:
    """Prints the stage a long file is in: once the file has taken `after` seconds, a line
    when a stage starts (the progress text the plugin's classes give) and at each quarter
    of it, so that a long file shows it is moving."""

    def __init__(self, prefix, after):
        self.prefix = prefix
        self.after = after
        self.started = time.time()
        self.shown = (None, -1)

    def watch(self, proxy):
        proxy.GetClientSideObject().AddObserver("ProgressEvent", self.on_progress)

    def on_progress(self, algorithm, _event):
        stage = algorithm.GetProgressText()
        if not stage or time.time() - self.started < self.after:
            return
        quarter = int(algorithm.GetProgress() * 4)
        if (stage, quarter) != self.shown and (stage != self.shown[0] or quarter > self.shown[1]):
            self.shown = (stage, quarter)
            print("%s   %s %d%%" % (self.prefix, stage, quarter * 25))
            sys.stdout.flush()


def correct_file(simple, options, source, target, stages, errors):
    """Reader -> filter -> writer on one file; returns the figures of the result. What
    goes wrong is in `errors` (an ErrorCollector), and raised."""
    from paraview import servermanager
    # Watched before it is given the file, so that a read error is caught too.
    reader = servermanager.sources.JointSequenceReader()
    errors.watch(reader)
    stages.watch(reader)
    proxies = [reader]
    try:
        reader.TimeUnit = TIME_UNITS[options.time_unit]
        reader.FileName = source
        reader.UpdatePipelineInformation()
        if errors.messages:
            raise RuntimeError(errors.messages[0])
        corrector = simple.JitterCorrection(
            Input=reader, VelocityThreshold=options.threshold, Window=options.window,
            WindowUnit=WINDOW_UNITS[options.window_unit],
            InterpolationMethod=METHODS[options.method],
            CorrectTwitches=0 if options.no_twitches else 1,
            CorrectJumps=0 if options.no_jumps else 1,
            LengthUnit=LENGTH_UNITS[options.length_unit],
            TreatZerosAsMissing=1 if options.zeros_missing else 0)
        proxies.append(corrector)
        errors.watch(corrector)
        stages.watch(corrector)
        choose_joints(corrector, options)
        times = list(reader.TimestepValues) or [0.0]
        corrector.UpdatePipeline(times[0])
        if errors.messages:
            raise RuntimeError(errors.messages[0])
        output = corrector.GetClientSideObject().GetOutputDataObject(0)
        figures = {"poses": len(times)}
        for key, array in (("jumps", "NumberOfJumps"), ("twitches", "NumberOfTwitches"),
                           ("corrected", "NumberOfCorrectedPoints")):
            values = output.GetFieldData().GetAbstractArray(array)
            figures[key] = int(values.GetValue(0)) if values else 0
        # Data information covers every process's piece: the joints of the whole recording.
        figures["joints"] = reader.GetDataInformation().GetNumberOfPoints()
        writer = simple.JointSequenceWriter(Input=corrector, FileName=target)
        proxies.append(writer)
        errors.watch(writer)
        stages.watch(writer)
        writer.UpdatePipeline()
        if errors.messages:
            raise RuntimeError(errors.messages[0])
        return figures
    finally:
        for proxy in reversed(proxies[1:]):
            simple.Delete(proxy)


def choose_joints(corrector, options):
    """--joints and the per-joint values on the filter; a name of no joint of the file is
    an error, as jitter-correct says it."""
    corrector.JointParameters = [value for row in options.joint_values for value in row]
    if not options.joints:
        return
    corrector.UpdatePipelineInformation()
    available = list(corrector.Joints.Available)
    chosen = [name for name in available
              if any(given.lower() == name.lower() for given in options.joints)]
    unknown = [given for given in options.joints
               if not any(given.lower() == name.lower() for name in available)]
    if unknown:
        raise RuntimeError("Joint selection or parameters: no joint%s named %s in the input "
                           "(its joints: %s)" % ("" if len(unknown) == 1 else "s",
                                                 ", ".join("'%s'" % n for n in unknown),
                                                 ", ".join(available)))
    corrector.Joints = chosen


def share_results(controller, results):
    """Every process's results, on every process, in file order (symmetric runs)."""
    from vtkmodules.vtkCommonCore import vtkIdTypeArray, vtkUnsignedCharArray
    text = json.dumps(results).encode("utf-8")
    local = vtkUnsignedCharArray()
    local.SetNumberOfValues(len(text))
    for i, byte in enumerate(text):
        local.SetValue(i, byte)
    gathered = vtkUnsignedCharArray()
    controller.AllGatherV(local, gathered)
    # Each process's length, to split the bytes again.
    mine, all_lengths = vtkIdTypeArray(), vtkIdTypeArray()
    mine.InsertNextValue(len(text))
    controller.AllGather(mine, all_lengths)
    lengths = [all_lengths.GetValue(i) for i in range(all_lengths.GetNumberOfValues())]
    data = bytes(gathered.GetValue(i) for i in range(gathered.GetNumberOfValues()))
    merged, start = [], 0
    for length in lengths:
        merged.extend(json.loads(data[start:start + length].decode("utf-8")))
        start += length
    return sorted(merged, key=lambda result: result["index"])


def print_summary(results, seconds):
    columns = ("File", "Status", "Poses", "Joints", "Jumps", "Twitches", "Corrected", "Seconds")
    rows = []
    for r in results:
        if r["ok"]:
            rows.append((r["file"], "corrected", str(r["poses"]), str(r["joints"]),
                         str(r["jumps"]), str(r["twitches"]), str(r["corrected"]),
                         "%.2f" % r["seconds"]))
        else:
            rows.append((r["file"], "FAILED", "", "", "", "", "", "%.2f" % r["seconds"]))
    good = [r for r in results if r["ok"]]
    rows.append(("all files", "%d of %d" % (len(good), len(results)),
                 str(sum(r["poses"] for r in good)), "",
                 str(sum(r["jumps"] for r in good)), str(sum(r["twitches"] for r in good)),
                 str(sum(r["corrected"] for r in good)), "%.2f" % seconds))
    widths = [max(len(c), *(len(row[i]) for row in rows)) for i, c in enumerate(columns)]
    line = lambda cells: "  ".join(  # noqa: E731
        cell.ljust(w) if i < 2 else cell.rjust(w) for i, (cell, w) in enumerate(zip(cells, widths)))
    print()
    print(line(columns))
    print(line(["-" * w for w in widths]))
    for row in rows[:-1]:
        print(line(row))
    print(line(["-" * w for w in widths]))
    print(line(rows[-1]))
    for r in results:
        if not r["ok"]:
            print("%s: %s" % (r["file"], r["error"]))
    sys.stdout.flush()


def main(argv):
    from paraview import servermanager, simple
    from vtkmodules.vtkParallelCore import vtkDummyController, vtkMultiProcessController

    options = parse_arguments(argv)
    controller = vtkMultiProcessController.GetGlobalController()
    symmetric = servermanager.vtkProcessModule.GetProcessModule().GetSymmetricMPIMode()
    rank = controller.GetLocalProcessId() if symmetric else 0
    processes = controller.GetNumberOfProcesses() if symmetric else 1

    plugin = options.plugin or (DEFAULT_PLUGIN if not DEFAULT_PLUGIN.startswith("@") else None)
    if plugin:
        try:
            simple.LoadPlugin(plugin, ns=vars(simple))
        except RuntimeError as error:
            sys.stderr.write("jitter_batch: cannot load the plugin %s (%s); give the "
                             "JitterCorrection plugin with --plugin PATH\n" % (plugin, error))
            return 2
    if not hasattr(simple, "JitterCorrection"):
        sys.stderr.write("jitter_batch: the JitterCorrection plugin is not loaded; give "
                         "--plugin PATH or set PV_PLUGIN_PATH\n")
        return 2
    os.makedirs(options.output_dir, exist_ok=True)
    def is_recording(name):
        path = os.path.join(options.input_dir, name)
        if os.path.isdir(path):
            return frame_pattern(path) is not None
        return name.lower().endswith(RECORDING_EXTENSIONS) and os.path.isfile(path)

    names = sorted(n for n in os.listdir(options.input_dir) if is_recording(n))
    targets = [output_name(n, options.input_dir) for n in names]
    clashes = sorted({t for t in targets if targets.count(t) > 1})
    if clashes:
        sys.stderr.write("jitter_batch: several inputs would be written as %s; rename them\n"
                         % ", ".join(clashes))
        return 2
    if rank == 0:
        print("jitter_batch: %d recordings in %s, on %d process%s" % (
            len(names), options.input_dir, controller.GetNumberOfProcesses(),
            "es" if controller.GetNumberOfProcesses() > 1 else ""))
        sys.stdout.flush()

    # In a symmetric run each process corrects whole files on its own: its pipelines
    # must not wait for the others, so they see a single process while it works.
    # SetGlobalController keeps no reference: `alone` must live while it is in use.
    alone = vtkDummyController()
    if symmetric and processes > 1:
        vtkMultiProcessController.SetGlobalController(alone)
    started = time.time()
    results = []
    try:
        for index in range(rank, len(names), processes):
            name = names[index]
            source = os.path.join(options.input_dir, name)
            target = os.path.join(options.output_dir, targets[index])
            begin = time.time()
            result = {"index": index, "file": name}
            prefix = "[%d/%d]" % (index + 1, len(names))
            if processes > 1:
                prefix = "process %d: %s" % (rank, prefix)
            stages = StageReporter("%s %s:" % (prefix, name), options.stages_after)
            messages = ErrorCollector()
            try:
                result.update(correct_file(simple, options, source, target, stages, messages))
                result["ok"] = True
            except RuntimeError as error:
                result.update(ok=False, error=str(error))
            result["seconds"] = time.time() - begin
            results.append(result)
            if result["ok"]:
                print("%s %s -> %s: %d poses, %d joints, %d jumps, %d twitches, %d corrected "
                      "points (%.2f s)" % (prefix, name, target, result["poses"],
                                           result["joints"], result["jumps"],
                                           result["twitches"], result["corrected"],
                                           result["seconds"]))
            else:
                print("%s %s: FAILED, skipped: %s" % (prefix, name, result["error"]))
            for warning in messages.warnings:
                print("%s %s:   warning: %s" % (prefix, name, warning))
            sys.stdout.flush()
    finally:
        vtkMultiProcessController.SetGlobalController(controller)

    if symmetric and processes > 1:
        results = share_results(controller, results)
    if rank == 0:
        print_summary(results, time.time() - started)
    return 0 if all(r["ok"] for r in results) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
