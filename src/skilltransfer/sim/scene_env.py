"""A robosuite environment for any scene MJCF that follows the project's scene convention.

The scene's top-level bodies (except the ``table``-category support, which robosuite's
``TableArena`` replaces) are attached with MuJoCo's ``MjSpec`` under the prefix ``scene/`` at the
table top, so the scene frame (origin at the table-top centre) is the robosuite world frame
shifted by :data:`TABLE_TOP` in z. The robot is robosuite's IIWA with its default gripper and the
OSC_POSE controller, standing at -x facing +x. Positions below are in the *scene* frame, metres;
quaternions w-x-y-z.
"""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np

from skilltransfer.library.mjcf import load_model, scene_from_model
from skilltransfer.library.scene import SceneGraph
from skilltransfer.library.spatial import container_of
from skilltransfer.library.state import Measurement, Pose, apply_obtain, set_joint_position
from skilltransfer.motion.errors import MotionError
from skilltransfer.motion.grasps import top_down_grasp
from skilltransfer.sim.errors import SimError
from skilltransfer.sim.gripper import FOOTPRINT, PLACEMENT_GRASP_CLEARANCE

TABLE_TOP = np.array([0.0, 0.0, 0.8])
"""robosuite's table-top centre in its world frame, m."""
TABLE_SIZE = (0.8, 0.8, 0.05)
PREFIX = "scene/"
PLACEMENT_MARGIN = 0.015
"""m: clearance kept between a sampled object and its container's walls and other objects."""
PLACEMENT_TRIES = 300
"""Placements drawn before giving up on one where every object can be grasped (in the
shipped door cabinet about 1 in 10 draws can be)."""


def _robosuite_env_class():
    from robosuite.environments.manipulation.manipulation_env import ManipulationEnv

    return ManipulationEnv


def make_scene_env(
    scene: str | Path,
    seed: int = 0,
    control_freq: int = 20,
    horizon: int = 1000,
    render: bool = False,
):
    """A :class:`SceneEnv` for ``scene`` (robosuite is imported here)."""
    from robosuite.controllers import load_composite_controller_config

    cls = scene_env_class()
    config = load_composite_controller_config(controller=None, robot="IIWA")
    return cls(
        scene=Path(scene),
        seed=seed,
        controller_configs=config,
        has_renderer=False,
        has_offscreen_renderer=render,
        use_camera_obs=False,
        control_freq=control_freq,
        horizon=horizon,
        hard_reset=False,
        ignore_done=True,
    )


_CLS = None


def scene_env_class():
    """The SceneEnv class (defined on first use, subclassing robosuite's ManipulationEnv)."""
    global _CLS
    if _CLS is None:
        _CLS = _define()
    return _CLS


