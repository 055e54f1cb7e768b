"""End to end: transfer the reference task to a scene and execute the plan in simulation.

Task level (the planner, validated on the state graph; an invalid plan is never executed),
motion level (A* on the voxel map, or straight lines for the ablation) and the simulated
success checks. Also the comparison of paper Table I over seeds with Wilson intervals.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
from pydantic import BaseModel

from skilltransfer.library import (
    REFERENCE_SCENE,
    REFERENCE_TASK,
    load_task_file,
    scene_from_mjcf,
    shipped_scene,
    shipped_task,
)
from skilltransfer.library.store import LibraryStore
from skilltransfer.sim.checks import OPENED_FRACTION
from skilltransfer.sim.executor import RunReport, SubtaskResult
from skilltransfer.task import plan_transfer
from skilltransfer.task.transfer import PlanReport


class TransferResult(BaseModel):
    plan: PlanReport
    run: RunReport | None
    planner: str
    straight_line: bool
    tactile: bool
    seconds: float

    @property
    def success(self) -> bool:
        return bool(self.plan.valid and self.run is not None and self.run.success)

    def summary(self) -> dict:
        """The keys ``skilltransfer run --json`` prints."""
        run = self.run.summary() if self.run else None
        return {
            "success": self.success,
            "seed": run["seed"] if run else None,
            "plan_valid": self.plan.valid,
            "subtasks": run["subtasks"] if run else [],
            "opened": run["opened"] if run else None,
            "stacked": run["stacked"] if run else False,
            "cups_stacked": run["cups_stacked"] if run else 0,
            "cups": run["cups"] if run else 0,
        }


def ensure_reference(store: LibraryStore, reference: str = REFERENCE_TASK) -> None:
    """Store the shipped reference scene and task when the library lacks them."""
    if reference in store.task_names():
        return
    if reference != REFERENCE_TASK:
        store.get_task(reference)  # raises a clear not-found error
    if REFERENCE_SCENE not in store.scene_names():
        store.put_scene(scene_from_mjcf(shipped_scene(REFERENCE_SCENE)))
    store.put_task(load_task_file(shipped_task(REFERENCE_TASK)))


def transfer_and_run(
    store: LibraryStore,
    scene_file: str | Path,
    task_text: str,
    seed: int,
    reference: str = REFERENCE_TASK,
    planner: str = "offline",
    straight_line: bool = False,
    tactile: bool = True,
    record: bool = False,
    on_plan: Callable[[PlanReport], None] | None = None,
    on_subtask: Callable[[SubtaskResult], None] | None = None,
    env=None,
    **planner_options,
):
    """Plan the transfer to the scene in ``scene_file`` and, when the plan is valid, execute it
    with ``seed``. Returns (result, frame recorder or None, env or None)."""
    from skilltransfer.sim import episode

    t0 = time.perf_counter()
    ensure_reference(store, reference)
    graph = episode.reset_scene(store, scene_file)
    plan = plan_transfer(
        store, reference, graph.name, task_text, planner=planner, **planner_options
    )
    if on_plan:
        on_plan(plan)
    run, recorder = None, None
    if plan.valid:
        run, recorder, env = episode.run_episode(
            store,
            scene_file,
            plan.subtasks,
            seed,
            straight_line=straight_line,
            record=record,
            on_subtask=on_subtask,
            env=env,
            fresh_library=True,
            tactile=tactile,
        )
    result = TransferResult(
        plan=plan,
        run=run,
        planner=planner,
        straight_line=straight_line,
        tactile=tactile,
        seconds=time.perf_counter() - t0,
    )
    return result, recorder, env


def wilson_interval(successes: int, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """The Wilson score interval of a success rate (scipy)."""
    if n == 0:
        return (0.0, 1.0)
    from scipy.stats import binomtest

    ci = binomtest(successes, n).proportion_ci(confidence_level=confidence, method="wilson")
    return float(ci.low), float(ci.high)


def method_summary(name: str, successes: list[bool], extra: dict | None = None) -> dict:
    k, n = int(sum(successes)), len(successes)
    lo, hi = wilson_interval(k, n)
    return {
        "method": name,
        "successes": k,
        "episodes": n,
        "rate": k / n if n else 0.0,
        "wilson95": [lo, hi],
        **(extra or {}),
    }


VARIANTS: tuple[tuple[str, bool, bool], ...] = (
    # (method, straight-line motion, tactile correction)
    ("ours", False, True),
    ("ours, no tactile", False, False),
    ("ours, straight-line", True, True),
)
SAC_METHOD = "SAC direct transfer"


def _opened(row: dict) -> bool:
    return bool(row.get("opened") and row["opened"]["fraction"] >= OPENED_FRACTION)


def _load_checkpoint(path: Path, scene: str, task: str) -> dict[str, dict[int, dict]]:
    """Per-method rows by seed from an earlier ``transfer.json`` of the same scene and task."""
    if not path.is_file():
        return {}
    try:
        old = json.loads(path.read_text())
    except json.JSONDecodeError as err:
        raise ValueError(
            f"{path}: not a transfer results JSON ({err}); move it or drop --resume"
        ) from err
    if not isinstance(old, dict) or not isinstance(old.get("per_episode", {}), dict):
        raise ValueError(f"{path}: not a transfer results JSON; move it or drop --resume")
    if old.get("scene") != scene or old.get("task") != task:
        raise ValueError(
            f"{path}: results are for scene {old.get('scene')!r} and task {old.get('task')!r}, "
            f"not {scene!r} and {task!r}; use another --out or drop --resume"
        )
    return {
        name: {int(r["seed"]): r for r in rows if r.get("seed") is not None}
        for name, rows in old.get("per_episode", {}).items()
    }


def sac_label(model: Path) -> str:
    """A SAC model's name in the results: its training directory (or checkpoint file) name."""
    model = Path(model)
    return model.stem if model.parent.name == "checkpoints" else model.parent.name or model.stem


