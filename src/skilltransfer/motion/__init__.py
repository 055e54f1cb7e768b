"""Motion-level transfer: voxel maps from the scene graph, A* with the collision loss, joint-aware
goals, smoothing and timing (issue 5). Scene frame, metres, seconds.

Public API::

    from skilltransfer.motion import build_voxel_map, plan_path, joint_path, make_trajectory
"""

from skilltransfer.motion.astar import Path, collision_loss, plan_path
from skilltransfer.motion.errors import MotionError, NoPathError
from skilltransfer.motion.goals import grasp_point, joint_path, outward_direction, pregrasp_point
from skilltransfer.motion.trajectory import Trajectory, make_trajectory, smooth_path
from skilltransfer.motion.voxels import VoxelMap, build_voxel_map

__all__ = [
    "MotionError",
    "NoPathError",
    "Path",
    "Trajectory",
    "VoxelMap",
    "build_voxel_map",
    "collision_loss",
    "grasp_point",
    "joint_path",
    "make_trajectory",
    "outward_direction",
    "plan_path",
    "pregrasp_point",
    "smooth_path",
]
