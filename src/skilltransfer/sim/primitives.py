"""Closed-loop action primitives on the simulated robot (scene frame, m; quaternions w-x-y-z).

Every primitive takes its targets from a Require answer of the skill library (never from fixed
coordinates) and returns an :class:`Outcome`: ok, or a reason (not reached, no contact with the
target, joint did not move). Handles are grasped top-down with the fingers closing across the
handle's bar; a pull follows the joint (a slide along its axis, a hinge along its arc, the
gripper turning with the door), re-targeting from the measured handle position every step so the
arm does not fight the joint.
"""

from __future__ import annotations

import numpy as np
from pydantic import BaseModel
from scipy.spatial.transform import Rotation

from skilltransfer.library.require import RequireResult
from skilltransfer.motion.goals import grasp_point
from skilltransfer.sim.errors import SimError

OPEN, CLOSE = -1.0, 1.0
POS_SCALE = 0.05
"""m per unit of OSC_POSE position action (robosuite's default output_max)."""
ROT_SCALE = 0.5
"""rad per unit of OSC_POSE orientation action."""
PREGRASP_HEIGHT = 0.12
UP = np.array([0.0, 0.0, PREGRASP_HEIGHT])
"""Offset of the pre-grasp (and retreat) point above the grasp point, m."""
HOME = np.array([-0.2, 0.0, 0.3])


class Outcome(BaseModel):
    ok: bool
    reason: str = ""
    steps: int = 0


