"""The robosuite scene env: any convention scene loads, placement is seeded, gym envs pass."""

from __future__ import annotations

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from scipy.spatial.transform import Rotation

from skilltransfer.library import shipped_scene
from skilltransfer.library.state import set_joint_position
from skilltransfer.motion.grasps import top_down_grasp
from skilltransfer.sim.errors import SimError
from skilltransfer.sim.gripper import FOOTPRINT, PLACEMENT_GRASP_CLEARANCE
from skilltransfer.sim.gym_envs import expert_action, find_handle, open_door_env, open_drawer_env
from skilltransfer.sim.scene_env import make_scene_env


@pytest.fixture(scope="module")
def door_env():
    env = make_scene_env(shipped_scene("door_cabinet"), seed=0)
    yield env
    env.close()


def _cup_poses(env) -> np.ndarray:
    return np.array([env.part_pose(f"cup_{k}")[0] for k in (1, 2, 3)])


def test_placement_is_reproducible_per_seed_and_inside_the_cabinet(door_env) -> None:
    door_env.reseed(5)
    door_env.reset()
    first = _cup_poses(door_env)
    door_env.reseed(6)
    door_env.reset()
    other = _cup_poses(door_env)
    door_env.reseed(5)
    door_env.reset()
    assert np.allclose(_cup_poses(door_env), first)
    assert not np.allclose(other, first)
    graph = door_env.scene_graph()
    assert {(r.child, r.parent) for r in graph.spatial("in")} == {
        (f"cup_{k}", "cabinet") for k in (1, 2, 3)
    }


def test_placed_cups_keep_the_grasp_reserve_once_the_door_is_open(door_env) -> None:
    for seed in (13, 47):  # placed with 1.5 cm these had grasps keeping 1.54 and 1.59 cm
        door_env.reseed(seed)
        door_env.reset()
        graph = door_env.scene_graph()
        for joint in graph.joints():
            set_joint_position(graph, joint, joint.open_position)
        for k in (1, 2, 3):
            grasp = top_down_grasp(graph, f"cup_{k}", FOOTPRINT, min_clearance=0.0)
            assert grasp.clearance >= PLACEMENT_GRASP_CLEARANCE, (seed, k, grasp.clearance)


def test_scene_graph_follows_the_simulated_joint(door_env) -> None:
    door_env.reset()
    qadr = door_env.joint_qpos["door_hinge"]
    door_env.sim.data.qpos[qadr] = -1.2
    door_env.sim.forward()
    graph = door_env.scene_graph()
    assert graph.joints()[0].position == pytest.approx(-1.2)
    handle_sim, _ = door_env.part_pose("door_handle")
    assert graph.part("door_handle").position == pytest.approx(handle_sim.tolist(), abs=1e-6)
    assert door_env.opened_fraction("door_hinge") == pytest.approx(0.75)


def test_gym_envs_pass_the_checker_and_share_spaces() -> None:
    drawer, door = open_drawer_env(max_steps=20), open_door_env(max_steps=20)
    try:
        check_env(drawer, skip_render_check=True)
        check_env(door, skip_render_check=True)
        assert drawer.observation_space == door.observation_space
        assert drawer.action_space == door.action_space
        obs, _ = drawer.reset(seed=0)
        _, reward, terminated, truncated, info = drawer.step(np.zeros(4))
        dist = float(np.linalg.norm(obs[11:14]))  # handle minus end effector
        assert reward == pytest.approx(0.25 * (1 - np.tanh(10 * dist)), abs=0.01)
        assert not terminated and info["opened_fraction"] < 0.7
        for _ in range(19):
            *_, terminated, truncated, _ = drawer.step(np.zeros(4))
        assert truncated and not terminated
        with pytest.raises(SimError, match="shape"):
            drawer.step(np.zeros(7))
    finally:
        drawer.close()
        door.close()


def test_opening_the_drawer_pays_two_a_step_and_does_not_end_the_episode() -> None:
    env = open_drawer_env(max_steps=220)
    try:
        obs, _ = env.reset(seed=0)
        phase, rewards, infos = 0, [], []
        for _ in range(220):
            action, phase = expert_action(env, obs, phase)  # the scripted opener
            obs, reward, terminated, truncated, info = env.step(action)
            assert not terminated
            rewards.append(reward)
            infos.append(info)
        opened = [i["success"] for i in infos]
        assert any(opened) and infos[-1]["ever_opened"] and truncated
        assert all(r == 2.0 for r, o in zip(rewards, opened, strict=True) if o)
        # the env holds the grasp orientation (fingers across the bar), whatever the policy does
        turn = Rotation.from_quat(obs[3:7], scalar_first=True) * env.held_orientation.inv()
        assert turn.magnitude() < np.deg2rad(5)
    finally:
        env.close()


def test_scene_without_a_handle_is_refused(tmp_path) -> None:
    xml = tmp_path / "box.xml"
    xml.write_text(
        "<mujoco><worldbody><body name='table'><geom type='box' size='.4 .4 .025' "
        "pos='0 0 -.025'/></body><body name='crate'><geom type='box' "
        "size='.1 .1 .1' pos='0 0 .1'/></body></worldbody></mujoco>"
    )
    env = make_scene_env(xml)
    try:
        with pytest.raises(SimError, match="expected one handle fixed to a jointed body"):
            find_handle(env.initial_graph)
    finally:
        env.close()
