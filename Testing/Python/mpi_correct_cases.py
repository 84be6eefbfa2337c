# SPDX-License-Identifier: BSD-3-Clause
"""Corrects golden cases with the plugin on every process of a ParaView session and
records what each process reports, for test_mpi_identical.py to compare.

    mpirun -np N pvbatch mpi_correct_cases.py PLUGIN GOLDEN_DIR OUT_DIR CASE... 
    pvpython mpi_correct_cases.py PLUGIN GOLDEN_DIR OUT_DIR CASE... --connect HOST:PORT

For each case (the name of its expected file, without .tsv) OUT_DIR/<case>/ receives the
corrected table as the Joint Sequence Writer writes it, and report.json: the number of
processes, and for each process the joints of its piece, its field-data totals and its
artifact table. Last, a table is written into a folder that does not exist: the processes
must all stop (none left waiting for the others) and leave no file; failed_write.json
says what was left."""
import json
import os
import sys

from jitter_test_support import arguments, golden_cases

PLUGIN, GOLDEN, rest = arguments()
connect = None
if "--connect" in rest:
    at = rest.index("--connect")
    connect = rest[at + 1]
    del rest[at:at + 2]
out_dir, wanted = rest[0], rest[1:]

from paraview import simple, servermanager

if connect:
    host, port = connect.rsplit(":", 1)
    simple.Connect(host, int(port))
    simple.LoadPlugin(PLUGIN, remote=True, ns=vars(simple))
simple.LoadPlugin(PLUGIN, remote=False, ns=vars(simple))

processes = servermanager.ActiveConnection.GetNumberOfDataPartitions()
METHODS = {"default": "Default", "linear": "Linear", "cubic": "Cubic", "pchip": "PCHIP",
           "akima": "Akima", "interp1d_linear": "Linear", "interp1d_cubic": "Cubic",
           "interp1d_nearest": "Nearest", "interp1d_nearest-up": "Nearest Up",
           "interp1d_previous": "Previous", "interp1d_next": "Next", "interp1d_zero": "Zero",
           "interp1d_slinear": "SLinear", "interp1d_quadratic": "Quadratic"}
UNITS = {"poses": "Poses", "s": "Seconds", "ms": "Milliseconds"}


def table_rows(table):
    columns = [table.GetColumn(c) for c in range(table.GetNumberOfColumns())]
    header = [column.GetName() for column in columns]
    rows = []
    for r in range(table.GetNumberOfRows()):
        rows.append([repr(column.GetValue(r)) if isinstance(column.GetValue(r), float)
                     else str(column.GetValue(r)) for column in columns])
    return header, rows


def field_totals(data):
    return {name: data.GetFieldData().GetAbstractArray(name).GetValue(0)
            for name in ("NumberOfTwitches", "NumberOfJumps", "NumberOfCorrectedPoints")}


cases = {os.path.splitext(os.path.basename(c["expected"]))[0]: c for c in golden_cases(GOLDEN)}
for name in wanted:
    case = cases[name]
    target = os.path.join(out_dir, name)
    os.makedirs(target, exist_ok=True)
    reader = simple.JointSequenceReader(FileName=os.path.join(GOLDEN, case["input"]))
    corrector = simple.JitterCorrection(
        Input=reader, VelocityThreshold=case["velocity_threshold"], Window=case["window"],
        WindowUnit=UNITS[case["window_unit"]], InterpolationMethod=METHODS[case["method"]])
    writer = simple.JointSequenceWriter(Input=corrector,
                                        FileName=os.path.join(target, "corrected.tsv"))
    writer.UpdatePipeline()

    time = reader.TimestepValues[len(reader.TimestepValues) // 2]
    corrector.UpdatePipeline(time)
    report = {"processes": processes, "pieces": []}
    for rank in range(processes):
        # An integer asks for that one process's output rather than the gathered whole.
        piece = servermanager.Fetch(corrector, rank)
        events = servermanager.Fetch(corrector, rank, None, 1)
        speeds = servermanager.Fetch(corrector, rank, None, 2)
        names = piece.GetPointData().GetAbstractArray("JointName")
        report["pieces"].append({
            "joints": [names.GetValue(j) for j in range(piece.GetNumberOfPoints())],
            "totals": field_totals(piece),
            "processing_steps": piece.GetFieldData().GetAbstractArray(
                "processing_steps").GetValue(0),
            "events": table_rows(events),
            "speeds": table_rows(speeds),
        })
    with open(os.path.join(target, "report.json"), "w") as handle:
        json.dump(report, handle, indent=1)
    for proxy in (writer, corrector, reader):
        simple.Delete(proxy)
    print("%s: corrected on %d processes" % (name, processes))

reader = simple.JointSequenceReader(FileName=os.path.join(GOLDEN, "steady30.tsv"))
corrector = simple.JitterCorrection(Input=reader)
impossible = os.path.join(out_dir, "no-such-folder", "corrected.tsv")
writer = simple.JointSequenceWriter(Input=corrector, FileName=impossible)
writer.UpdatePipeline()
left = sorted(os.listdir(out_dir))
with open(os.path.join(out_dir, "failed_write.json"), "w") as handle:
    json.dump({"left": left}, handle)
