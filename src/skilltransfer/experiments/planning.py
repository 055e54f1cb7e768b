"""The planning experiment: task-level transfer of the reference task to generated scenes.

For each scene variant and planner: is the plan valid (the validator accepts it) and correct (it
opens the cabinet that holds the cups through that cabinet's handle, and ends with every cup that
started inside stacked in one tower), and how long planning took.
"""

from __future__ import annotations

import json
import statistics
import tempfile
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.progress import track

from skilltransfer.experiments.figures import pyplot, save
from skilltransfer.experiments.scene_variants import Variant, planning_variants
from skilltransfer.library import (
    REFERENCE_SCENE,
    REFERENCE_TASK,
    SceneGraph,
    holds,
    load_task_file,
    open_library,
    scene_from_mjcf,
    shipped_scene,
    shipped_task,
)
from skilltransfer.task.errors import TaskTransferError
from skilltransfer.task.transfer import PlanReport, plan_transfer

TASK_TEXT = "Open the cabinet, take every cup out and stack them on the table."


def is_correct(report: PlanReport, variant: Variant) -> tuple[bool, str]:
    """Whether a valid plan does the task in ``variant`` (a reason when it does not)."""
    if not report.valid or report.final_scene is None:
        return False, "invalid plan"
    final: SceneGraph = report.final_scene
    grasped = [s.target for s in report.subtasks if s.action == "grasp"]
    if variant.handle not in grasped:
        return False, f"never grasps {variant.handle}"
    if not holds(final, (variant.handle, "joint_position", "open")):
        return False, "the cabinet is not open at the end"
    on = {r.child: r.parent for r in final.spatial("on")}
    cups = set(variant.cups)
    bottoms = [c for c in cups if on.get(c) not in cups]
    if len(bottoms) != 1:
        return False, f"{len(bottoms)} stacks instead of one"
    height, cup = 1, bottoms[0]
    while above := [c for c in cups if on.get(c) == cup]:
        cup, height = above[0], height + 1
    if height != len(cups):
        return False, f"the stack has {height} of {len(cups)} cups"
    moved = {s.target for s in report.subtasks if s.action == "pick"}
    if moved - cups:
        return False, f"moves objects that are not the cups: {sorted(moved - cups)}"
    return True, ""


def run_planning(
    planners: list[str],
    model: str = "gpt-4o",
    base_url: str | None = None,
    max_retries: int = 2,
    cache_dir: Path | None = None,
    variants: list[Variant] | None = None,
) -> dict[str, Any]:
    variants = variants or planning_variants()
    rows = []
    with tempfile.TemporaryDirectory() as tmp, open_library(Path(tmp) / "lib") as lib:
        lib.put_scene(scene_from_mjcf(shipped_scene(REFERENCE_SCENE)))
        lib.put_task(load_task_file(shipped_task(REFERENCE_TASK)))
        for v in track(variants, description="planning", console=Console(stderr=True)):
            xml = Path(tmp) / f"{v.name}.xml"
            xml.write_text(v.xml)
            lib.put_scene(scene_from_mjcf(xml))
            for planner in planners:
                try:
                    report = plan_transfer(
                        lib,
                        REFERENCE_TASK,
                        v.name,
                        TASK_TEXT,
                        planner=planner,
                        model=model,
                        base_url=base_url,
                        max_retries=max_retries,
                        cache_dir=cache_dir,
                    )
                except TaskTransferError as exc:
                    rows.append(
                        {
                            "scene": v.name,
                            "planner": planner,
                            "valid": False,
                            "correct": False,
                            "reason": str(exc),
                            "planning_ms": None,
                            "llm_calls": 0,
                            "subtasks": 0,
                        }
                    )
                    continue
                correct, reason = is_correct(report, v)
                rows.append(
                    {
                        "scene": v.name,
                        "description": v.description,
                        "planner": planner,
                        "valid": report.valid,
                        "correct": correct,
                        "reason": reason or "; ".join(r for _, r in report.violations),
                        "planning_ms": round(report.planning_ms, 2),
                        "llm_calls": report.llm_calls,
                        "subtasks": len(report.subtasks),
                    }
                )
    summary = {}
    for planner in planners:
        mine = [r for r in rows if r["planner"] == planner]
        times = [r["planning_ms"] for r in mine if r["planning_ms"] is not None]
        summary[planner] = {
            "scenes": len(mine),
            "valid": sum(r["valid"] for r in mine),
            "correct": sum(r["correct"] for r in mine),
            "valid_share": sum(r["valid"] for r in mine) / len(mine),
            "correct_share": sum(r["correct"] for r in mine) / len(mine),
            "median_planning_ms": round(statistics.median(times), 2) if times else None,
        }
    return {"task": TASK_TEXT, "reference": REFERENCE_TASK, "summary": summary, "runs": rows}


def write_results(result: dict[str, Any], out_dir: Path) -> tuple[Path, Path]:
    """``planning.json`` and a bar chart ``planning.png`` of valid/correct shares."""
    plt = pyplot()

    out_dir.mkdir(parents=True, exist_ok=True)
    js = out_dir / "planning.json"
    js.write_text(json.dumps(result, indent=2))
    planners = list(result["summary"])
    fig, ax = plt.subplots(figsize=(5, 3))
    width = 0.35
    for k, key in enumerate(("valid_share", "correct_share")):
        ax.bar(
            [i + k * width for i in range(len(planners))],
            [result["summary"][p][key] for p in planners],
            width,
            label=key.split("_")[0],
        )
    ax.set_xticks([i + width / 2 for i in range(len(planners))], planners)
    ax.set_ylim(0, 1.05)
    ax.set_ylabel(f"share of {result['summary'][planners[0]]['scenes']} scenes")
    ax.legend()
    ax.set_title("Task-level transfer to generated scenes")
    png = save(fig, out_dir / "planning.png", dpi=120)
    return js, png