class Primitives:
    """The paper's action vocabulary as controllers on a :func:`make_scene_env` environment."""

    def __init__(self, env):
        self.env = env
        _, q = env.eef_pose()
        self.down = Rotation.from_quat(q, scalar_first=True)  # the start pose points down
        self.closing_at_start = np.array([0.0, 1.0, 0.0])  # fingers close along world y there
        self.grip = OPEN
        self.grasp_rotation = self.down
        self.held: str | None = None

    # ---- low level ---------------------------------------------------------------------------
    def _act(self, target: np.ndarray, rot: Rotation, grip: float, speed: float = 1.0) -> float:
        eef, q = self.env.eef_pose()
        err = (rot * Rotation.from_quat(q, scalar_first=True).inv()).as_rotvec()
        action = np.zeros(7)
        action[:3] = np.clip((target - eef) / POS_SCALE * speed, -speed, speed)
        action[3:6] = np.clip(err / ROT_SCALE, -1.0, 1.0)
        action[6] = grip
        self.env.step(action)
        return float(np.linalg.norm(target - self.env.eef_pose()[0]))

    def move_to(
        self,
        target,
        rot: Rotation | None = None,
        tol: float = 0.005,
        max_steps: int = 200,
        speed: float = 1.0,
    ) -> Outcome:
        """Drive the end effector to ``target`` (and orientation ``rot``)."""
        target = np.asarray(target, float)
        rot = rot or self.grasp_rotation
        for k in range(max_steps):
            if self._act(target, rot, self.grip, speed) < tol:
                return Outcome(ok=True, steps=k + 1)
        dist = float(np.linalg.norm(target - self.env.eef_pose()[0]))
        return Outcome(
            ok=False,
            reason=f"not reached: {dist:.3f} m from "
            f"{np.round(target, 3).tolist()} after {max_steps} steps",
            steps=max_steps,
        )

    def set_gripper(self, command: float, steps: int = 25) -> None:
        self.grip = command
        eef, q = self.env.eef_pose()
        rot = Rotation.from_quat(q, scalar_first=True)
        for _ in range(steps):
            self._act(eef, rot, command)

    def touching(self, part: str) -> bool:
        """Whether a finger pad of the gripper touches ``part``'s geoms (simulator contacts)."""
        sim = self.env.sim
        m, d = sim.model._model, sim.data._data
        body = self.env.body_ids[part]
        for i in range(d.ncon):
            c = d.contact[i]
            b1, b2 = m.geom_bodyid[c.geom1], m.geom_bodyid[c.geom2]
            for mine, other in ((c.geom1, b2), (c.geom2, b1)):
                if other == body and "gripper0" in m.geom(mine).name:
                    return True
        return False

    def top_down(self, req: RequireResult) -> Rotation:
        """Gripper pointing down, fingers closing across the longest extent of the target's bar."""
        geom = (
            max(req.target_part.geoms, key=lambda g: float(np.dot(g.center, [-1, 0, 0])))
            if req.target_part.geoms
            else None
        )
        extents = np.asarray(geom.half_extents if geom else req.target_part.half_extents)
        bar = np.eye(3)[int(np.argmax(extents[:2]))]
        closing = np.cross([0.0, 0.0, -1.0], bar)
        closing /= np.linalg.norm(closing)
        a0, c0 = np.array([0.0, 0.0, -1.0]), self.closing_at_start
        start = np.column_stack([a0, c0, np.cross(a0, c0)])
        turn = Rotation.identity()
        if req.joint is not None and req.joint.joint_type == "hinge":  # the wrist turns with it
            turn = Rotation.from_rotvec(
                np.asarray(req.joint.axis) * (req.joint.open_position - req.joint.position)
            )
        best, best_cost = None, np.inf
        for sign in (1.0, -1.0):  # the fingers are symmetric: take the smaller wrist rotation
            c = sign * closing
            target = np.column_stack([a0, c, np.cross(a0, c)])
            rot = Rotation.from_matrix(target @ start.T) * self.down
            cost = max(
                (rot * self.down.inv()).magnitude(), (turn * rot * self.down.inv()).magnitude()
            )
            if cost < best_cost:
                best, best_cost = rot, cost
        return best

    # ---- the vocabulary ----------------------------------------------------------------------
    def home(self) -> Outcome:
        self.grip = OPEN
        return self.move_to(HOME, self.down, tol=0.01)

    def approach(self, req: RequireResult) -> Outcome:
        """Pre-grasp above the target's grasp point, then down onto it (fingers open)."""
        point = grasp_point(req)
        self.grasp_rotation = self.top_down(req)
        self.grip = OPEN
        above = self.move_to(point + UP, max_steps=250)
        if not above.ok:
            return above
        down = self.move_to(point, tol=0.006, max_steps=200, speed=0.4)
        return (
            down
            if down.ok
            else Outcome(
                ok=False,
                reason=f"approach {req.target}: {down.reason}",
                steps=above.steps + down.steps,
            )
        )

    def grasp(self, req: RequireResult) -> Outcome:
        self.set_gripper(CLOSE)
        if not self.touching(req.target):
            self.set_gripper(OPEN)
            return Outcome(ok=False, reason=f"grasp: no contact with {req.target!r}")
        self.held = req.target
        return Outcome(ok=True, steps=25)

    def pull(self, req: RequireResult, max_steps: int = 300, step: float = 0.02) -> Outcome:
        """Move the held handle to the joint's open end, following the measured joint."""
        if req.joint is None:
            raise SimError(
                f"pull: {req.target!r} has no joint and is not attached to a jointed body"
            )
        if self.held != req.target:
            return Outcome(ok=False, reason=f"pull: the gripper does not hold {req.target!r}")
        j = req.joint
        axis = np.asarray(j.axis) / np.linalg.norm(j.axis)
        anchor = np.asarray(j.anchor)
        q_start = self.env.joint_position(j.joint)
        eef0, _ = self.env.eef_pose()
        offset = eef0 - self.env.part_pose(req.target)[0]
        rot0 = self.grasp_rotation
        span = j.open_position - j.closed_position
        goal = j.closed_position + span  # the open end
        for k in range(max_steps):
            q = self.env.joint_position(j.joint)
            if (goal - q) / span <= 0.02:
                break
            dq = np.sign(span) * min(abs(goal - q), step if j.joint_type == "slide" else 0.1)
            handle = self.env.part_pose(req.target)[0]
            if j.joint_type == "slide":
                nxt, rot = handle + axis * dq, rot0
            else:
                turn = Rotation.from_rotvec(axis * dq)
                nxt = turn.apply(handle - anchor) + anchor
                rot = Rotation.from_rotvec(axis * (q + dq - q_start)) * rot0
            self._act(nxt + offset, rot, CLOSE)
            if k == 40 and abs(self.env.joint_position(j.joint) - q_start) < 0.01 * abs(span):
                return Outcome(
                    ok=False, reason=f"pull: joint {j.joint!r} did not move", steps=k + 1
                )
        moved = (self.env.joint_position(j.joint) - q_start) / span
        self.grasp_rotation = rot
        if moved < 0.05:
            return Outcome(ok=False, reason=f"pull: joint {j.joint!r} did not move", steps=k + 1)
        if not self.touching(req.target):
            return Outcome(ok=False, reason=f"pull: grasp on {req.target!r} lost", steps=k + 1)
        return Outcome(ok=True, steps=k + 1)

    def release(self, req: RequireResult) -> Outcome:
        self.set_gripper(OPEN, steps=15)
        self.held = None
        eef, _ = self.env.eef_pose()
        return self.move_to(eef + UP, tol=0.01, max_steps=80)
