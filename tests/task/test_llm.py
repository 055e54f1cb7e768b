"""The LLM planner end to end through the real openai client against a local replay server."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from skilltransfer.library import LadybugStore, scene_from_mjcf
from skilltransfer.task import LLMPlanner, PlanningFailed, PlanParseError, parse_subtasks
from skilltransfer.task.transfer import plan_transfer


def door_plan(handle: str = "door_handle") -> str:
    steps = [
        ("approach", "gripper", handle),
        ("grasp", "gripper", handle),
        ("pull", "gripper", handle),
        ("release", "gripper", handle),
    ]
    for k in (1, 2, 3):
        steps += [("approach", "gripper", f"cup_{k}"), ("pick", "gripper", f"cup_{k}")]
        steps.append(
            ("place", f"cup_{k}", "table") if k == 1 else ("stack", f"cup_{k}", f"cup_{k - 1}")
        )
    return json.dumps(
        {
            "subtasks": [
                {"action": a, "actor": b, "target": c, "require": [], "obtain": []}
                for a, b, c in steps
            ]
        }
    )


def llm_plan(library: LadybugStore, server, cache: Path, **kw):
    """Transfer the reference task to the door scene with the LLM planner on ``server``."""
    return plan_transfer(
        library,
        "drawer_stack_cups",
        "door_cabinet",
        "open the door",
        planner="llm",
        base_url=server.base_url,
        cache_dir=cache,
        **kw,
    )


def test_good_plan(library: LadybugStore, replay_server, tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test-secret")
    replay_server.replies = [door_plan()]
    report = llm_plan(library, replay_server, tmp_path / "cache")
    assert report.valid and report.llm_calls == 1
    assert len(report.subtasks) == 13
    body = replay_server.requests[0]["body"]
    # the four stages as one multi-turn chat
    users = [m["content"] for m in body["messages"] if m["role"] == "user"]
    assert [u.split(" - ")[0] for u in users] == ["Stage 1", "Stage 2", "Stage 3", "Stage 4"]
    assert "CREATE (:`Part`" in users[1] and "-> joint(type=hinge" in users[2]
    assert body["response_format"]["type"] == "json_schema"
    assert replay_server.requests[0]["auth"] == "Bearer sk-test-secret"
    # replayed from the cache: no new request
    again = llm_plan(library, replay_server, tmp_path / "cache")
    assert again.valid and again.llm_calls == 0 and len(replay_server.requests) == 1


def test_prose_around_json_and_no_structured_output(
    library: LadybugStore, replay_server, tmp_path: Path
) -> None:
    replay_server.reject_structured = True
    replay_server.replies = [f"Sure! Here is the plan:\n```json\n{door_plan()}\n```\nGood luck."]
    report = llm_plan(library, replay_server, tmp_path / "c")
    assert report.valid
    assert "response_format" not in replay_server.requests[-1]["body"]


def test_hallucinated_part_then_fix_on_retry(
    library: LadybugStore, replay_server, tmp_path: Path
) -> None:
    replay_server.replies = [door_plan("door_knob"), door_plan()]
    report = llm_plan(library, replay_server, tmp_path / "c")
    assert report.valid and report.llm_calls == 2
    feedback = replay_server.requests[1]["body"]["messages"][-1]["content"]
    assert "unknown part 'door_knob'" in feedback


def test_garbage_every_time_fails_clearly(
    library: LadybugStore, replay_server, tmp_path: Path
) -> None:
    replay_server.replies = ["I cannot help with that."] * 3
    report = llm_plan(library, replay_server, tmp_path / "c", max_retries=2)
    assert not report.valid and report.llm_calls == 3
    assert "no JSON" in report.violations[0][1]


def test_planner_raises_after_retries(
    drawer_xml: Path, door_xml: Path, task_file: Path, replay_server
) -> None:
    from skilltransfer.library import load_task_file

    replay_server.replies = [
        '{"subtasks": [{"action": "fly", "actor": "gripper", "target": "door"}]}'
    ] * 2
    planner = LLMPlanner(base_url=replay_server.base_url, max_retries=1)
    with pytest.raises(PlanningFailed, match="unknown action 'fly'"):
        planner.plan(
            load_task_file(task_file),
            scene_from_mjcf(drawer_xml),
            scene_from_mjcf(door_xml),
            "open the door",
        )


@settings(max_examples=300, deadline=None)
@given(
    st.one_of(
        st.text(),
        st.recursive(
            st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=8),
            lambda c: (
                st.lists(c, max_size=4)
                | st.dictionaries(
                    st.sampled_from(["subtasks", "action", "actor", "target", "require", "obtain"]),
                    c,
                    max_size=5,
                )
            ),
            max_leaves=20,
        ).map(json.dumps),
    )
)
def test_reply_parser_never_crashes(text: str) -> None:
    try:
        subtasks = parse_subtasks(text)
    except PlanParseError:
        return
    assert subtasks and all(s.action and s.actor and s.target for s in subtasks)
