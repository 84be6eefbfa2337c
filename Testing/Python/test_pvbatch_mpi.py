# SPDX-License-Identifier: BSD-3-Clause
"""Under mpirun pvbatch: the plugin loads on every rank and the filter runs on the golden
input without error, with the reference totals."""
import os
import sys

from jitter_test_support import arguments, fetch_step, field_value, load_plugin

PLUGIN, GOLDEN, _ = arguments()
simple = load_plugin(PLUGIN)
from paraview import servermanager

controller = servermanager.vtkProcessModule.GetProcessModule().GetGlobalController()
processes = controller.GetNumberOfProcesses() if controller else 1
print("processes:", processes)
if processes < 2:
    sys.exit("expected to run on at least 2 MPI processes, got %d" % processes)

reader = simple.JointSequenceReader(FileName=os.path.join(GOLDEN, "steady30.tsv"))
corrector = simple.JitterCorrection(Input=reader, VelocityThreshold=1.0, Window=5)
data = fetch_step(corrector, reader.TimestepValues[10])
failures = []
if data.GetNumberOfPoints() != 5:
    failures.append("expected 5 joints, got %d" % data.GetNumberOfPoints())
for name, want in (("NumberOfJumps", 46), ("NumberOfTwitches", 24),
                   ("NumberOfCorrectedPoints", 226)):
    got = field_value(data, name)
    if got != want:
        failures.append("%s: expected %d, got %s" % (name, want, got))
if failures:
    sys.exit("\n".join(failures))
print("pvbatch on %d processes: 5 joints, 46 jumps, 24 twitches, 226 corrected points" % processes)
