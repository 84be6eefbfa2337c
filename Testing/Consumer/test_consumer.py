# SPDX-License-Identifier: BSD-3-Clause
"""Installs this build, then builds and runs Testing/Consumer against the install with
find_package(JitterCorrection), as an application of its own would.

    python3 test_consumer.py CMAKE BUILD_DIR VTK_DIR SAMPLE WORK_DIR
"""
import os
import shutil
import subprocess
import sys

CMAKE, BUILD, VTK_DIR, SAMPLE, WORK = sys.argv[1:6]
HERE = os.path.dirname(os.path.abspath(__file__))
prefix = os.path.join(WORK, "prefix")
shutil.rmtree(WORK, ignore_errors=True)


def run(command):
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if result.returncode != 0:
        sys.exit("%s\nfailed:\n%s" % (" ".join(command), result.stdout))
    return result.stdout


run([CMAKE, "--install", BUILD, "--prefix", prefix])
package = [os.path.join(root, name) for root, _, names in os.walk(prefix) for name in names
           if name == "JitterCorrectionConfig.cmake"]
if not package:
    sys.exit("the install has no JitterCorrectionConfig.cmake")
consumer = os.path.join(WORK, "consumer")
run([CMAKE, "-S", HERE, "-B", consumer, "-DCMAKE_BUILD_TYPE=Release",
     "-DCMAKE_PREFIX_PATH=" + prefix, "-DVTK_DIR=" + VTK_DIR])
run([CMAKE, "--build", consumer])
output = run([os.path.join(consumer, "correct-take"), SAMPLE, os.path.join(WORK, "out.tsv")])
expected = "NumberOfJumps=6\nNumberOfTwitches=4\nNumberOfCorrectedPoints=29\n"
if output != expected:
    sys.exit("correct-take printed:\n%s\nexpected:\n%s" % (output, expected))
if not os.path.getsize(os.path.join(WORK, "out.tsv")):
    sys.exit("correct-take wrote an empty table")
print("an application built with find_package(JitterCorrection) corrected the sample")
