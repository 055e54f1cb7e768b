"""The planning experiment: generated scenes compile, and correctness is judged, not assumed."""

from __future__ import annotations

from pathlib import Path

import mujoco
import pytest

from skilltransfer.experiments import planning_variants, run_planning, write_results
from skilltransfer.experiments.planning import is_correct
from skilltransfer.library import Subtask
from skilltransfer.library.mjcf import scene_from_model
from skilltransfer.task import Plan, validate_plan
from skilltransfer.task.transfer import PlanReport

VARIANTS = planning_variants()


@pytest.mark.parametrize("variant", VARIANTS, ids=lambda v: v.name)
def test_variant_compiles_and_steps(variant) -> None:
    model = mujoco.MjModel.from_xml_string(variant.xml)
    data = mujoco.MjData(model)
    for _ in range(250):
        mujoco.mj_step(model, data)
    assert model.body(variant.handle).id > 0
    assert all(model.body(c).id > 0 for c in variant.cups)


def test_offline_planner_is_valid_and_correct_on_every_variant(tmp_path: Path) -> None:
    assert len(VARIANTS) >= 10
    result = run_planning(["offline"])
    failures = [(r["scene"], r["reason"]) for r in result["runs"] if not r["correct"]]
    assert failures == []
    assert result["summary"]["offline"]["correct_share"] == 1.0
    js, png = write_results(result, tmp_path)
    assert js.stat().st_size > 0 and png.stat().st_size > 0


def _report(variant, subtasks) -> PlanReport:
    graph = scene_from_xml(variant)
    result = validate_plan(Plan(task="t", scene=graph.name, subtasks=subtasks), graph)
    assert result.valid, result.violations
    return PlanReport(
        planner="x",
        task="t",
        scene=graph.name,
        target=None,
        subtasks=result.plan.subtasks,
        valid=True,
        violations=[],
        llm_calls=0,
        planning_ms=0.0,
        final_scene=result.final_scene,
    )


def scene_from_xml(variant):
    model = mujoco.MjModel.from_xml_string(variant.xml)
    return scene_from_model(model, variant.name)


def test_valid_but_wrong_plans_are_not_correct() -> None:
    variant = next(v for v in VARIANTS if v.name == "two_cabinets")
    handle = "side_cabinet_drawer_handle"  # the empty cabinet
    wrong = [
        Subtask(action=a, actor="gripper", target=handle)
        for a in ("approach", "grasp", "pull", "release")
    ]
    assert is_correct(_report(variant, wrong), variant) == (
        False,
        "never grasps cabinet_door_handle",
    )
    right = [
        Subtask(action=a, actor="gripper", target=variant.handle)
        for a in ("approach", "grasp", "pull", "release")
    ]
    ok, reason = is_correct(_report(variant, right), variant)
    assert not ok and "stacks instead of one" in reason
