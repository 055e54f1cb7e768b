"""Gymnasium environments "open the drawer" and "open the door" (same spaces, paper's reward).

Observation (float32, 15): end-effector position (3, scene frame, m) and orientation (4,
w-x-y-z), gripper closure (1, 0 open to 1 closed), handle position (3), handle minus
end-effector (3), joint opening fraction (1).

Action (4, in [-1, 1]): end-effector position deltas (OSC_POSE, 1 = 5 cm a step) and the gripper
command (-1 open, 1 closed). The orientation is held by the env: pointing down, fingers closing
across the handle's bar (the rule the skill library's grasp uses), so the policy need not learn
the wrist; the 7-D OSC_POSE action of the paper's robosuite setup made SAC's exploration hopeless
within the budgets here.

Reward (paper, Sec. IV-B): 2 at each step the joint is opened at least 70% of its range, else
``0.25 * (1 - tanh(10 d))`` with d the end-effector-to-handle distance (m). Episodes have a fixed
length as in the paper (truncated, never terminated), so that staying open is worth more than
hovering at the handle; ``info["ever_opened"]`` says whether the 70% was reached at any step.
"""

from __future__ import annotations

from pathlib import Path
from typing import ClassVar

import gymnasium as gym
import numpy as np
from scipy.spatial.transform import Rotation

from skilltransfer.library.paths import shipped_scene
from skilltransfer.sim.checks import OPENED_FRACTION
from skilltransfer.sim.errors import SimError
from skilltransfer.sim.scene_env import make_scene_env


def find_handle(graph) -> tuple[str, str]:
    """(handle part, joint name): the unique ``handle`` part moved by a joint of the scene."""
    found = []
    for p in graph.parts:
        joint = graph.joint_for(p.name)
        if p.category == "handle" and joint is not None:
            found.append((p.name, joint.joint))
    if len(found) != 1:
        raise SimError(
            f"scene {graph.name!r}: expected one handle fixed to a jointed body, "
            f"found {len(found)} ({', '.join(n for n, _ in found) or 'none'})"
        )
    return found[0]


class OpenArticulatedEnv(gym.Env):
    """Open the articulated part of a scene by its handle."""

    metadata: ClassVar[dict] = {"render_modes": []}

    def __init__(self, scene: str | Path, max_steps: int = 500, control_freq: int = 20):
        self.sim = make_scene_env(scene, control_freq=control_freq, horizon=max_steps)
        self.handle, self.joint = find_handle(self.sim.initial_graph)
        self.max_steps = max_steps
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (15,), np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (4,), np.float32)
        self._steps = 0
        self._ever_opened = False
        self.held_orientation: Rotation | None = None
        """The end-effector orientation the env holds (set at reset)."""

    def _obs(self) -> np.ndarray:
        eef, q = self.sim.eef_pose()
        handle, _ = self.sim.part_pose(self.handle)
        grip = self.sim.robots[0].gripper["right"]
        qpos = self.sim.sim.data.qpos[self.sim.robots[0]._ref_gripper_joint_pos_indexes["right"]]
        closed = float(np.clip(np.mean(np.abs(qpos)) / max(abs(grip.init_qpos).max(), 0.8), 0, 1))
        frac = self.sim.opened_fraction(self.joint)
        return np.concatenate([eef, q, [closed], handle, handle - eef, [frac]]).astype(np.float32)

    def _distance(self) -> float:
        eef, _ = self.sim.eef_pose()
        return float(np.linalg.norm(self.sim.part_pose(self.handle)[0] - eef))

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self.sim.reseed(0 if seed is None else int(seed))
        self.sim.reset()
        self._steps = 0
        self._ever_opened = False
        self.held_orientation = self._grasp_orientation()
        return self._obs(), {"opened_fraction": self.sim.opened_fraction(self.joint)}

    def _grasp_orientation(self) -> Rotation:
        """Pointing down, fingers closing across the handle's bar (the primitives' rule)."""
        from skilltransfer.sim.primitives import Primitives, closing_across_bar

        part = self.sim.initial_graph.part(self.handle)
        return Primitives(self.sim).closing_rotation(closing_across_bar(part))

    def step(self, action):
        from skilltransfer.sim.primitives import ROT_SCALE

        a = np.clip(np.asarray(action, dtype=np.float64), -1.0, 1.0)
        if a.shape != (4,):
            raise SimError(f"action: expected shape (4,), got {a.shape}")
        _, q = self.sim.eef_pose()
        err = (self.held_orientation * Rotation.from_quat(q, scalar_first=True).inv()).as_rotvec()
        self.sim.step(np.concatenate([a[:3], np.clip(err / ROT_SCALE, -1.0, 1.0), a[3:]]))
        self._steps += 1
        frac = self.sim.opened_fraction(self.joint)
        success = frac >= OPENED_FRACTION
        self._ever_opened |= success
        reward = 2.0 if success else 0.25 * (1.0 - np.tanh(10.0 * self._distance()))
        truncated = self._steps >= self.max_steps
        info = {
            "opened_fraction": frac,
            "success": success,
            "ever_opened": self._ever_opened,
            "is_success": self._ever_opened,  # the key stable-baselines3's evaluation reads
        }
        return self._obs(), float(reward), False, bool(truncated), info

    def close(self) -> None:
        self.sim.close()


def expert_action(env: OpenArticulatedEnv, obs: np.ndarray, phase: int) -> tuple[np.ndarray, int]:
    """A scripted opener in the env's 4-D action space, from the joint in the scene graph: above
    the handle, down onto it, close for 15 steps, then move along the joint's opening direction
    (the axis of a slide, the arc's tangent of a hinge). Returns (action, next phase)."""
    joint = env.sim.initial_graph.joint_for(env.handle)
    eef, handle = obs[:3].astype(float), obs[8:11].astype(float)
    sign = np.sign(joint.open_position - joint.closed_position)
    axis = np.asarray(joint.axis, float) / np.linalg.norm(joint.axis)
    if joint.joint_type == "slide":
        opening = sign * axis
    else:
        opening = sign * np.cross(axis, handle - np.asarray(joint.anchor, float))
        opening /= max(float(np.linalg.norm(opening)), 1e-9)
    if phase == 0:
        goal, grip = handle + np.array([0.0, 0.0, 0.08]), -1.0
    elif phase == 1:
        goal, grip = handle, -1.0
    elif phase < 17:
        goal, grip = handle, 1.0
    else:
        goal, grip = handle + 0.05 * opening, 1.0
    if phase < 2:
        phase += int(np.linalg.norm(goal - eef) < 0.01)
    else:
        phase += 1
    return np.r_[np.clip((goal - eef) / 0.05, -1.0, 1.0), grip].astype(np.float32), phase


def open_drawer_env(max_steps: int = 500) -> OpenArticulatedEnv:
    return OpenArticulatedEnv(shipped_scene("drawer_cabinet"), max_steps=max_steps)


def open_door_env(max_steps: int = 500) -> OpenArticulatedEnv:
    return OpenArticulatedEnv(shipped_scene("door_cabinet"), max_steps=max_steps)


def register() -> None:
    """Register ``skilltransfer/OpenDrawer-v0`` and ``skilltransfer/OpenDoor-v0``."""
    for name, entry in (("OpenDrawer-v0", open_drawer_env), ("OpenDoor-v0", open_door_env)):
        env_id = f"skilltransfer/{name}"
        if env_id not in gym.registry:
            gym.register(id=env_id, entry_point=entry)
