"""One entry point for task-level transfer: reference task + new scene -> validated plan report."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

from pydantic import BaseModel

from skilltransfer.library.scene import SceneGraph
from skilltransfer.library.store import LibraryStore
from skilltransfer.library.task import Subtask
from skilltransfer.task.errors import PlanningFailed, TaskTransferError
from skilltransfer.task.llm import LLMPlanner
from skilltransfer.task.offline import OfflinePlanner
from skilltransfer.task.validate import validate_plan


class PlanReport(BaseModel):
    planner: str
    task: str
    scene: str
    target: str | None
    subtasks: list[Subtask]
    valid: bool
    violations: list[tuple[int, str]]
    llm_calls: int
    planning_ms: float
    final_scene: SceneGraph | None = None

    def to_json(self) -> dict[str, Any]:
        """The documented JSON of ``skilltransfer plan --json``."""
        return {
            "planner": self.planner,
            "task": self.task,
            "scene": self.scene,
            "subtasks": [
                {
                    "order": i,
                    "action": s.action,
                    "actor": s.actor,
                    "target": s.target,
                    "require": [list(x) for x in s.require],
                    "obtain": [list(x) for x in s.obtain],
                }
                for i, s in enumerate(self.subtasks)
            ],
            "valid": self.valid,
            "violations": [{"order": o, "reason": r} for o, r in self.violations],
            "llm_calls": self.llm_calls,
        }


def jointed_object(graph: SceneGraph) -> str | None:
    """The one object of the scene with a joint, if there is exactly one."""
    objects = {graph.part(j.child).object for j in graph.joints()}
    return objects.pop() if len(objects) == 1 else None


def plan_transfer(
    lib: LibraryStore,
    reference: str,
    scene: str,
    task_text: str,
    planner: str = "offline",
    model: str = "gpt-4o",
    base_url: str | None = None,
    max_retries: int = 2,
    cache_dir: str | Path | None = None,
) -> PlanReport:
    """Transfer the stored task ``reference`` to the stored scene ``scene``."""
    ref_task = lib.get_task(reference)
    ref_graph, graph = lib.get_scene(ref_task.scene), lib.get_scene(scene)
    start = time.perf_counter()

    def report(
        target: str | None,
        subtasks: list[Subtask],
        violations: list[tuple[int, str]],
        llm_calls: int,
        final: SceneGraph | None,
    ) -> PlanReport:
        return PlanReport(
            planner=planner,
            task=task_text,
            scene=scene,
            target=target,
            subtasks=subtasks,
            valid=final is not None and not violations,
            violations=violations,
            llm_calls=llm_calls,
            planning_ms=1000 * (time.perf_counter() - start),
            final_scene=final,
        )

    if planner == "offline":
        plan = OfflinePlanner().plan(ref_task, ref_graph, graph, task_text)
        result = validate_plan(plan, graph)
        return report(
            plan.target,
            result.plan.subtasks,
            [(v.order, v.reason) for v in result.violations],
            0,
            result.final_scene,
        )
    if planner != "llm":
        raise TaskTransferError(f"--planner: expected offline or llm, not {planner!r}")
    llm = LLMPlanner(model=model, base_url=base_url, max_retries=max_retries, cache_dir=cache_dir)
    target = jointed_object(graph)
    try:
        plan, result = llm.plan(ref_task, ref_graph, graph, task_text, target=target)
    except PlanningFailed as exc:
        return report(target, exc.subtasks, exc.violations, llm.calls, None)
    return report(target, plan.subtasks, [], llm.calls, result.final_scene)
