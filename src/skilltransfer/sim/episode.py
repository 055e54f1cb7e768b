"""One simulated episode: a scene MJCF, a subtask sequence and a seed, against a library."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from skilltransfer.library.mjcf import scene_from_mjcf
from skilltransfer.library.scene import SceneGraph
from skilltransfer.library.store import LibraryStore
from skilltransfer.library.task import Subtask
from skilltransfer.sim.executor import RunReport, SubtaskResult, execute
from skilltransfer.sim.scene_env import make_scene_env
from skilltransfer.sim.video import FrameRecorder, headless_gl


def reset_scene(store: LibraryStore, scene_file: str | Path) -> SceneGraph:
    """Store the scene of ``scene_file`` with its initial state (a scene of that name already
    stored gets its state reset; its tasks stay)."""
    graph = scene_from_mjcf(scene_file)
    if graph.name in store.scene_names():
        store.update_scene(graph)  # a fresh state: nothing of an earlier episode carries over
    else:
        store.put_scene(graph)
    return graph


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
    fresh_library: bool = False,
    tactile: bool = False,
) -> tuple[RunReport, FrameRecorder | None, object]:
    """Reset the scene's state in ``store`` from its MJCF (unless ``fresh_library`` says it
    was just done), build (or reuse) the simulated env, reset it with ``seed`` and execute;
    with ``tactile``, the in-hand rotation is measured and corrected before every stack
    (:mod:`skilltransfer.sim.tactile_loop`). Returns the report, the frames and the env."""
    graph = scene_from_mjcf(scene_file) if fresh_library else reset_scene(store, scene_file)
    if record:
        headless_gl()
    if env is None:
        env = make_scene_env(scene_file, seed=seed, render=record)
    env.reseed(seed)
    env.reset()
    recorder = FrameRecorder(env) if record else None
    corrector = None
    if tactile:
        from skilltransfer.sim.tactile_loop import TactileCorrector

        corrector = TactileCorrector(seed)

        def before(prims, st):  # the tactile correction right before each stack
            if st.action == "stack":
                corrector.correct(prims)
            return None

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
    if corrector is not None:
        report.tactile = [r.model_dump() for r in corrector.readings]
    return report, recorder, env
