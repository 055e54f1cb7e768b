"""Benchmark (not a test): contour extraction frames per second at 320x240 on one core.

Run: .venv/bin/python benchmarks/tactile_bench.py [--seconds 3]

Two frame sets, both taxim renders with image noise (sigma 1 of 255):

- ``ridged_cup``: four striped-cup contacts at 10, 50, 90 and 130 degrees, about 8000 edge
  maxima and 60-90 Hough segments a frame: the heaviest frames of the in-hand pose estimate.
- ``mixed``: one frame of each of the paper's shapes (Table II) and one no-contact frame.

Each set is timed adaptive and fixed, with and without the no-contact reference frame (without
one, faint contacts are often not detected, and such frames skip the Hough step). ``*_fps`` is
frames per second of wall time; ``*_cpu_fps`` per second of this process's CPU time, which is
what one free core would give when other jobs share the machine.
"""

from __future__ import annotations

import argparse
import json
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
import cv2
import numpy as np

from skilltransfer.tactile import extract
from skilltransfer.tactile.render import background, render
from skilltransfer.tactile.shapes import SHAPES, cup_contact, make_shape


def frame_sets(rng: np.random.Generator) -> tuple[np.ndarray, dict[str, list[np.ndarray]]]:
    ref = background(noise_std=1.0, rng=rng)
    cups = [
        render(cup_contact(a, rng).height_map, 1.0, noise_std=1.0, rng=rng)
        for a in (10, 50, 90, 130)
    ]
    shapes = [render(make_shape(k, rng).height_map, 1.0, noise_std=1.0, rng=rng) for k in SHAPES]
    return ref, {"ridged_cup": cups, "mixed": [*shapes, background(noise_std=1.0, rng=rng)]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=3.0, help="timing per configuration")
    args = parser.parse_args()
    cv2.setNumThreads(1)
    ref, sets = frame_sets(np.random.default_rng(0))
    result: dict[str, dict[str, float]] = {}
    for name, frames in sets.items():
        row = result.setdefault(name, {})
        for method in ("adaptive", "fixed"):
            for with_ref in (True, False):
                n, start, cpu = 0, time.perf_counter(), time.process_time()
                while time.perf_counter() - start < args.seconds:
                    extract(frames[n % len(frames)], ref if with_ref else None, method)
                    n += 1
                key = f"{method}{'' if with_ref else '_no_reference'}"
                row[f"{key}_fps"] = round(n / (time.perf_counter() - start), 1)
                row[f"{key}_cpu_fps"] = round(n / (time.process_time() - cpu), 1)
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