def run_transfer_experiment(
    store: LibraryStore,
    scene_file: str | Path,
    task_text: str,
    episodes: int,
    out_dir: Path,
    sac_models: tuple[Path, ...] = (),
    resume: bool = False,
    progress: Callable | None = None,
) -> tuple[dict, Path, Path]:
    """Paper Table I over seeds 0..episodes-1, the same seeds for every method.

    Ours and its ablations (:data:`VARIANTS`), plus SAC direct transfer for each of
    ``sac_models`` (success = the door opened; ``sac_on_drawer`` has each model's success on
    the drawer it was trained on).
    ``transfer.json`` is rewritten after every episode; with ``resume`` the episodes it already
    holds are kept, not run again. ``progress(iterable, description)`` wraps the seed loops.
    """
    scene, js = str(scene_file), out_dir / "transfer.json"
    done = _load_checkpoint(js, scene, task_text) if resume else {}
    track = progress or (lambda it, description: it)
    per_episode: dict[str, list] = {}
    results: dict = {"episodes": episodes, "scene": scene, "task": task_text}

    def checkpoint(methods: list[dict], plot: bool = True) -> tuple[Path, Path]:
        full = {**results, "methods": methods, "per_episode": per_episode}
        return write_transfer_results(full, out_dir, plot=plot)

    methods: list[dict] = []
    for name, straight, tactile in VARIANTS:
        env, rows, cached = None, [], done.get(name, {})
        per_episode[name] = rows
        for seed in track(range(episodes), description=name):
            if seed in cached:
                rows.append(cached[seed])
                continue
            result, _, env = transfer_and_run(
                store, scene_file, task_text, seed, straight_line=straight, tactile=tactile, env=env
            )
            rows.append({**result.summary(), "seed": seed, "seconds": result.seconds})
            checkpoint(methods, plot=False)
        if env is not None:
            env.close()
        methods.append(
            method_summary(
                name,
                [r["success"] for r in rows],
                {
                    "opened_rate": float(np.mean([_opened(r) for r in rows])),
                    "mean_cups_stacked": float(np.mean([r["cups_stacked"] for r in rows])),
                },
            )
        )
        checkpoint(methods)
    if sac_models:
        results["sac_on_drawer"] = {}
    for model in sac_models:
        from skilltransfer.experiments.sac_baseline import evaluate

        label = sac_label(model)
        name, source = f"{SAC_METHOD} ({label})", f"SAC on the drawer ({label})"

        def rows(key: str, env_name: str, model: Path = model) -> list[dict]:
            cached = done.get(key, {})
            if all(seed in cached for seed in range(episodes)):
                return [cached[seed] for seed in range(episodes)]
            found = evaluate(model, env_name, episodes=episodes, seed=0, progress=progress)
            return found["per_episode"]

        door_rows = per_episode[name] = rows(name, "door")
        methods.append(
            method_summary(
                name,
                [r["success"] for r in door_rows],
                {
                    "opened_rate": float(np.mean([r["success"] for r in door_rows])),
                    "mean_opened_fraction": float(
                        np.mean([r["opened_fraction"] for r in door_rows])
                    ),
                    "note": "success = door opened; the policy has no stacking skill",
                    "model": str(model),
                },
            )
        )
        checkpoint(methods, plot=False)
        drawer_rows = per_episode[source] = rows(source, "drawer")
        checkpoint(methods, plot=False)
        results["sac_on_drawer"][label] = {
            **method_summary(source, [r["success"] for r in drawer_rows]),
            "mean_opened_fraction": float(np.mean([r["opened_fraction"] for r in drawer_rows])),
            "model": str(model),
        }
    js, png = checkpoint(methods)
    return {**results, "methods": methods, "per_episode": per_episode}, js, png


