"""Plan validation by symbolic execution on the state graph.

The validator starts from the scene's current state, and for each subtask in order checks that
its action exists, its actor and target exist and can play the action's roles, that a target
moved by a joint belongs to the task's target object, and that every Require state holds; then it
applies the Obtain states. Invalid plans must never be executed.
"""

from __future__ import annotations

from pydantic import BaseModel, Field

from skilltransfer.library.errors import LibraryError, UnknownActionError
from skilltransfer.library.scene import GRIPPER, SceneGraph
from skilltransfer.library.state import apply_obtain, describe, holds, joint_of
from skilltransfer.library.task import role_problem
from skilltransfer.library.vocabulary import Vocabulary, default_vocabulary
from skilltransfer.task.plan import Plan, complete_subtask


class Violation(BaseModel):
    order: int = Field(description="index of the subtask, from 0")
    reason: str


class Validation(BaseModel):
    valid: bool
    violations: list[Violation]
    plan: Plan = Field(description="the plan with vocabulary defaults filled in")
    final_scene: SceneGraph = Field(description="the scene after the valid prefix of the plan")


def validate_plan(plan: Plan, graph: SceneGraph, vocab: Vocabulary | None = None) -> Validation:
    """Execute ``plan`` symbolically on ``graph`` and report every violation."""
    vocab = vocab or default_vocabulary()
    state = graph
    violations: list[Violation] = []
    completed = []
    if not plan.subtasks:
        violations.append(Violation(order=0, reason="the plan has no subtasks"))
    for i, st in enumerate(plan.subtasks):
        problems = _static_problems(st.action, st.actor, st.target, plan.target, state, vocab)
        if problems:
            violations.extend(Violation(order=i, reason=p) for p in problems)
            completed.append(st)
            break  # later subtasks depend on this one's effect
        full = complete_subtask(st, state, vocab)
        completed.append(full)
        try:
            unmet = [s for s in full.require if not holds(state, s)]
        except LibraryError as exc:
            violations.append(Violation(order=i, reason=f"bad Require state: {exc}"))
            break
        for s in unmet:
            violations.append(
                Violation(
                    order=i,
                    reason=f"Require not met before {full.action} {full.target}: ({', '.join(s)}); "
                    f"now {s[0]} {s[1]} is {describe(state, s[0], s[1])}",
                )
            )
        if unmet:
            break
        try:
            at = full.parameters.get("at")
            state = apply_obtain(state, full.obtain, at=at if isinstance(at, list) else None)
        except LibraryError as exc:
            violations.append(Violation(order=i, reason=f"bad Obtain state: {exc}"))
            break
    completed.extend(plan.subtasks[len(completed) :])
    return Validation(
        valid=not violations,
        violations=violations,
        plan=plan.model_copy(update={"subtasks": completed}),
        final_scene=state,
    )


def _static_problems(
    action: str,
    actor: str,
    target: str,
    target_object: str | None,
    graph: SceneGraph,
    vocab: Vocabulary,
) -> list[str]:
    try:
        spec = vocab.resolve(action)
    except UnknownActionError as exc:
        return [str(exc)]
    unknown = [n for n in (actor, target) if n != GRIPPER and not graph.has_part(n)]
    if unknown:
        return [f"unknown part {n!r}: scene {graph.name!r} has no such part" for n in unknown]
    problem = role_problem(graph, spec, actor, target)
    if problem:
        return [problem]
    if spec.target == "jointed" and target_object is not None:
        owner = graph.part(joint_of(graph, target).child).object
        if owner != target_object:
            return [f"{target!r} is part of {owner!r}, not of the target object {target_object!r}"]
    return []
