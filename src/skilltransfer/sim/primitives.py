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
from skilltransfer.motion.astar import plan_path
from skilltransfer.motion.errors import MotionError
from skilltransfer.motion.goals import grasp_point
from skilltransfer.motion.grasps import top_down_grasp
from skilltransfer.motion.trajectory import Trajectory, make_trajectory
from skilltransfer.motion.voxels import build_voxel_map
from skilltransfer.sim.contacts import body_of, contact_pairs, is_gripper_geom
from skilltransfer.sim.errors import SimError
from skilltransfer.sim.gripper import FOOTPRINT, GRASP_CLEARANCE, HAND_HEIGHT, HAND_RADIUS

OPEN, CLOSE = -1.0, 1.0
POS_SCALE = 0.05
"""m per unit of OSC_POSE position action (robosuite's default output_max)."""
ROT_SCALE = 0.5
"""rad per unit of OSC_POSE orientation action."""
PREGRASP_HEIGHT = 0.12
Z = np.array([0.0, 0.0, 1.0])
UP = PREGRASP_HEIGHT * Z
"""Offset of the pre-grasp (and retreat) point above the grasp point, m."""
HOME = np.array([-0.2, 0.0, 0.3])
SAFETY_DISTANCE = 0.07
"""m: delta of the collision loss for the hand's paths."""
V_MAX, A_MAX = 0.3, 0.6
"""Velocity (m/s) and acceleration (m/s^2) limits of the timed trajectories."""
OPEN_STEPS = 15
"""Control steps given to the fingers to open at a pre-grasp point."""
SET_DOWN_GAP = 0.004
"""m left between a carried object and the surface it is set on before the fingers open."""


def closing_across_bar(part) -> np.ndarray:
    """Horizontal closing direction across the longest horizontal extent of the part's geom
    nearest the robot (the handle's bar; the robot stands at -x)."""
    geom = max(part.geoms, key=lambda g: float(np.dot(g.center, [-1, 0, 0])), default=None)
    extents = np.asarray(geom.half_extents if geom else part.half_extents)
    bar = np.eye(3)[int(np.argmax(extents[:2]))]
    return np.cross([0.0, 0.0, -1.0], bar)


def free_above(vmap, point, max_rise: float = 0.3) -> np.ndarray | None:
    """The lowest point straight above ``point`` (within ``max_rise`` m) outside every part's
    safety margin on ``vmap``, or None."""
    for dz in np.arange(0.0, max_rise + 1e-9, vmap.resolution):
        p = np.asarray(point, float) + np.array([0.0, 0.0, dz])
        if not vmap.inside(p):
            return None
        if vmap.blocking_part(p) is None:
            return p
    return None


class Outcome(BaseModel):
    ok: bool
    reason: str = ""
    steps: int = 0


