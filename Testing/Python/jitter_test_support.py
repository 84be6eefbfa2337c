# SPDX-License-Identifier: BSD-3-Clause
"""Helpers shared by the pvpython tests: loading the plugin, reading expected tables
with Python's own csv module (independently of the project's C++ parser), and fetching
one time step of a proxy's output."""
import csv
import json
import os
import sys


def arguments():
    """plugin path and golden folder, from the command line (as CTest passes them)."""
    if len(sys.argv) < 3:
        sys.exit("usage: pvpython %s PLUGIN GOLDEN_DIR [...]" % sys.argv[0])
    return sys.argv[1], sys.argv[2], sys.argv[3:]


def load_plugin(path):
    from paraview import simple
    simple.LoadPlugin(path, ns=vars(simple))
    return simple


def read_table(path):
    """(times, rows, joint names) of a joint table; rows[p] is the list of 3*J floats."""
    with open(path, newline="") as handle:
        sample = handle.read(4096)
        handle.seek(0)
        delimiter = "\t" if "\t" in sample else ","
        lines = [row for row in csv.reader(handle, delimiter=delimiter) if row]
    start = next(i for i, row in enumerate(lines) if row[0] == "Timestamp")
    header = lines[start]
    names = [header[i][:-2] for i in range(1, len(header), 3)]
    times, rows = [], []
    for row in lines[start + 1:]:
        times.append(float(row[0]))
        rows.append([float(value) for value in row[1:]])
    return times, rows, names


def golden_cases(golden_dir, method=None):
    """The cases of cases.json and cases-interp1d.json."""
    cases = []
    for name in ("cases.json", "cases-interp1d.json"):
        with open(os.path.join(golden_dir, name)) as handle:
            cases += json.load(handle)
    return [c for c in cases if method is None or c["method"] == method]


def fetch_step(proxy, time):
    from paraview import servermanager
    proxy.UpdatePipeline(time)
    return servermanager.Fetch(proxy)


def points_of(data):
    points = data.GetPoints()
    return [points.GetPoint(i) for i in range(data.GetNumberOfPoints())]


def field_value(data, name):
    array = data.GetFieldData().GetAbstractArray(name)
    return None if array is None else array.GetValue(0)