def write_transfer_results(results: dict, out_dir: Path, plot: bool = True) -> tuple[Path, Path]:
    """``transfer.json`` and (with ``plot``) ``transfer.png``, a bar chart with the Wilson
    intervals; returns both paths."""
    from skilltransfer.experiments.figures import pyplot, save

    out_dir.mkdir(parents=True, exist_ok=True)
    js = out_dir / "transfer.json"
    js.write_text(json.dumps(results, indent=2))
    if not plot:
        return js, out_dir / "transfer.png"
    plt = pyplot()
    methods = results["methods"]
    fig, ax = plt.subplots(figsize=(max(6.5, 1.9 * len(methods)), 3.8))
    rates = np.array([m["rate"] for m in methods])
    lo = np.array([m["wilson95"][0] for m in methods])
    hi = np.array([m["wilson95"][1] for m in methods])
    x = np.arange(len(methods))
    ax.bar(
        x,
        rates,
        color=(["tab:blue", "tab:orange", "tab:gray"] + ["tab:red", "tab:purple"] * 4)[
            : len(methods)
        ],
    )
    ax.errorbar(x, rates, yerr=[rates - lo, hi - rates], fmt="none", ecolor="k", capsize=4)
    ax.set_xticks(
        x,
        [
            f"{m['method'].replace(' (', chr(10) + '(')}\n{m['successes']}/{m['episodes']}"
            for m in methods
        ],
        fontsize=8,
    )
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("success rate (95% Wilson)")
    ax.set_title(f"drawer -> door transfer, {results['episodes']} seeds")
    png = save(fig, out_dir / "transfer.png")
    return js, png


def plot_run(report: RunReport, graph, out_dir: Path) -> list[Path]:
    """The end-effector path in 3-D with the scene's geoms, and the joint opening over time."""
    from skilltransfer.experiments.figures import pyplot, save

    plt = pyplot()
    out_dir.mkdir(parents=True, exist_ok=True)
    fig = plt.figure(figsize=(6, 5))
    ax = fig.add_subplot(projection="3d")
    for part in graph.parts:
        if part.category == "table":
            continue
        for g in part.geoms:
            lo, hi = g.lower, g.upper
            ax.bar3d(*lo, *(hi - lo), alpha=0.15, color="tab:brown" if not part.movable else "c")
    path = np.asarray(report.trace)
    if len(path):
        ax.plot(path[:, 0], path[:, 1], path[:, 2], "b-", lw=1, label="end effector")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.legend(loc="upper left")
    ax.set_title(f"{report.scene}, seed {report.seed}")
    paths = [save(fig, out_dir / "path3d.png")]
    fig, ax = plt.subplots(figsize=(6, 3))
    jt = np.asarray(report.joint_trace)
    if len(jt):
        ax.plot(jt[:, 0], jt[:, 1])
    name = report.opened.joint if report.opened else "joint"
    ax.set_xlabel("time (s)")
    ax.set_ylabel(f"{name} position (m or rad)")
    ax.set_title("joint opening over time")
    paths.append(save(fig, out_dir / "joint.png"))
    return paths
