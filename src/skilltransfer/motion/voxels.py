"""A 3-D voxel map of the workspace built from the scene graph's geoms (scene frame, metres).

Every voxel whose centre lies in a part's geom box (world-axis-aligned, from the scene graph) is
occupied and labelled with that part; the table top (z < 0) is occupied by the support. The
distance field holds, for each voxel, the distance (m) to the nearest occupied voxel
(``scipy.ndimage.distance_transform_edt``). The end effector is a sphere of radius
``gripper_radius``: voxels closer than that to an obstacle are not traversable. With
``tool_height`` > 0 the end effector is a vertical capsule from the point up that far (the hand
and wrist above the fingertips): every obstacle is extruded downwards by ``tool_height``, so
the distance field holds the distance from the capsule's axis segment to the nearest obstacle.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from skilltransfer.library.scene import SceneGraph

FREE = -1


@dataclass
class VoxelMap:
    origin: np.ndarray
    """Centre of voxel (0, 0, 0), m."""
    resolution: float
    owner: np.ndarray
    """nx x ny x nz int array: index into ``names`` of the occupying part, or FREE."""
    names: list[str]
    distance: np.ndarray
    """Distance (m) from each voxel centre to the nearest occupied voxel centre."""
    gripper_radius: float
    tool_height: float = 0.0

    @property
    def shape(self) -> tuple[int, int, int]:
        return tuple(int(n) for n in self.owner.shape)  # type: ignore[return-value]

    def index(self, point) -> tuple[int, int, int]:
        """The voxel containing ``point`` (clipped to the map)."""
        ijk = np.rint((np.asarray(point, float) - self.origin) / self.resolution).astype(int)
        return tuple(int(v) for v in np.clip(ijk, 0, np.asarray(self.shape) - 1))  # type: ignore

    def inside(self, point) -> bool:
        ijk = np.rint((np.asarray(point, float) - self.origin) / self.resolution)
        return bool(np.all(ijk >= 0) and np.all(ijk < np.asarray(self.shape)))

    def center(self, ijk) -> np.ndarray:
        return self.origin + np.asarray(ijk, float) * self.resolution

    def clearance(self, points: np.ndarray) -> np.ndarray:
        """Distance to the nearest obstacle at each point (trilinear in the distance field)."""
        coords = ((np.atleast_2d(points) - self.origin) / self.resolution).T
        return ndimage.map_coordinates(self.distance, coords, order=1, mode="nearest")

    def blocking_part(self, point) -> str | None:
        """The part whose (inflated) geometry holds ``point``, if any."""
        i = self.index(point)
        if self.owner[i] != FREE:
            return self.names[self.owner[i]]
        if self.distance[i] < self.gripper_radius:
            return self.nearest_part(point)
        return None

    def nearest_part(self, point) -> str | None:
        occupied = np.argwhere(self.owner != FREE)
        if occupied.size == 0:
            return None
        d = np.linalg.norm(occupied - np.asarray(self.index(point)), axis=1)
        return self.names[self.owner[tuple(occupied[int(np.argmin(d))])]]


def build_voxel_map(
    graph: SceneGraph,
    resolution: float = 0.01,
    gripper_radius: float = 0.03,
    exclude: tuple[str, ...] = (),
    margin: float = 0.15,
    bounds: tuple[np.ndarray, np.ndarray] | None = None,
    tool_height: float = 0.0,
) -> VoxelMap:
    """Voxelise the scene's geoms; parts in ``exclude`` (e.g. the target) are not obstacles."""
    if resolution <= 0:
        raise ValueError("resolution must be positive")
    boxes = [(p.name, g) for p in graph.parts for g in p.geoms]
    if bounds is None:
        lo = np.min([g.lower for _, g in boxes], axis=0) - margin
        hi = np.max([g.upper for _, g in boxes], axis=0) + margin
        lo[2], hi[2] = -resolution, max(hi[2], 0.5)
    else:
        lo, hi = np.asarray(bounds[0], float), np.asarray(bounds[1], float)
    shape = np.maximum(np.ceil((hi - lo) / resolution).astype(int) + 1, 1)
    names = [p.name for p in graph.parts]
    owner = np.full(shape, FREE, np.int32)
    axes = [lo[k] + np.arange(shape[k]) * resolution for k in range(3)]
    for name, g in boxes:
        if name in exclude:
            continue
        sl = []
        for k in range(3):
            a = np.searchsorted(axes[k], g.lower[k] - 1e-9)
            b = np.searchsorted(axes[k], g.upper[k] + 1e-9)
            sl.append(slice(a, b))
        region = owner[tuple(sl)]
        region[region == FREE] = names.index(name)
    support = [p.name for p in graph.parts if p.category == "table"]
    below = axes[2] < 0
    if below.any():
        floor = owner[:, :, below]
        floor[floor == FREE] = names.index(support[0]) if support else len(names)
        if not support:
            names.append("table")
    if tool_height > 0:  # a capsule up to tool_height collides where an obstacle is above
        occupied = owner != FREE
        extruded = occupied.copy()
        for k in range(1, int(np.ceil(tool_height / resolution)) + 1):
            extruded[:, :, :-k] |= occupied[:, :, k:]
        below_obstacle = extruded & ~occupied
        owner = owner.copy()
        # label each extruded voxel with the part above it (the nearest one up the column)
        for k in range(1, int(np.ceil(tool_height / resolution)) + 1):
            fill = below_obstacle[:, :, :-k] & (owner[:, :, :-k] == FREE) & occupied[:, :, k:]
            owner[:, :, :-k][fill] = owner[:, :, k:][fill]
    free = owner == FREE
    distance = (
        ndimage.distance_transform_edt(free) * resolution
        if (~free).any()
        else np.full(shape, np.inf)
    )
    return VoxelMap(lo, resolution, owner, names, distance, gripper_radius, tool_height)
