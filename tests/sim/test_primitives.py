"""Action primitives in simulation: the drawer really opens, grasps are detected by contact."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from skilltransfer.library import LadybugStore, open_library, scene_from_mjcf, shipped_scene
from skilltransfer.sim.primitives import Primitives
from skilltransfer.sim.scene_env import make_scene_env


@pytest.fixture(scope="module")
def drawer(tmp_path_factory: pytest.TempPathFactory):
    lib = open_library(tmp_path_factory.mktemp("sim") / "lib")
    lib.put_scene(scene_from_mjcf(shipped_scene("drawer_cabinet")))
    env = make_scene_env(shipped_scene("drawer_cabinet"), seed=2)
    yield lib, env
    env.close()
    lib.close()


def _require(lib: LadybugStore, action: str, target: str = "drawer_handle"):
    return lib.require("drawer_cabinet", action, "gripper", target)


def test_pull_primitive_really_opens_the_drawer(drawer) -> None:
    lib, env = drawer
    env.reset()
    prims = Primitives(env)
    assert prims.home().ok
    assert prims.approach(_require(lib, "approach")).ok
    grasp = prims.grasp(_require(lib, "grasp"))
    assert grasp.ok and prims.touching("drawer_handle")  # the grasp is a real contact
    before = env.joint_position("drawer_slide")
    pull = prims.pull(_require(lib, "pull"))
    assert pull.ok, pull.reason
    assert prims.release(_require(lib, "release")).ok
    displacement = env.joint_position("drawer_slide") - before
    assert displacement >= 0.7 * 0.24  # measured in the simulator, along the opening direction
    # Obtain with the measured state: the next Require sees the open drawer and moved cups
    graph = lib.obtain(
        "drawer_cabinet", [("drawer", "joint_position", "open")], measured=env.measure()
    )
    after = _require(lib, "approach", "cup_1")
    assert after.target_part.position == pytest.approx(env.part_pose("cup_1")[0].tolist(), abs=1e-6)
    assert graph.joints()[0].position == pytest.approx(env.joint_position("drawer_slide"))


def test_grasp_of_empty_air_reports_no_contact(drawer) -> None:
    lib, env = drawer
    env.reset()
    prims = Primitives(env)
    assert prims.home().ok
    result = prims.grasp(_require(lib, "grasp"))  # at home, far from the handle
    assert not result.ok and "no contact with 'drawer_handle'" in result.reason
    pull = prims.pull(_require(lib, "pull"))
    assert not pull.ok and "does not hold" in pull.reason


def test_unreachable_target_gives_a_reason_not_a_hang(drawer) -> None:
    _, env = drawer
    env.reset()
    prims = Primitives(env)
    result = prims.move_to(np.array([1.5, 0.0, 0.2]), max_steps=30)
    assert not result.ok and result.reason.startswith("not reached") and result.steps == 30


def test_primitives_name_no_scene_part() -> None:
    source = Path(__file__).resolve().parents[2] / "src/skilltransfer/sim/primitives.py"
    text = source.read_text()
    names = {
        p.name
        for s in ("drawer_cabinet", "door_cabinet")
        for p in scene_from_mjcf(shipped_scene(s)).parts
    }
    assert [n for n in names if f"'{n}'" in text or f'"{n}"' in text] == []


def test_pull_primitive_swings_the_door_open(tmp_path: Path) -> None:
    with open_library(tmp_path / "lib") as lib:
        lib.put_scene(scene_from_mjcf(shipped_scene("door_cabinet")))
        env = make_scene_env(shipped_scene("door_cabinet"), seed=3)
        try:
            prims = Primitives(env)
            assert prims.home().ok
            for action in ("approach", "grasp", "pull", "release"):
                req = lib.require("door_cabinet", action, "gripper", "door_handle")
                result = getattr(prims, action)(req)
                assert result.ok, (action, result.reason)
            assert env.opened_fraction("door_hinge") >= 0.7
        finally:
            env.close()