def _define():
    from robosuite.models.arenas import TableArena
    from robosuite.models.tasks import ManipulationTask
    from robosuite.utils.binding_utils import MjSim

    manipulation_env = _robosuite_env_class()

    class SceneEnv(manipulation_env):
        """IIWA + table + the scene's bodies; cups re-placed at every reset from the seed."""

        def __init__(self, scene: Path, seed: int = 0, **kwargs):
            self.scene_path = Path(scene)
            self.scene_model = load_model(self.scene_path)  # errors name the file
            self.initial_graph = scene_from_model(
                self.scene_model, self.scene_path.stem, source=str(self.scene_path)
            )
            self._support = {p.name for p in self.initial_graph.parts if p.category == "table"}
            self._seed = seed
            super().__init__(robots="IIWA", **kwargs)

        # ---- model -------------------------------------------------------------------------
        def _load_model(self):
            super()._load_model()
            robot = self.robots[0].robot_model
            robot.set_base_xpos(robot.base_xpos_offset["table"](TABLE_SIZE[0]))
            arena = TableArena(table_full_size=TABLE_SIZE, table_offset=TABLE_TOP)
            arena.set_origin([0, 0, 0])
            self.model = ManipulationTask(
                mujoco_arena=arena, mujoco_robots=[r.robot_model for r in self.robots]
            )

        def _initialize_sim(self, xml_string=None):
            xml = xml_string or self.model.get_xml()
            for process in self._xml_processors:
                xml = process(xml)
            base = mujoco.MjSpec.from_string(xml)
            scene = mujoco.MjSpec.from_file(str(self.scene_path))
            for light in list(scene.worldbody.lights):
                scene.delete(light)
            for body in list(scene.worldbody.bodies):
                if body.name in self._support:
                    scene.delete(body)
            for geom in scene.geoms:  # robosuite's cameras show group 1 (visual) geoms only
                if geom.group == 0:
                    geom.group = 1
            frame = base.worldbody.add_frame(pos=TABLE_TOP)
            for body in list(scene.worldbody.bodies):
                frame.attach_body(body, PREFIX, "")
            try:
                self.sim = MjSim(base.compile())
            except ValueError as exc:
                raise SimError(
                    f"{self.scene_path}: cannot merge the scene into robosuite: "
                    f"{' '.join(str(exc).split())}"
                ) from None
            self.sim.forward()
            self.initialize_time(self.control_freq)

        def _setup_references(self):
            super()._setup_references()
            m = self.sim.model._model
            self.body_ids = {
                p.name: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, PREFIX + p.name)
                for p in self.initial_graph.parts
                if p.name not in self._support
            }
            self.joint_qpos = {}
            for j in self.initial_graph.joints():
                jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, PREFIX + j.joint)
                self.joint_qpos[j.joint] = int(m.jnt_qposadr[jid])
            self.free_qpos = {}
            for p in self.initial_graph.parts:
                if p.movable:
                    bid = self.body_ids[p.name]
                    self.free_qpos[p.name] = int(m.jnt_qposadr[m.body_jntadr[bid]])

        def _reset_internal(self):
            super()._reset_internal()
            self._place_movables()

        def reward(self, action=None):
            return 0.0

        def _check_success(self):
            return False

        # ---- seeded placement --------------------------------------------------------------
        def reseed(self, seed: int) -> None:
            """Use ``seed`` for the object placement of the following resets."""
            self._seed = seed

        def _place_movables(self) -> None:
            """Sample each movable part's xy and yaw inside its initial container, until every
            movable has a collision-free top-down grasp once the containers are open."""
            rng = np.random.default_rng(self._seed)  # the same placement for the same seed
            problem = ""
            for _ in range(PLACEMENT_TRIES):
                poses = self._sample_poses(rng)
                problem = self._ungraspable(poses)
                if not problem:
                    break
            else:
                raise SimError(
                    f"{self.scene_path}: no placement in {PLACEMENT_TRIES} tries where every "
                    f"object can be grasped ({problem})"
                )
            qpos = self.sim.data.qpos
            for name, (pos, quat) in poses.items():
                adr = self.free_qpos[name]
                qpos[adr : adr + 3] = pos + TABLE_TOP
                qpos[adr + 3 : adr + 7] = quat
            self.sim.forward()

        def _sample_poses(self, rng: np.random.Generator) -> dict[str, tuple[np.ndarray, list]]:
            graph = self.initial_graph
            placed: list[tuple[np.ndarray, float]] = []
            poses = {}
            for p in sorted((p for p in graph.parts if p.movable), key=lambda p: p.name):
                box = container_of(graph, p)
                radius = float(max(p.half_extents[:2]))
                pos = np.asarray(p.position)
                if box is not None:
                    lo = np.asarray(box.box.lower[:2]) + radius + PLACEMENT_MARGIN + 0.01
                    hi = np.asarray(box.box.upper[:2]) - radius - PLACEMENT_MARGIN - 0.01
                    for _ in range(200):
                        xy = rng.uniform(lo, hi) if np.all(hi > lo) else pos[:2]
                        if all(
                            np.linalg.norm(xy - q) > radius + r + PLACEMENT_MARGIN
                            for q, r in placed
                        ):
                            break
                    else:
                        raise SimError(
                            f"{self.scene_path}: no room in {box.name!r} for "
                            f"{p.name!r} and the other objects"
                        )
                    pos = np.r_[xy, pos[2] + 0.001]
                placed.append((pos[:2], radius))
                yaw = rng.uniform(-math.pi, math.pi)
                poses[p.name] = (pos, [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])
            return poses

        def _ungraspable(self, poses: dict[str, tuple[np.ndarray, list]]) -> str:
            """Why some object could not be grasped from above with every joint open ('' if
            all can)."""
            measured = Measurement(
                part_poses={
                    n: Pose(position=list(pos), orientation=list(q))
                    for n, (pos, q) in poses.items()
                }
            )
            graph = apply_obtain(self.initial_graph, [], measured=measured)
            for joint in graph.joints():
                set_joint_position(graph, joint, joint.open_position)
            for name in poses:
                try:
                    top_down_grasp(graph, name, FOOTPRINT, min_clearance=PLACEMENT_GRASP_CLEARANCE)
                except MotionError as exc:
                    return str(exc)
            return ""

        # ---- state in the scene frame --------------------------------------------------------
        def part_pose(self, name: str) -> tuple[np.ndarray, np.ndarray]:
            bid = self.body_ids[name]
            return (self.sim.data.xpos[bid] - TABLE_TOP).copy(), self.sim.data.xquat[bid].copy()

        def joint_position(self, joint: str) -> float:
            return float(self.sim.data.qpos[self.joint_qpos[joint]])

        def measure(self) -> Measurement:
            """Joint positions and movable-part poses measured in the simulator."""
            poses = {}
            for name in self.free_qpos:
                pos, q = self.part_pose(name)
                poses[name] = Pose(position=pos.tolist(), orientation=q.tolist())
            return Measurement(
                joint_positions={j: self.joint_position(j) for j in self.joint_qpos},
                part_poses=poses,
            )

        def scene_graph(self) -> SceneGraph:
            """The scene graph refreshed from the simulator state."""
            return apply_obtain(self.initial_graph, [], measured=self.measure())

        def eef_pose(self) -> tuple[np.ndarray, np.ndarray]:
            """End-effector position (scene frame, m) and orientation (w-x-y-z)."""
            robot = self.robots[0]
            site = robot.eef_site_id["right"]
            pos = self.sim.data.site_xpos[site] - TABLE_TOP
            mat = self.sim.data.site_xmat[site].reshape(3, 3)
            q = np.empty(4)
            mujoco.mju_mat2Quat(q, mat.flatten())
            return pos.copy(), q

        def opened_fraction(self, joint: str) -> float:
            j = next(j for j in self.initial_graph.joints() if j.joint == joint)
            span = j.open_position - j.closed_position
            return (self.joint_position(joint) - j.closed_position) / span

    return SceneEnv
