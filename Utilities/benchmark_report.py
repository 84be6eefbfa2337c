#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Measures the peak memory of jitter-correct on one hour of 120 Hz, 64-joint capture and
the first update of that hour through ParaView's own pipeline (pvpython), and writes the
benchmark table (from BUILD/benchmarks.json) into README between the markers
<!-- benchmarks:begin --> and <!-- benchmarks:end -->.

    python3 benchmark_report.py BUILD README
"""
import glob
import json
import os
import platform
import resource
import shutil
import subprocess
import sys
import tempfile

BUILD, README = sys.argv[1], sys.argv[2]
POSES, JOINTS, RATE = 432000, 64, 120
RAW = POSES * JOINTS * 3 * 8


def machine():
    model = "unknown CPU"
    with open("/proc/cpuinfo") as handle:
        for line in handle:
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    memory = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2**30
    return "%s, %d cores, %.0f GiB, %s" % (model, os.cpu_count(), memory, platform.platform())


def make_hour(folder):
    hour = os.path.join(folder, "hour.tsv")
    subprocess.run([os.path.join(BUILD, "bin", "jitter-make-recording"), hour, str(POSES),
                    str(JOINTS), str(RATE)], check=True)
    return hour


def peak_memory(hour):
    folder = os.path.dirname(hour)
    size = os.path.getsize(hour)
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    result = subprocess.run([os.path.join(BUILD, "bin", "jitter-correct"), hour,
                             os.path.join(folder, "out.tsv")], capture_output=True, text=True,
                            check=True)
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024
    if before * 1024 >= peak:
        raise SystemExit("the generator used more memory than the tool: cannot tell the peak")
    os.remove(os.path.join(folder, "out.tsv"))
    return peak, size, result.stdout.strip()


def run_in_pvpython(script, arguments, environment_changes):
    """One of Testing/Benchmarks' pvpython scripts with the plugin, its line of JSON; None
    without ParaView. `environment_changes`: a value, or None to unset it."""
    plugins = glob.glob(os.path.join(BUILD, "lib", "paraview-*", "plugins", "JitterCorrection",
                                     "JitterCorrection.so"))
    pvpython = shutil.which("pvpython")
    if not plugins or not pvpython:
        return None
    environment = dict(os.environ)
    for name, value in environment_changes.items():
        if value is None:
            environment.pop(name, None)
        else:
            environment[name] = value
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Testing",
                        "Benchmarks", script)
    result = subprocess.run([pvpython, path, plugins[0]] + arguments, capture_output=True,
                            text=True, check=True, env=environment)
    return json.loads(result.stdout.strip().splitlines()[-1])


def paraview_first_update(hour, sequential):
    """The hour's first update through paraview.simple (paraview_first_update.py)."""
    return run_in_pvpython("paraview_first_update.py", [hour, "3"],
                           {"VTK_SMP_BACKEND_IN_USE": "Sequential" if sequential else None})


def paraview_property_change(recording, method):
    """A property change through paraview.simple, one thread and the plugin's threads pair
    by pair (paraview_property_change.py)."""
    return run_in_pvpython("paraview_property_change.py", [recording, "15", method],
                           {"VTK_SMP_BACKEND_IN_USE": None, "VTK_SMP_MAX_THREADS": None})


