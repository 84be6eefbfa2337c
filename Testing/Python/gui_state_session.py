# SPDX-License-Identifier: BSD-3-Clause
"""Run inside a new ParaView client (by test_gui_window.py): loads the state another client
saved, and saves the corrected recording of its Jitter Correction."""
import json
import os

result = {"errors": []}
try:
    import paraview.simple as simple
    simple.LoadState(os.environ["JITTER_STATE"])
    corrector = simple.FindSource("JitterCorrection1")
    # The values as the proxy holds them (the enumerations as numbers).
    result["properties"] = [corrector.SMProxy.GetProperty(name).GetElement(0) for name in
                            ("WindowUnit", "Window", "InterpolationMethod", "CorrectJumps",
                             "KeepInputPositions")]
    simple.SaveData(os.environ["JITTER_RELOADED"], proxy=corrector)
except BaseException as error:  # reported to the test, which fails on it
    result["errors"].append(repr(error))
finally:
    try:
        with open(os.environ["JITTER_RESULT"], "w") as handle:
            json.dump(result, handle, default=repr)
    finally:
        os._exit(0)  # leave the client at once, whatever happened
