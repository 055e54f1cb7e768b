"""Benchmark (not a test): contour extraction frames per second at 320x240 on one core.

Run: .venv/bin/python benchmarks/tactile_bench.py

``*_fps`` is frames per second of wall time; ``*_cpu_fps`` per second of this process's CPU
time, which is what one free core would give when other jobs share the machine.
"""

from __future__ import annotations

import json
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
import cv2
import numpy as np

from skilltransfer.tactile import extract
from skilltransfer.tactile.render import background, render
from skilltransfer.tactile.shapes import cup_contact


def main() -> None:
    cv2.setNumThreads(1)
    rng = np.random.default_rng(0)
    ref = background(noise_std=1.0, rng=rng)
    frames = [
        render(cup_contact(a, rng).height_map, 1.0, noise_std=1.0, rng=rng)
        for a in (10, 50, 90, 130)
    ]
    result = {}
    for method in ("adaptive", "fixed"):
        for with_ref in (True, False):
            n, start, cpu = 0, time.perf_counter(), time.process_time()
            while time.perf_counter() - start < 3.0:
                extract(frames[n % 4], ref if with_ref else None, method)
                n += 1
            key = f"{method}{'' if with_ref else '_no_reference'}"
            result[f"{key}_fps"] = round(n / (time.perf_counter() - start), 1)
            result[f"{key}_cpu_fps"] = round(n / (time.process_time() - cpu), 1)
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