def main():
    with open(os.path.join(BUILD, "benchmarks.json")) as handle:
        results = json.load(handle)["benchmarks"]
    # A benchmark repeated (the per-joint comparison) is represented by its fastest run:
    # the least disturbed by the rest of the machine.
    runs = {}
    for b in results:
        if b.get("run_type", "iteration") != "iteration":
            continue
        name = b["name"].replace("/repeats:%s" % b.get("repetitions", ""), "")
        if name not in runs or b["real_time"] < runs[name]["real_time"]:
            runs[name] = b

    def rate(name):
        return runs[name]["items_per_second"] / 1e6

    rows = []
    for method in ("Default", "Cubic", "PCHIP", "Akima"):
        for poses in (1000, 100000, 1000000):
            for dirty in (0, 1):
                name = "CorrectInPlace/%s/poses:%d/dirty:%d/real_time" % (method, poses, dirty)
                if name in runs:
                    rows.append("| correction (in place, as the filter runs it), %s, %s poses x 64, %s "
                                "| %.0f M samples/s |" % (method, format(poses, ","),
                                                          "dirty" if dirty else "clean", rate(name)))
    ratios = []
    for poses in (100000, 1000000):
        for dirty in (0, 1):
            own = runs.get("CorrectInPlace/DefaultPerJoint/poses:%d/dirty:%d/real_time"
                           % (poses, dirty))
            if own:
                ratios.append(own["real_time"] / runs[
                    "CorrectInPlace/Default/poses:%d/dirty:%d/real_time" % (poses, dirty)]["real_time"])
    if ratios:
        rows.append("| correction, Default, every joint with a threshold and window of its own (the "
                    "same values) / without: 100k clean, 100k dirty, 1M clean, 1M dirty (fastest of "
                    "5 runs each) | %s |" % ", ".join("%.2fx" % r for r in ratios))
    for poses in (100000, 1000000):
        name = "SummarizeSpeeds/poses:%d/dirty:1/real_time" % poses
        if name in runs:
            rows.append("| speed percentiles of every joint (once per input), %s poses x 64, dirty "
                        "| %.0f M samples/s |" % (format(poses, ","), rate(name)))
    for poses in (1000, 100000, 1000000):
        name = "Correct/Default/poses:%d/dirty:0/real_time" % poses
        if name in runs:
            rows.append("| `jitter::Correct()` into a new result (copies, speeds), Default, %s poses, "
                        "clean | %.0f M samples/s |" % (format(poses, ","), rate(name)))
    default = "CorrectInPlace/Default/poses:%d/dirty:0/real_time"
    ratio = runs[default % 1000000]["real_time"] / runs[default % 100000]["real_time"]
    rows.append("| correction, Default, clean: time of 1M poses / time of 100k (linear: 10) | %.1f |"
                % ratio)
    for method in ("Cubic", "PCHIP", "Akima", "Nearest", "NearestUp", "Previous", "Next", "Zero",
                   "SLinear", "Quadratic"):
        if "CorrectInPlace/%s/poses:100000/dirty:0/real_time" % method not in runs:
            continue
        worst = max(runs["CorrectInPlace/%s/poses:%d/dirty:%d/real_time" % (method, p, d)]["real_time"]
                    / runs["CorrectInPlace/Default/poses:%d/dirty:%d/real_time" % (p, d)]["real_time"]
                    for p in (100000, 1000000) for d in (0, 1))
        dirty = rate("CorrectInPlace/%s/poses:1000000/dirty:1/real_time" % method)
        rows.append("| correction, %s time / Default time, worst of 100k and 1M, clean and dirty "
                    "(1M dirty: %.0f M samples/s) | %.2fx |" % (method, dirty, worst))
    for name, label in (("ParseHour/threads:1", "parse the hour's text in memory"),
                        ("ParseHour/threads:2", "parse the hour's text in memory, 2 threads"),
                        ("ReadHourFile/threads:1", "read the hour from a file"),
                        ("ReadHourFile/threads:2", "read the hour from a file, 2 threads"),
                        ("FormatHour", "format the hour as text in memory"),
                        ("WriteHourFile/threads:1/tmpfs:0", "write the hour to a file (atomic)"),
                        ("WriteHourFile/threads:2/tmpfs:1", "format and write the hour to a "
                                                            "file on tmpfs (atomic), 2 threads"),
                        ("ReadHourC3d", "read the hour as a C3D file (float storage)"),
                        ("WriteHourNewC3d", "write the hour as a new C3D file"),
                        ("WriteHourOverSourceC3d", "write the hour over its source C3D "
                                                   "(every sample compared)")):
        b = runs[name + "/iterations:3/real_time"]
        rows.append("| %s (%.0f MB) | %.0f MB/s, %.1f M samples/s |"
                    % (label, b["bytes_per_second"] * b["real_time"] / 1e3 / 1e6,
                       b["bytes_per_second"] / 1e6, b["items_per_second"] / 1e6))
    # The toolbox's formats: the hour, and a minute of it as a folder of one file per pose.
    for name, label in (("ReadHourJson", "read the hour as the toolbox's JSON"),
                        ("WriteHourJson", "write the hour as the toolbox's JSON"),
                        ("ReadHourXlsx", "read the hour as an XLSX workbook"),
                        ("WriteHourXlsx", "write the hour as an XLSX workbook"),
                        ("ReadHourMat", "read the hour as a MAT file"),
                        ("WriteHourMat", "write the hour as a MAT file"),
                        ("ReadMinuteFrames", "read a minute of it as 7,200 JSON frames"),
                        ("WriteMinuteFrames", "write a minute of it as 7,200 JSON frames"),
                        ("ParseHourJsonSimdjson", "the JSON library: the hour's JSON text into "
                                                  "the recording with simdjson On-Demand"),
                        ("ParseHourJsonSimdjsonCount", "... simdjson On-Demand doing nothing but "
                                                       "walk the document and count the numbers"),
                        ("ParseHourJsonNlohmannSax", "... nlohmann::json's SAX parser doing the "
                                                     "same")):
        found = [key for key in runs if key.startswith(name + "/")]
        if not found:
            continue
        b = runs[found[0]]
        mb = b["bytes_per_second"] * b["real_time"] / 1e3 / 1e6
        rows.append("| %s (%.0f MB) | %.0f MB/s, %.1f M samples/s |"
                    % (label, mb, b["bytes_per_second"] / 1e6, b["items_per_second"] / 1e6))
    first = runs["PipelineFirstUpdate/iterations:1/real_time"]
    rows.append("| pipeline, first full update of the hour, reader included | %.2f s |"
                % first["first_update_s"])
    rows.append("| ... of which parsing (reader's RequestInformation) | %.2f s |" % first["parse_s"])
    rows.append("| ... of which %d upstream pass%s and taking the recording in (the reader hands "
                "every time step over with the first) | %.2f s |"
                % (first["upstream_passes"], "" if first["upstream_passes"] == 1 else "es",
                   first["passes_s"]))
    rows.append("| ... of which the correction (timed as the same update after a property change) "
                "| %.2f s |" % first["correction_s"])
    for poses, joints, label in ((7200, 20, "1 minute, 20 joints"),
                                 (72000, 20, "10 minutes, 20 joints"),
                                 (72000, 64, "10 minutes, 64 joints"),
                                 (432000, 64, "the hour, 64 joints")):
        run = runs.get("EndToEnd/poses:%d/joints:%d/iterations:3/manual_time" % (poses, joints))
        if run:
            rows.append("| `jitter-correct` file to file (start-up included, output on tmpfs, "
                        "2 threads), fastest of 3, %s at 120 Hz (%.0f MB of text) | %.3f s, "
                        "%.0f MB/s |" % (label, run["input_MB"], run["fastest_s"], run["MB_per_s"]))
    cost = runs.get("PipelineFirstUpdateProgressCost/iterations:1/real_time")
    if cost:
        rows.append("| progress reporting in that first update: %d reports of %.2f us (observer "
                    "included) | %.4f%% of the update |"
                    % (cost["reports"], cost["report_us"], cost["bound_percent"]))
        rows.append("| ... the same update watched (reader and filter observed) and not, fastest "
                    "of 3 each, alternated (the difference is the machine's noise) | %.2f s, "
                    "%.2f s |" % (cost["watched_s"], cost["unwatched_s"]))
    later = runs["PipelineLaterTimeRequest/real_time"]
    rows.append("| pipeline, one more time request once corrected (%d upstream passes, %d corrections) "
                "| %.1f us |" % (later["upstream_passes"], later["corrections"], later["real_time"]))
    for method, label, per_joint in ((0, "Default", 0), (0, "Default, every joint with its own "
                                      "threshold and window (the same values)", 1),
                                     (3, "PCHIP", 0), (2, "Cubic", 0)):
        run = runs.get("FilterCorrectsAgain/method:%d/per_joint:%d/iterations:15/manual_time"
                       % (method, per_joint))
        if run:
            rows.append("| filter, a property change (input put back, correction, figures, artifact "
                        "and speed tables), %s, 100,000 poses x 64, dirty: 1 thread, 2 threads "
                        "(`STDThread`), timed pair by pair, medians of 15 pairs | %.0f ms, %.0f ms "
                        "(%.2fx faster) |" % (label, run["one_thread_ms"], run["two_threads_ms"],
                                              run["ratio_median"]))
    folder = tempfile.mkdtemp(prefix="jitter-hour-")
    hour = make_hour(folder)
    # Before pvpython runs: the children's peak is the largest of any child's.
    peak, size, summary = peak_memory(hour)
    threaded = paraview_first_update(hour, False)
    sequential = paraview_first_update(hour, True)
    if threaded and sequential:
        rows.append("| ParaView, first full update of the hour through `paraview.simple` (reader -> "
                    "Jitter Correction, `UpdatePipeline()`, new proxies, fastest of 3): the plugin's "
                    "threads (%d cores), one thread (`VTK_SMP_BACKEND_IN_USE=Sequential`) "
                    "| %.2f s (%d reader execution%s), %.2f s |"
                    % (os.cpu_count(), threaded["seconds"], threaded["reader_executions"],
                       "" if threaded["reader_executions"] == 1 else "s", sequential["seconds"]))
        rows.append("| ... from the reader's creation on (File > Open to the corrected recording), "
                    "the plugin's threads, fastest of 3: the whole; the reader's proxy made "
                    "(ParaView asks for its information: the file parsed, then its time steps "
                    "added to ParaView's time keeper), the filter's proxy made (its time steps "
                    "added), the update | %.2f s; %.2f s, %.2f s, %.2f s |"
                    % (threaded["from_open_s"], threaded["reader_made_s"],
                       threaded["filter_made_s"], threaded["update_s"]))
    # The property change's recording (FilterCorrectsAgain's), through ParaView's pipeline:
    # after the peak memory, which is the largest of any child's so far.
    changed = os.path.join(folder, "property-change.tsv")
    subprocess.run([os.path.join(BUILD, "bin", "jitter-make-recording"), changed, "100000",
                    str(JOINTS), str(RATE)], check=True)
    for method in ("Default", "PCHIP"):
        run = paraview_property_change(changed, method)
        if run:
            rows.append("| ParaView, a property change through `paraview.simple` (the threshold set, "
                        "`UpdatePipeline()`), %s, 100,000 poses x 64, dirty: one thread "
                        "(`VTK_SMP_MAX_THREADS=1`), the plugin's threads (%d cores), pair by pair, "
                        "medians of %d pairs (%d reader executions) | %.0f ms, %.0f ms (%.2fx "
                        "faster) |" % (method, os.cpu_count(), run["pairs"],
                                       run["reader_executions"], run["one_thread_ms"],
                                       run["threads_ms"], run["ratio_median"]))
    os.remove(changed)
    os.remove(hour)
    os.rmdir(folder)
    rows.append("| peak memory, `jitter-correct` on the hour (%.0f MB of text; raw positions %.0f MB) "
                "| %.0f MB = %.2fx raw |" % (size / 1e6, RAW / 1e6, peak / 1e6, peak / RAW))

    machine_rows = []
    for number, when in ((1, "before the end-to-end runs"), (2, "before the property changes"),
                         (3, "after them")):
        probe = runs.get("jitter_benchmarks::MachineState/round:%d/iterations:5/real_time" % number)
        if probe:
            cores = sorted((k for k in probe if k.startswith("core") and k.endswith("_speed")),
                           key=lambda k: int(k[4:-6]))
            machine_rows.append("| the machine %s: each core's speed at integer work (fastest "
                                "= 1); two such loops at once / one (2 = two full cores); memory "
                                "new to the process made present in huge pages, 768 MB at a time "
                                "(about what the hour's positions and labels take), fresh and "
                                "just given back | %s; %.2fx; %.1f GB/s, %.1f GB/s |"
                                % (when, ", ".join("%.2f" % probe[k] for k in cores),
                                   probe["two_at_once"], probe["fresh_memory_GBps"],
                                   probe["reused_memory_GBps"]))
    table = "\n".join(
        ["Measured on: %s." % machine(),
         "Command: `bash Utilities/run-benchmarks.sh` (Release build, single-threaded unless noted).",
         "",
         "| what | figure |",
         "|---|---|"] + machine_rows + rows)
    print(table)
    with open(README) as handle:
        text = handle.read()
    begin, end = "<!-- benchmarks:begin -->", "<!-- benchmarks:end -->"
    if begin in text and end in text:
        head, rest = text.split(begin, 1)
        _, tail = rest.split(end, 1)
        with open(README, "w") as handle:
            handle.write(head + begin + "\n" + table + "\n" + end + tail)


if __name__ == "__main__":
    main()
