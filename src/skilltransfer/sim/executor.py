"""Execute a subtask sequence in simulation, step by step, against the skill library.

For every subtask the executor checks its Require states on the library's current scene (a
subtask whose Require does not hold is not run), asks the library's Require query for the
targets, runs the action primitive, and on success applies the subtask's Obtain to the library
with the state measured in the simulator (real joint positions, real object poses). It stops at
the first failure. At the end the world settles and the success checks run.
"""

from __future__ import annotations

from collections.abc import Callable

from pydantic import BaseModel, Field

from skilltransfer.library.state import unmet
from skilltransfer.library.store import LibraryStore
from skilltransfer.library.task import Subtask
from skilltransfer.sim.checks import Opened, Stacked, opened, settle, stacked
from skilltransfer.sim.primitives import Outcome, Primitives
from skilltransfer.task.plan import complete_subtask


class SubtaskResult(BaseModel):
    order: int
    action: str
    actor: str
    target: str
    ok: bool
    reason: str = ""
    steps: int = 0


class RunReport(BaseModel):
    success: bool
    seed: int
    scene: str
    subtasks: list[SubtaskResult]
    opened: Opened | None = None
    stacked: bool = False
    stacks: list[Stacked] = Field(default_factory=list)
    cups_stacked: int = 0
    cups: int = 0
    steps: int = 0
    tactile: list[dict] = Field(default_factory=list)
    """The tactile readings before each stack (empty without the tactile correction)."""
    trace: list[list[float]] = Field(default_factory=list, exclude=True)
    """End-effector position after every control step, scene frame, m."""
    joint_trace: list[tuple[float, float]] = Field(default_factory=list, exclude=True)
    """(time s, position m or rad) of the first joint after every control step."""

    def summary(self) -> dict:
        """The keys ``sim run-reference --json`` prints."""
        out = {
            "success": self.success,
            "seed": self.seed,
            "subtasks": [r.model_dump(exclude={"steps"}) for r in self.subtasks],
            "opened": (
                self.opened.model_dump(include={"joint", "displacement", "fraction"})
                if self.opened
                else None
            ),
            "stacked": self.stacked,
            "cups_stacked": self.cups_stacked,
            "cups": self.cups,
        }
        return out


def execute(
    env,
    store: LibraryStore,
    scene: str,
    subtasks: list[Subtask],
    seed: int,
    straight_line: bool = False,
    on_subtask: Callable[[SubtaskResult], None] | None = None,
    on_step: Callable[[], None] | None = None,
    before: Callable[[Primitives, Subtask], Outcome | None] | None = None,
) -> RunReport:
    """Run ``subtasks`` on ``env`` (already reset) with the library ``store``'s scene."""
    store.obtain(scene, [], measured=env.measure())  # the scene as the simulator has it now
    prims = Primitives(env, graph=lambda: store.get_scene(scene), straight_line=straight_line)
    joints = [j.joint for j in env.initial_graph.joints()]
    trace: list[list[float]] = []
    joint_trace: list[tuple[float, float]] = []

    def step() -> None:
        trace.append(env.eef_pose()[0].tolist())
        if joints:
            joint_trace.append((len(trace) * env.control_timestep, env.joint_position(joints[0])))
        if on_step is not None:
            on_step()

    prims.on_step = step
    prims.home()
    results: list[SubtaskResult] = []
    failed = None
    pulled: list[str] = []
    done: list[Subtask] = []
    for k, st in enumerate(subtasks):
        graph = store.get_scene(scene)
        full = complete_subtask(st, graph)
        done.append(full)
        if failed is not None:
            outcome = Outcome(ok=False, reason=f"not run: subtask {failed} failed")
        elif missing := unmet(graph, full.require):
            outcome = Outcome(
                ok=False,
                reason="require not met: " + ", ".join(" ".join(s) for s in missing),
            )
        else:
            outcome = (before(prims, full) if before else None) or _run(prims, store, scene, full)
            if outcome.ok:
                at = full.parameters.get("at")
                store.obtain(
                    scene,
                    full.obtain,
                    measured=env.measure(),
                    at=list(at) if isinstance(at, list | tuple) else None,
                )
                if full.action == "pull" and (joint := graph.joint_for(full.target)):
                    pulled.append(joint.joint)
        result = SubtaskResult(
            order=k,
            action=full.action,
            actor=full.actor,
            target=full.target,
            ok=outcome.ok,
            reason=outcome.reason,
            steps=outcome.steps,
        )
        if not outcome.ok and failed is None:
            failed = k
        results.append(result)
        if on_subtask:
            on_subtask(result)
    settle(env, on_step=step)
    report = _report(env, scene, done, results, seed, pulled, len(trace))
    report.trace, report.joint_trace = trace, joint_trace
    return report


def _run(prims: Primitives, store: LibraryStore, scene: str, st: Subtask) -> Outcome:
    req = store.require(scene, st.action, st.actor, st.target)
    if st.action == "place":
        return prims.place(req, at=st.parameters.get("at"))
    action = getattr(prims, st.action, None)
    if action is None:
        return Outcome(ok=False, reason=f"no primitive for action {st.action!r}")
    return action(req)


def _report(env, scene, subtasks, results, seed, pulled, steps) -> RunReport:
    joints = [j.joint for j in env.initial_graph.joints()]
    joint = pulled[0] if pulled else (joints[0] if joints else None)
    open_state = opened(env, joint) if joint else None
    stacks = [stacked(env, st.actor, st.target) for st in subtasks if st.action == "stack"]
    cups = sum(1 for p in env.initial_graph.parts if p.movable)
    n_stacked = sum(s.ok for s in stacks)
    cups_stacked = n_stacked + 1 if n_stacked else 0  # the bottom cup counts once a stack stands
    ok_all = all(r.ok for r in results)
    stacked_all = bool(stacks) and all(s.ok for s in stacks)
    return RunReport(
        success=bool(ok_all and (open_state is None or open_state.ok) and stacked_all),
        seed=seed,
        scene=scene,
        subtasks=results,
        opened=open_state,
        stacked=stacked_all,
        stacks=stacks,
        cups_stacked=cups_stacked,
        cups=cups,
        steps=steps,
    )
