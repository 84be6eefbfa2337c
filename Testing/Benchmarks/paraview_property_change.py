# SPDX-License-Identifier: BSD-3-Clause
"""A property change through ParaView's own pipeline, as a pvpython script or the GUI's
Apply makes it: Joint Sequence Reader -> Jitter Correction with paraview.simple, the
velocity threshold set (a new value each time, too close to the last to change the result)
and UpdatePipeline() on the filter, once on one thread and once on the plugin's threads,
pair by pair, so that both see the machine of the same moment. One thread is what a
process with VTK_SMP_MAX_THREADS=1 has: the plugin then leaves ParaView's Sequential
backend as it is. Prints one line of JSON: the medians of the pairs in milliseconds, the
median of the pairs' ratios, the median page faults of a change on each thread count, the
reader's executions during the changes (counted on its client-side object; 0 when the
filter keeps the recording it gathered) and the filter's.

    pvpython paraview_property_change.py PLUGIN RECORDING [PAIRS [METHOD]]
"""
import json
import os
import resource
import statistics
import sys
import time

from paraview import simple

PLUGIN, RECORDING = sys.argv[1], sys.argv[2]
PAIRS = int(sys.argv[3]) if len(sys.argv) > 3 else 15
METHOD = sys.argv[4] if len(sys.argv) > 4 else "Default"


def use_threads(one):
    # Read by the plugin at every execution (SmpThreads.h).
    if one:
        os.environ["VTK_SMP_MAX_THREADS"] = "1"
    else:
        os.environ.pop("VTK_SMP_MAX_THREADS", None)


simple.LoadPlugin(PLUGIN, ns=vars(simple))
os.environ.pop("VTK_SMP_BACKEND_IN_USE", None)
reader = simple.JointSequenceReader(FileName=RECORDING)
executions = []
reader.GetClientSideObject().AddObserver("StartEvent", lambda *_: executions.append(1))
corrector = simple.JitterCorrection(Input=reader)
corrector.InterpolationMethod = METHOD
corrector.UpdatePipeline()
if corrector.GetDataInformation().GetNumberOfPoints() <= 0:
    raise SystemExit("the filter gave no points: the recording was not corrected")
gathered = len(executions)
# The filter's executions: one correction each once the recording is gathered.
corrections = []
corrector.GetClientSideObject().AddObserver("StartEvent", lambda *_: corrections.append(1))

seconds = {True: [], False: []}
faults = {True: [], False: []}
ratios = []
change = 0
for _ in range(PAIRS):
    pair = {}
    for one in (True, False):
        use_threads(one)
        change += 1
        faulted = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
        start = time.perf_counter()
        corrector.VelocityThreshold = 1.0 + 1e-12 * (change % 2)
        corrector.UpdatePipeline()
        pair[one] = time.perf_counter() - start
        faults[one].append(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - faulted)
        seconds[one].append(pair[one])
    ratios.append(pair[True] / pair[False])
use_threads(False)
if len(corrections) != 2 * PAIRS:
    raise SystemExit("the filter executed %d times for %d property changes"
                     % (len(corrections), 2 * PAIRS))
print(json.dumps({
    "method": METHOD,
    "pairs": PAIRS,
    "one_thread_ms": statistics.median(seconds[True]) * 1e3,
    "threads_ms": statistics.median(seconds[False]) * 1e3,
    "ratio_median": statistics.median(ratios),
    "one_thread_faults": statistics.median(faults[True]),
    "threads_faults": statistics.median(faults[False]),
    "reader_executions": len(executions) - gathered,
    "filter_executions": len(corrections),
}))
