"""One simulated episode: a scene MJCF, a subtask sequence and a seed, against a library."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from skilltransfer.library.mjcf import scene_from_mjcf
from skilltransfer.library.store import LibraryStore
from skilltransfer.library.task import Subtask
from skilltransfer.sim.executor import RunReport, SubtaskResult, execute
from skilltransfer.sim.scene_env import make_scene_env
from skilltransfer.sim.video import FrameRecorder, headless_gl


def run_episode(
    store: LibraryStore,
    scene_file: str | Path,
    subtasks: list[Subtask],
    seed: int,
    straight_line: bool = False,
    record: bool = False,
    on_subtask: Callable[[SubtaskResult], None] | None = None,
    before=None,
    env=None,
) -> tuple[RunReport, FrameRecorder | None, object]:
    """Reset the scene's state in ``store`` from its MJCF, build (or reuse) the simulated env,
    reset it with ``seed`` and execute. Returns the report, the frames and the primitives' env."""
    graph = scene_from_mjcf(scene_file)
    if graph.name in store.scene_names():
        store.update_scene(graph)  # a fresh state: nothing of an earlier episode carries over
    else:
        store.put_scene(graph)
    if record:
        headless_gl()
    if env is None:
        env = make_scene_env(scene_file, seed=seed, render=record)
    env.reseed(seed)
    env.reset()
    recorder = FrameRecorder(env) if record else None
    report = execute(
        env,
        store,
        graph.name,
        subtasks,
        seed=seed,
        straight_line=straight_line,
        on_subtask=on_subtask,
        on_step=recorder,
        before=before,
    )
    return report, recorder, env
