"""The Python binding's cost: agpush.describe("agosf-3") on milk_world.pcd
(13 704 points) from Python, against the same C++ calls timed inside the module
(agpush._core._describe_seconds_in_cpp), alternating in one process.

  PYTHONPATH=build/python /usr/bin/python3 tools/scripts/bench/python_describe.py [ROUNDS]
"""
import os
import statistics
import sys
import time

import numpy as np

import agpush
from agpush import _core

here = os.path.dirname(os.path.abspath(__file__))
kinect = os.path.join(here, "..", "..", "..", "..", "shared", "data", "kinect")
points, viewpoint = agpush.read_cloud(os.path.join(kinect, "milk_world.pcd"))
trajectory = np.loadtxt(os.path.join(kinect, "milk_push.csv"), delimiter=",", skiprows=1)
rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 7
repeats = 5

python, cpp = [], []
agpush.describe(points, viewpoint, trajectory=trajectory)  # warm-up
for _ in range(rounds):
    start = time.perf_counter()
    for _ in range(repeats):
        agpush.describe(points, viewpoint, trajectory=trajectory, descriptors=["agosf-3"])
    python.append((time.perf_counter() - start) / repeats)
    cpp.append(_core._describe_seconds_in_cpp(points, viewpoint, trajectory, "agosf-3", repeats))

p, c = statistics.median(python), statistics.median(cpp)
print(f"describe agosf-3, {len(points)} points, median of {rounds} rounds x {repeats} calls")
print(f"{'path':<28}{'ms per call':>12}")
print(f"{'C++ in-process':<28}{c * 1e3:>12.2f}")
print(f"{'agpush.describe (Python)':<28}{p * 1e3:>12.2f}")
print(f"{'Python / C++':<28}{p / c:>12.3f}")
