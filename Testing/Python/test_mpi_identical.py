# SPDX-License-Identifier: BSD-3-Clause
"""The golden cases corrected by ParaView's own MPI engine: pvbatch on 1, 2 and 4 processes
and a pvserver of 2 processes driven from pvpython. Every run must write the same table,
byte for byte; the 1-process table must match the reference; every process of every run
must hold a contiguous block of the joints and report the whole recording's totals and
artifact table.

    python3 test_mpi_identical.py MPIRUN PVBATCH PVSERVER PVPYTHON PLUGIN GOLDEN_DIR WORK_DIR
"""
import ast
import json
import os
import shutil
import socket
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from jitter_test_support import golden_cases, read_table  # noqa: E402

MPIRUN, PVBATCH, PVSERVER, PVPYTHON, PLUGIN, GOLDEN, WORK = sys.argv[1:8]
SCRIPT = os.path.join(HERE, "mpi_correct_cases.py")
# Open MPI refuses to start as root unless told; 4 processes on 2 cores need oversubscribing.
MPI = [MPIRUN, "--allow-run-as-root", "--oversubscribe"]
CASES = {os.path.splitext(os.path.basename(c["expected"]))[0]: c for c in golden_cases(GOLDEN)}
ENV = dict(os.environ, PYTHONPATH=HERE)
failures = []


def run(command, label):
    result = subprocess.run(command, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, timeout=600)
    if result.returncode != 0:
        sys.exit("%s failed (exit %d):\n%s" % (label, result.returncode, result.stdout))
    return result.stdout


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def run_pvserver(processes, out_dir):
    port = free_port()
    log_path = os.path.join(WORK, "pvserver%d.log" % processes)
    with open(log_path, "w") as log:
        server = subprocess.Popen(
            MPI + ["-np", str(processes), PVSERVER, "--server-port=%d" % port],
            env=ENV, stdout=log, stderr=subprocess.STDOUT)
    try:
        deadline = time.time() + 120
        while "Accepting connection" not in open(log_path).read():
            if server.poll() is not None or time.time() > deadline:
                sys.exit("pvserver did not start:\n" + open(log_path).read())
            time.sleep(0.2)
        run([PVPYTHON, SCRIPT, PLUGIN, GOLDEN, out_dir] + sorted(CASES) +
            ["--connect", "localhost:%d" % port], "pvpython connected to pvserver")
        server.wait(timeout=60)
    finally:
        if server.poll() is None:
            server.kill()


def blocks(count, pieces):
    """Sizes of the contiguous blocks of joints the reader gives pieces 0..pieces-1."""
    return [count * (p + 1) // pieces - count * p // pieces for p in range(pieces)]


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
runs = {}
for processes in (1, 2, 4):
    out_dir = os.path.join(WORK, "pvbatch%d" % processes)
    run(MPI + ["-np", str(processes), PVBATCH, SCRIPT, PLUGIN, GOLDEN, out_dir] + sorted(CASES),
        "pvbatch on %d processes" % processes)
    runs["pvbatch on %d processes" % processes] = (out_dir, processes)
out_dir = os.path.join(WORK, "pvserver2")
run_pvserver(2, out_dir)
runs["pvserver of 2 processes"] = (out_dir, 2)

for label, (directory, processes) in sorted(runs.items()):
    with open(os.path.join(directory, "failed_write.json")) as handle:
        left = json.load(handle)["left"]
    if left != sorted(CASES):
        failures.append("%s: a failed write left %s" % (label, sorted(set(left) - set(CASES))))

for name, case in sorted(CASES.items()):
    reference = os.path.join(runs["pvbatch on 1 processes"][0], name, "corrected.tsv")
    with open(reference, "rb") as handle:
        reference_bytes = handle.read()
    reference_report = None

    # The serial table is the reference's correction.
    times, rows, names = read_table(reference)
    want_times, want_rows, want_names = read_table(os.path.join(GOLDEN, case["expected"]))
    if names != want_names or len(rows) != len(want_rows):
        failures.append("%s: table shape differs from the reference" % name)
    else:
        worst = max(abs(a - b) for got, want in zip(rows, want_rows) for a, b in zip(got, want))
        if worst > 1e-9:
            failures.append("%s: serial table differs from the reference by %g" % (name, worst))

    # The correction is recorded as the reference toolbox records it, before the header.
    first_line = reference_bytes.decode().split("\n", 1)[0]
    key, _, steps = first_line.partition("\t")
    window = {"poses": int(case["window"]), "s": float(case["window"]),
              "ms": case["window"] / 1000}[case["window_unit"]]
    want_steps = [{"processing_type": "correct_jitter",
                   "velocity_threshold": float(case["velocity_threshold"]), "window": window,
                   "window_unit": "poses" if case["window_unit"] == "poses" else "s",
                   "method": {"interp1d_linear": "linear", "interp1d_cubic": "cubic"}.get(
                       case["method"], case["method"]),
                   "correct_twitches": True, "correct_jumps": True}]
    if key != "processing_steps" or ast.literal_eval(steps) != want_steps:
        failures.append("%s: the table's first line is %r, expected processing_steps %r"
                        % (name, first_line, want_steps))

    for label, (directory, processes) in sorted(runs.items()):
        with open(os.path.join(directory, name, "corrected.tsv"), "rb") as handle:
            if handle.read() != reference_bytes:
                failures.append("%s, %s: the written table differs from the 1-process one"
                                % (name, label))
        with open(os.path.join(directory, name, "report.json")) as handle:
            report = json.load(handle)
        if report["processes"] != processes:
            failures.append("%s, %s: ran on %d processes" % (name, label, report["processes"]))
            continue
        joints = [piece["joints"] for piece in report["pieces"]]
        if sum(joints, []) != want_names or [len(j) for j in joints] != blocks(
                len(want_names), processes):
            failures.append("%s, %s: pieces hold %s, expected contiguous blocks of %s"
                            % (name, label, joints, want_names))
        for rank, piece in enumerate(report["pieces"]):
            totals = piece["totals"]
            want = {"NumberOfTwitches": case["twitches"], "NumberOfJumps": case["jumps"],
                    "NumberOfCorrectedPoints": case["corrected_points"]}
            if totals != want:
                failures.append("%s, %s, process %d: totals %s, expected %s"
                                % (name, label, rank, totals, want))
            if piece["processing_steps"] != steps:
                failures.append("%s, %s, process %d: processing_steps %r, the file has %r"
                                % (name, label, rank, piece["processing_steps"], steps))
            header, events = piece["events"]
            types = [row[header.index("Type")] for row in events]
            if types.count("twitch") != case["twitches"] or types.count("jump") != case["jumps"]:
                failures.append("%s, %s, process %d: artifact table has %d twitches and %d "
                                "jumps" % (name, label, rank, types.count("twitch"),
                                           types.count("jump")))
            speed_header, speeds = piece["speeds"]
            if [row[speed_header.index("JointName")] for row in speeds] != want_names:
                failures.append("%s, %s, process %d: the speed percentiles are not one row "
                                "per joint of the whole recording" % (name, label, rank))
            if reference_report is None:
                reference_report = (piece["events"], piece["speeds"])
            elif (piece["events"], piece["speeds"]) != reference_report:
                failures.append("%s, %s, process %d: artifact or speed table differs from the "
                                "1-process one" % (name, label, rank))

if failures:
    sys.exit("\n".join(failures))
print("%d cases, identical on %s" % (len(CASES), ", ".join(sorted(runs))))
