"""Benchmark (not a test): A* planning time on the shipped cabinet workspaces at 1 cm.

Queries per scene: home -> handle pre-grasp (closed), then with the joint open: home -> above
each cup, above a cup -> the place spot; and home -> behind the cabinet (a long detour). Run:
.venv/bin/python benchmarks/motion_bench.py
"""

from __future__ import annotations

import json
import statistics
import tempfile
from pathlib import Path

import numpy as np

from skilltransfer.library import open_library, scene_from_mjcf, shipped_scene
from skilltransfer.motion import build_voxel_map, plan_path, pregrasp_point

HOME = np.array([-0.3, 0.0, 0.3])


def main() -> None:
    out = {}
    with tempfile.TemporaryDirectory() as tmp, open_library(Path(tmp) / "lib") as lib:
        for scene in ("drawer_cabinet", "door_cabinet"):
            lib.put_scene(scene_from_mjcf(shipped_scene(scene)))
            graph = lib.get_scene(scene)
            handle = next(p.name for p in graph.parts if p.category == "handle")
            req = lib.require(scene, "approach", "gripper", handle)
            vmap = build_voxel_map(graph, 0.01, exclude=(handle,))
            pre = pregrasp_point(req)
            times = [plan_path(vmap, HOME, pre, delta=0.03).planning_ms for _ in range(5)]
            opened = lib.obtain(scene, [(handle, "joint_position", "open")])  # cups reachable
            vmap = build_voxel_map(opened, 0.01)
            graph = opened
            cups = [np.asarray(p.center) + np.array([0, 0, 0.15]) for p in graph.parts if p.movable]
            queries = [
                *[(HOME, c) for c in cups],
                *[(c, np.array([-0.15, -0.25, 0.15])) for c in cups],
            ]
            for _ in range(5):
                for a, b in queries:
                    times.append(plan_path(vmap, a, b, delta=0.03).planning_ms)
            detour = plan_path(vmap, HOME, [0.35, 0.0, 0.15], delta=0.03)
            out[scene] = {
                "voxels": list(vmap.shape),
                "queries": len(queries),
                "median_ms": round(statistics.median(times), 2),
                "max_ms": round(max(times), 2),
                "detour_behind_cabinet_ms": round(detour.planning_ms, 1),
                "detour_length_m": round(detour.length_m, 3),
            }
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
