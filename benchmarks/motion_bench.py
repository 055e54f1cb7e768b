"""Benchmark (not a test): A* planning on the shipped cabinet workspaces at 1 cm, side by side
with OMPL's RRTConnect and PRM* on the same voxel collision checker.

Queries per scene, with the joint open (cups reachable): home -> above each cup, above each cup
-> the place spot, and home -> behind the cabinet (a detour); plus home -> the handle pre-grasp
with the joint closed. Every planner gets the same map, gripper radius (3 cm) and queries; path
length, smallest clearance and the paper's collision loss (delta 3 cm) are measured the same way
on the densified path. OMPL is optional (``pip install ompl==2.0.1``).

Run: .venv/bin/python benchmarks/motion_bench.py [--repeats 5] [--ompl-time 1.0]
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from skilltransfer.library import open_library, scene_from_mjcf, shipped_scene
from skilltransfer.motion import build_voxel_map, plan_path, pregrasp_point
from skilltransfer.motion.astar import densify, path_metrics

HOME = np.array([-0.3, 0.0, 0.3])
DELTA = 0.03
RADIUS = 0.03


def workspaces(lib):
    """(scene, voxel map, [(label, start, goal)]) for each shipped scene."""
    for scene in ("drawer_cabinet", "door_cabinet"):
        lib.put_scene(scene_from_mjcf(shipped_scene(scene)))
        graph = lib.get_scene(scene)
        handle = next(p.name for p in graph.parts if p.category == "handle")
        req = lib.require(scene, "approach", "gripper", handle)
        closed = build_voxel_map(graph, 0.01, RADIUS, exclude=(handle,))
        yield scene, closed, [("pregrasp", HOME, pregrasp_point(req))]
        opened = lib.obtain(scene, [(handle, "joint_position", "open")])
        cups = [np.asarray(p.center) + np.array([0, 0, 0.15]) for p in opened.parts if p.movable]
        cabinet = opened.part(opened.part(handle).object)
        behind = np.array([cabinet.box.upper[0] + 0.1, 0.0, 0.15])
        queries = [
            *[("to cup", HOME, c) for c in cups],
            *[("to place", c, np.array([-0.15, -0.25, 0.15])) for c in cups],
            ("detour", HOME, behind),
        ]
        yield scene, build_voxel_map(opened, 0.01, RADIUS), queries


def measure(vmap, points: np.ndarray, ms: float) -> dict:
    length, clearance, loss = path_metrics(vmap, densify(points, vmap.resolution / 2), DELTA)
    return {"ms": ms, "length_m": length, "min_clearance_m": clearance, "collision_loss": loss}


def astar(vmap, a, b) -> dict:
    path = plan_path(vmap, a, b, delta=DELTA)
    return measure(vmap, path.waypoints, path.planning_ms)


def ompl_planner(name: str, seconds: float):
    from ompl import base as ob
    from ompl import geometric as og

    def solve(vmap, a, b) -> dict | None:
        space = ob.RealVectorStateSpace(3)
        bounds = ob.RealVectorBounds(3)
        hi = vmap.origin + (np.asarray(vmap.shape) - 1) * vmap.resolution
        for k in range(3):
            bounds.setLow(k, float(vmap.origin[k]))
            bounds.setHigh(k, float(hi[k]))
        space.setBounds(bounds)
        setup = og.SimpleSetup(space)

        def valid(state) -> bool:
            p = np.array([state[0], state[1], state[2]])
            return bool(vmap.clearance(p)[0] >= vmap.gripper_radius)

        setup.setStateValidityChecker(valid)
        info = setup.getSpaceInformation()
        info.setStateValidityCheckingResolution(vmap.resolution / float(np.max(hi - vmap.origin)))
        setup.setPlanner(getattr(og, name)(info))
        start, goal = space.allocState(), space.allocState()
        for k in range(3):
            start[k], goal[k] = float(a[k]), float(b[k])
        setup.setStartAndGoalStates(start, goal)
        t0 = time.perf_counter()
        solved = setup.solve(seconds)
        if not solved or not setup.haveExactSolutionPath():
            return None
        setup.simplifySolution()
        ms = 1000 * (time.perf_counter() - t0)
        path = setup.getSolutionPath()
        pts = np.array(
            [[path.getState(i)[k] for k in range(3)] for i in range(path.getStateCount())]
        )
        return measure(vmap, pts, ms)

    return solve


def summarise(rows: list[dict | None]) -> dict:
    ok = [r for r in rows if r is not None]
    med = {k: round(statistics.median(r[k] for r in ok), 4) for k in ok[0]} if ok else {}
    return {"solved": f"{len(ok)}/{len(rows)}", **{f"median_{k}": v for k, v in med.items()}}


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--ompl-time", type=float, default=1.0, help="s per OMPL query")
    args = parser.parse_args()
    planners = {"A*": astar}
    try:
        from ompl import util as ompl_util

        ompl_util.setLogLevel(ompl_util.LOG_WARN)  # keep stdout for the JSON
        planners["RRTConnect"] = ompl_planner("RRTConnect", args.ompl_time)
        planners["PRMstar"] = ompl_planner("PRMstar", args.ompl_time)
    except ImportError:
        print("ompl is not installed: A* only (pip install ompl==2.0.1)")
    rows: dict[str, dict[str, list]] = {}
    detours: dict[str, dict[str, dict | None]] = {}
    with tempfile.TemporaryDirectory() as tmp, open_library(Path(tmp) / "lib") as lib:
        for scene, vmap, queries in workspaces(lib):
            for label, a, b in queries:
                astar(vmap, a, b)  # numba compile or cache load outside the timing
                for name, solve in planners.items():
                    for _ in range(args.repeats if name == "A*" else 1):
                        result = solve(vmap, a, b)
                        rows.setdefault(scene, {}).setdefault(name, []).append(result)
                    if label == "detour":
                        detours.setdefault(scene, {})[name] = result
    out = {
        scene: {name: {**summarise(r), "detour": detours[scene][name]} for name, r in by.items()}
        for scene, by in rows.items()
    }
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