class Primitives:
    """The paper's action vocabulary as controllers on a :func:`make_scene_env` environment."""

    def __init__(self, env, graph=None, straight_line: bool = False):
        """``graph``: a callable returning the current scene graph (default: the simulator's);
        ``straight_line``: move between poses on straight lines instead of A* paths."""
        self.env = env
        self.graph = graph or env.scene_graph
        self.straight_line = straight_line
        self.trace: list[np.ndarray] = []
        """End-effector positions after every control step, scene frame, m."""
        self.trajectories: list[Trajectory] = []
        self.on_step = None
        """Called after every control step (a video recorder, a progress bar)."""
        _, q = env.eef_pose()
        self.down = Rotation.from_quat(q, scalar_first=True)  # the start pose points down
        self.closing_at_start = np.array([0.0, 1.0, 0.0])  # fingers close along world y there
        self.grip = OPEN
        self.grasp_rotation = self.down
        self.held: str | None = None
        self.in_hand: np.ndarray | None = None
        """Held object's centre minus the end-effector position at pick time, m."""

    # ---- low level ---------------------------------------------------------------------------
    def _act(self, target: np.ndarray, rot: Rotation, grip: float, speed: float = 1.0) -> float:
        eef, q = self.env.eef_pose()
        err = (rot * Rotation.from_quat(q, scalar_first=True).inv()).as_rotvec()
        action = np.zeros(7)
        action[:3] = np.clip((target - eef) / POS_SCALE * speed, -speed, speed)
        action[3:6] = np.clip(err / ROT_SCALE, -1.0, 1.0)
        action[6] = grip
        self.env.step(action)
        if self.on_step is not None:
            self.on_step()
        now = self.env.eef_pose()[0]
        self.trace.append(now)
        return float(np.linalg.norm(target - now))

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
        blocked = self.gripper_contacts()
        return Outcome(
            ok=False,
            reason=f"not reached: {dist:.3f} m from "
            f"{np.round(target, 3).tolist()} after {max_steps} steps"
            + (f" (the gripper touches {', '.join(map(repr, blocked))})" if blocked else ""),
            steps=max_steps,
        )

    def travel(
        self, goal, exclude: tuple[str, ...] = (), tol: float = 0.006, from_above: bool = False
    ) -> Outcome:
        """Move to ``goal`` along a timed trajectory: an A* path on the voxel map of the current
        scene graph for the hand (and the object it holds), or a straight line. A start inside
        the safety margin of a part is left straight upwards first; with ``from_above``, a goal
        inside it is reached from the first free point straight above it."""
        goal = np.asarray(goal, float)
        if self.straight_line:
            return self.line(goal, tol=tol)
        eef, _ = self.env.eef_pose()
        graph = self.graph()
        offset, height, radius, skip = np.zeros(3), HAND_HEIGHT, HAND_RADIUS, tuple(exclude)
        if self.held is not None and self.in_hand is not None:  # plan for the held object
            held = graph.part(self.held)
            offset = self.in_hand - [0.0, 0.0, held.half_extents[2]]  # its bottom
            height -= offset[2]
            radius = max(radius, float(max(held.half_extents[:2])) + 0.01)
            skip = (*skip, self.held)
        vmap = build_voxel_map(graph, gripper_radius=radius, exclude=skip, tool_height=height)
        start, end = eef + offset, goal + offset
        if vmap.inside(start) and vmap.blocking_part(start) is not None:  # rise out first
            free = free_above(vmap, start)
            if free is None:
                return Outcome(
                    ok=False, reason=f"no path: boxed in by {vmap.blocking_part(start)!r}"
                )
            self.line(free - offset + [0.0, 0.0, 0.02], tol=0.01)
            start = self.env.eef_pose()[0] + offset
        final = None  # the goal, when it is reached from straight above
        if from_above and vmap.inside(end) and vmap.blocking_part(end) is not None:
            final, end = goal, free_above(vmap, end)
            if end is None:
                return Outcome(
                    ok=False,
                    reason=f"no path: {np.round(goal, 3).tolist()} has no free space above it",
                )
            goal = end - offset
        try:
            path = plan_path(vmap, start, end, delta=SAFETY_DISTANCE)
        except MotionError as exc:
            return Outcome(ok=False, reason=f"no path: {exc}")
        vmap.origin = vmap.origin - offset  # the same map, in end-effector coordinates
        traj = make_trajectory(
            path.waypoints - offset, vmap, required=radius, v_max=V_MAX, a_max=A_MAX
        )
        self.trajectories.append(traj)
        moved = self._follow(traj, goal, tol if final is None else 0.01)
        if final is None or not moved.ok:
            return moved
        down = self.line(final, tol=tol, v_max=0.15)
        return down.model_copy(update={"steps": moved.steps + down.steps})

    def line(self, goal, tol: float = 0.006, v_max: float = V_MAX) -> Outcome:
        """Move to ``goal`` on a timed straight line (short moves: descents, lifts, retreats)."""
        goal = np.asarray(goal, float)
        eef, _ = self.env.eef_pose()
        traj = make_trajectory(np.array([eef, goal]), v_max=v_max, a_max=A_MAX)
        return self._follow(traj, goal, tol)

    def _follow(self, traj: Trajectory, goal: np.ndarray, tol: float) -> Outcome:
        dt = self.env.control_timestep
        steps = 0
        for t in np.arange(dt, traj.duration + dt / 2, dt):
            target = np.array([np.interp(t, traj.times, traj.points[:, k]) for k in range(3)])
            self._act(target, self.grasp_rotation, self.grip)
            steps += 1
        final = self.move_to(goal, tol=tol, max_steps=120)
        return final.model_copy(update={"steps": steps + final.steps})

    def rotate_held(self, turn: Rotation, steps: int = 30) -> None:
        """Turn the gripper (and what it holds) by ``turn`` (world frame) about the
        end-effector point, holding its position; the in-hand offset turns with it."""
        self.grasp_rotation = turn * self.grasp_rotation
        if self.in_hand is not None:
            self.in_hand = turn.apply(self.in_hand)
        eef, _ = self.env.eef_pose()
        for _ in range(steps):
            self._act(eef, self.grasp_rotation, self.grip)

    def set_gripper(self, command: float, steps: int = 25) -> None:
        self.grip = command
        eef, q = self.env.eef_pose()
        rot = Rotation.from_quat(q, scalar_first=True)
        for _ in range(steps):
            self._act(eef, rot, command)

    def gripper_contacts(self) -> list[str]:
        """Scene parts the gripper (or the object it holds) touches, other than the held one."""
        names = {b: n for n, b in self.env.body_ids.items()}
        held = self.env.body_ids.get(self.held) if self.held else None
        found = set()
        for mine, other in contact_pairs(self.env):
            body = body_of(self.env, other)
            if (
                body in names
                and body != held
                and (is_gripper_geom(self.env, mine) or body_of(self.env, mine) == held)
            ):
                found.add(names[body])
        return sorted(found)

    def touching(self, part: str) -> bool:
        """Whether a finger pad of the gripper touches ``part``'s geoms (simulator contacts)."""
        body = self.env.body_ids[part]
        return any(
            body_of(self.env, other) == body and is_gripper_geom(self.env, mine)
            for mine, other in contact_pairs(self.env)
        )

    def top_down(self, req: RequireResult) -> Rotation:
        """Gripper pointing down, fingers closing across the longest extent of the target's bar."""
        closing = closing_across_bar(req.target_part)
        turn = Rotation.identity()
        if req.joint is not None and req.joint.joint_type == "hinge":  # the wrist turns with it
            turn = Rotation.from_rotvec(
                np.asarray(req.joint.axis) * (req.joint.open_position - req.joint.position)
            )
        return self.closing_rotation(closing, turn)

    def closing_rotation(self, closing, turn: Rotation | None = None) -> Rotation:
        """Gripper pointing down with the fingers closing along ``closing`` (horizontal); of the
        two symmetric finger assignments, the one with the smaller wrist turn (also after
        ``turn``, the rotation the wrist makes during the primitive)."""
        closing = np.asarray(closing, float)
        closing = closing / np.linalg.norm(closing)
        turn = turn or Rotation.identity()
        a0, c0 = np.array([0.0, 0.0, -1.0]), self.closing_at_start
        start = np.column_stack([a0, c0, np.cross(a0, c0)])
        best, best_cost = self.down, np.inf
        for sign in (1.0, -1.0):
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
        if req.target_part.movable:
            return self._approach_object(req)
        point = grasp_point(req)
        self.grasp_rotation = self.top_down(req)
        self.grip = CLOSE  # the hand capsule of the path covers closed fingers only
        above = self.travel(point + UP, exclude=(req.target,))
        if not above.ok:
            return above.model_copy(update={"reason": f"approach {req.target}: {above.reason}"})
        self.set_gripper(OPEN, steps=OPEN_STEPS)
        down = self.line(point, v_max=0.15)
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
        return self.line(eef + UP, tol=0.01)

    # ---- free objects ------------------------------------------------------------------------
    def _approach_object(self, req: RequireResult) -> Outcome:
        try:
            grasp = top_down_grasp(
                self.graph(),
                req.target,
                FOOTPRINT,
                min_clearance=GRASP_CLEARANCE,
                preferred=self.closing_at_start,
            )
        except MotionError as exc:
            return Outcome(ok=False, reason=f"approach {req.target}: {exc}")
        self.grasp_rotation = self.closing_rotation(grasp.closing)
        self.grip = CLOSE  # the hand capsule of the path covers closed fingers only
        center = self.env.part_pose(req.target)[0]  # where the object is now
        center = center + (np.asarray(req.target_part.center) - req.target_part.position)
        above = self.travel(center + UP, exclude=(req.target,), from_above=True)
        if not above.ok:
            return Outcome(ok=False, reason=f"approach {req.target}: {above.reason}")
        self.set_gripper(OPEN, steps=OPEN_STEPS)  # the grasp footprint was checked open here
        down = self.line(center, v_max=0.15)
        if not down.ok:
            return Outcome(ok=False, reason=f"approach {req.target}: {down.reason}")
        return Outcome(ok=True, steps=above.steps + down.steps)

    def pick(self, req: RequireResult) -> Outcome:
        """Close on the free object and lift it; fails when it is not in the fingers."""
        z0 = self.env.part_pose(req.target)[0][2]
        self.set_gripper(CLOSE, steps=30)
        if not self.touching(req.target):
            self.set_gripper(OPEN)
            return Outcome(ok=False, reason=f"pick: no contact with {req.target!r}")
        eef, _ = self.env.eef_pose()
        lift = self.line(eef + UP, tol=0.01, v_max=0.15)
        rise = self.env.part_pose(req.target)[0][2] - z0
        if rise < 0.5 * PREGRASP_HEIGHT or not self.touching(req.target):
            return Outcome(
                ok=False,
                reason=f"pick: {req.target!r} slipped (rose {rise:.3f} m)",
                steps=lift.steps,
            )
        self.held = req.target
        self.in_hand = self.env.part_pose(req.target)[0] - self.env.eef_pose()[0]
        return Outcome(ok=True, steps=30 + lift.steps)

    def place(self, req: RequireResult, at=None) -> Outcome:
        """Set the held object down at ``at`` (xy, m) on the target surface."""
        if at is None:
            raise SimError(f"place: no 'at' position given for the object on {req.target!r}")
        top = float(np.asarray(req.target_part.center)[2] + req.target_part.half_extents[2])
        return self._set_down(req, np.asarray(at[:2], float), top, "place")

    def stack(self, req: RequireResult) -> Outcome:
        """Set the held object down on top of the target object (where it is now)."""
        pos = self.env.part_pose(req.target)[0]
        off = np.asarray(req.target_part.center) - np.asarray(req.target_part.position)
        top = float(pos[2] + off[2] + req.target_part.half_extents[2])
        return self._set_down(req, (pos + off)[:2], top, "stack")

    def _set_down(self, req: RequireResult, xy: np.ndarray, top: float, what: str) -> Outcome:
        held = self.held
        if held is None or self.in_hand is None:
            return Outcome(ok=False, reason=f"{what}: the gripper holds nothing")
        half = float(self.graph().part(held).half_extents[2])
        goal = np.r_[xy, top + half + SET_DOWN_GAP] - self.in_hand  # end-effector goal
        above = self.travel(goal + 0.08 * Z, from_above=True)
        steps = above.steps
        if not above.ok:
            return Outcome(ok=False, reason=f"{what}: {above.reason}", steps=steps)
        down = self.line(goal + 0.03 * Z, tol=0.004, v_max=0.15)
        steps += down.steps
        if not down.ok:
            return Outcome(ok=False, reason=f"{what}: {down.reason}", steps=steps)
        for _ in range(120):  # lower until the object touches what is under it
            self._act(goal, self.grasp_rotation, CLOSE, 0.15)
            steps += 1
            if self._supported(held) or np.linalg.norm(goal - self.env.eef_pose()[0]) < 0.002:
                break
        if not self.touching(held):
            return Outcome(ok=False, reason=f"{what}: grasp on {held!r} lost", steps=steps)
        self.set_gripper(OPEN, steps=20)
        self.held, self.in_hand = None, None
        eef, _ = self.env.eef_pose()
        up = self.line(eef + UP, tol=0.01)
        steps += 20 + up.steps
        placed = self.env.part_pose(held)[0]
        miss = float(np.linalg.norm(placed[:2] - xy))
        if miss > 0.02:
            return Outcome(
                ok=False, reason=f"{what}: {held!r} set down {miss:.3f} m off", steps=steps
            )
        return Outcome(ok=True, steps=steps)

    def _supported(self, part: str) -> bool:
        """Whether ``part`` touches anything but the gripper."""
        body = self.env.body_ids[part]
        return any(
            body_of(self.env, mine) == body and not is_gripper_geom(self.env, other)
            for mine, other in contact_pairs(self.env)
        )
