#!/usr/bin/env python3
"""Writes what jitter-correct makes of every reference case, and of the committed sample
recordings with every method, into one folder: the tables and the printed counts.

    python3 Utilities/write_case_outputs.py JITTER_CORRECT OUT_DIR

Run it with two builds (before and after a change that must not change behaviour) and
compare the folders with `diff -r`: every file must be byte-identical.
"""
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REFERENCE = os.path.join(ROOT, "Testing", "Data", "Reference")
DATA = os.path.join(ROOT, "Testing", "Data")
METHODS = ("default", "linear", "cubic", "pchip", "akima")


def run(tool, out_dir, name, arguments):
    output = os.path.join(out_dir, name)
    result = subprocess.run([tool, arguments[0], output] + arguments[1:],
                            capture_output=True, text=True, timeout=300)
    with open(output + ".log", "w") as log:
        log.write("exit %d\n%s%s" % (result.returncode, result.stdout, result.stderr))


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    tool, out_dir = sys.argv[1], sys.argv[2]
    os.makedirs(out_dir, exist_ok=True)
    cases = []
    for name in ("cases.json", "cases-interp1d.json"):
        with open(os.path.join(REFERENCE, name)) as handle:
            cases += json.load(handle)
    for case in cases:
        name = os.path.basename(case["expected"])
        run(tool, out_dir, name, [os.path.join(REFERENCE, case["input"]),
                                  "--threshold", repr(case["velocity_threshold"]),
                                  "--window", repr(case["window"]),
                                  "--window-unit", case["window_unit"],
                                  "--method", case["method"]])
    for sample in ("sample_recording.tsv", "sample_recording_qtm.tsv", "sample_recording.trc"):
        for method in METHODS:
            for extension in (".tsv", ".csv"):
                run(tool, out_dir, "%s_%s%s" % (sample, method, extension),
                    [os.path.join(DATA, sample), "--method", method, "--zeros-missing"])
    print("write_case_outputs: %d files in %s" % (len(os.listdir(out_dir)), out_dir))


if __name__ == "__main__":
    main()
