"""Benchmark (not a test): simulation overhead and the reference task's success over seeds.

1. env steps/s of our SceneEnv (drawer scene) against robosuite's own ``Door`` env, same robot
   (IIWA), controller (OSC_POSE) and control frequency, in the same run: the overhead ratio.
2. ``sim run-reference`` on the shipped drawer task for seeds 0..N-1 (default 20).

Run: .venv/bin/python benchmarks/sim_bench.py [--seeds N] [--steps K]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

from skilltransfer.library import load_task_file, open_library, shipped_scene, shipped_task
from skilltransfer.sim.episode import run_episode
from skilltransfer.sim.scene_env import make_scene_env


def steps_per_second(env, steps: int) -> float:
    env.reset()
    rng = np.random.default_rng(0)
    actions = rng.uniform(-0.3, 0.3, size=(steps, env.action_dim))
    for a in actions[:20]:  # warm up
        env.step(a)
    t0 = time.perf_counter()
    for a in actions:
        env.step(a)
    return steps / (time.perf_counter() - t0)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--steps", type=int, default=500)
    args = parser.parse_args()
    import robosuite
    from robosuite.controllers import load_composite_controller_config

    ours = make_scene_env(shipped_scene("drawer_cabinet"))
    door = robosuite.make(
        "Door",
        robots="IIWA",
        controller_configs=load_composite_controller_config(controller=None, robot="IIWA"),
        has_renderer=False,
        has_offscreen_renderer=False,
        use_camera_obs=False,
        control_freq=20,
        ignore_done=True,
    )
    ours_sps = steps_per_second(ours, args.steps)
    door_sps = steps_per_second(door, args.steps)
    ours.close()
    door.close()
    out: dict = {
        "steps_per_s": {
            "scene_env_drawer": round(ours_sps, 1),
            "robosuite_door": round(door_sps, 1),
        },
        "overhead_ratio": round(door_sps / ours_sps, 3),
    }
    task = load_task_file(shipped_task("drawer_stack_cups"))
    results, env = [], None
    with tempfile.TemporaryDirectory() as tmp, open_library(Path(tmp) / "lib") as lib:
        for seed in tqdm(range(args.seeds), desc="reference task"):
            t0 = time.perf_counter()
            report, _, env = run_episode(
                lib, shipped_scene("drawer_cabinet"), task.subtasks, seed, env=env
            )
            failed = next((r for r in report.subtasks if not r.ok), None)
            results.append(
                {
                    "seed": seed,
                    "success": report.success,
                    "opened_fraction": round(report.opened.fraction, 3) if report.opened else None,
                    "failed": f"{failed.order} {failed.action}: {failed.reason}"
                    if failed
                    else None,
                    "seconds": round(time.perf_counter() - t0, 1),
                }
            )
    if env is not None:
        env.close()
    out["reference_task"] = {
        "successes": sum(r["success"] for r in results),
        "seeds": args.seeds,
        "episodes": results,
    }
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
