# SPDX-License-Identifier: BSD-3-Clause
"""The first full update of a recording through ParaView's own pipeline, as the GUI and
pvpython users run it: Joint Sequence Reader -> Jitter Correction with paraview.simple,
UpdatePipeline() on the filter, new proxies for each run. Prints one line of JSON: the
fastest of the runs, in seconds, the reader's executions in that run (counted on its
client-side object) and the SMP backend the process started with.

    pvpython paraview_first_update.py PLUGIN RECORDING [RUNS]
"""
import json
import sys
import time

from paraview import simple
from vtkmodules.vtkCommonCore import vtkSMPTools

PLUGIN, RECORDING = sys.argv[1], sys.argv[2]
RUNS = int(sys.argv[3]) if len(sys.argv) > 3 else 3

simple.LoadPlugin(PLUGIN, ns=vars(simple))
best = None
for _ in range(RUNS):
    reader = simple.JointSequenceReader(FileName=RECORDING)
    executions = []
    reader.GetClientSideObject().AddObserver("StartEvent", lambda *_: executions.append(1))
    corrector = simple.JitterCorrection(Input=reader)
    start = time.perf_counter()
    corrector.UpdatePipeline()
    seconds = time.perf_counter() - start
    found = corrector.GetDataInformation().GetNumberOfPoints()
    if found <= 0:
        raise SystemExit("the filter gave no points: the recording was not corrected")
    if best is None or seconds < best["seconds"]:
        best = {"seconds": seconds, "reader_executions": len(executions)}
    simple.Delete(corrector)
    simple.Delete(reader)
    del corrector, reader
best["backend"] = vtkSMPTools.GetBackend()
print(json.dumps(best))
