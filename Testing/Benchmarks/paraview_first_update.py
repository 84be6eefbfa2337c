# SPDX-License-Identifier: BSD-3-Clause
"""The first full update of a recording through ParaView's own pipeline, as the GUI and
pvpython users run it: Joint Sequence Reader -> Jitter Correction with paraview.simple,
UpdatePipeline() on the filter, new proxies for each run. Prints one line of JSON: the
fastest update of the runs, in seconds, the reader's executions in that run (counted on
its client-side object), the SMP backend the process started with, and the fastest run
from the reader's creation on (what a user waits from File > Open to the corrected
recording) with its parts: the reader's proxy made (ParaView asks for its information
then, and the reader parses the file), the filter's proxy made, the update.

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
whole = None
for _ in range(RUNS):
    opened = time.perf_counter()
    reader = simple.JointSequenceReader(FileName=RECORDING)
    executions = []
    reader.GetClientSideObject().AddObserver("StartEvent", lambda *_: executions.append(1))
    made = time.perf_counter()
    corrector = simple.JitterCorrection(Input=reader)
    start = time.perf_counter()
    corrector.UpdatePipeline()
    done = time.perf_counter()
    seconds = done - start
    found = corrector.GetDataInformation().GetNumberOfPoints()
    if found <= 0:
        raise SystemExit("the filter gave no points: the recording was not corrected")
    if best is None or seconds < best["seconds"]:
        best = {"seconds": seconds, "reader_executions": len(executions)}
    if whole is None or done - opened < whole["from_open_s"]:
        whole = {"from_open_s": done - opened, "reader_made_s": made - opened,
                 "filter_made_s": start - made, "update_s": seconds}
    simple.Delete(corrector)
    simple.Delete(reader)
    del corrector, reader
best["backend"] = vtkSMPTools.GetBackend()
best.update(whole)
print(json.dumps(best))
