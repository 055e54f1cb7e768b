"""Smoothing (B-spline) and time parameterisation of paths (scene frame, m, s)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import interpolate

from skilltransfer.motion.voxels import VoxelMap


@dataclass
class Trajectory:
    points: np.ndarray
    """N x 3 positions, m."""
    times: np.ndarray
    """N times, s, from 0."""
    smoothed: bool
    """False when the smoothed curve lost the safety distance and the raw path was kept."""

    @property
    def duration(self) -> float:
        return float(self.times[-1])


def smooth_path(
    points: np.ndarray,
    vmap: VoxelMap | None = None,
    required: float = 0.0,
    samples_per_m: float = 200.0,
    smoothing: float | None = None,
) -> tuple[np.ndarray, bool]:
    """A cubic B-spline through the waypoints; the raw path when it would come closer than
    ``required`` (m) to an obstacle (checked on the distance field)."""
    pts = np.asarray(points, float)
    keep = np.r_[True, np.linalg.norm(np.diff(pts, axis=0), axis=1) > 1e-9]
    pts = pts[keep]
    if len(pts) < 4:
        return pts, False
    length = float(np.sum(np.linalg.norm(np.diff(pts, axis=0), axis=1)))
    s = (
        smoothing
        if smoothing is not None
        else len(pts) * (0.25 * (vmap.resolution if vmap else 0.01)) ** 2
    )
    try:
        tck, _ = interpolate.splprep(pts.T, s=s, k=3)
    except (ValueError, TypeError):
        return pts, False
    u = np.linspace(0, 1, max(int(length * samples_per_m), 10))
    curve = np.asarray(interpolate.splev(u, tck)).T
    curve[0], curve[-1] = pts[0], pts[-1]
    if vmap is not None:
        raw_min = float(vmap.clearance(pts).min())
        if float(vmap.clearance(curve).min()) < min(required, raw_min) - 1e-9:
            return pts, False
    return curve, True


def time_parameterise(points: np.ndarray, v_max: float = 0.15, a_max: float = 0.5) -> np.ndarray:
    """Times along a path for a trapezoidal speed profile (m/s, m/s^2), at rest at both ends."""
    if v_max <= 0 or a_max <= 0:
        raise ValueError("v_max and a_max must be positive")
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    s = np.r_[0.0, np.cumsum(seg)]
    total = s[-1]
    if total == 0:
        return np.zeros(len(points))
    ramp = v_max**2 / (2 * a_max)
    if 2 * ramp > total:  # triangular profile
        v_peak = np.sqrt(a_max * total)
        ramp, v_max = total / 2, v_peak
    t_ramp = v_max / a_max
    cruise = (total - 2 * ramp) / v_max

    def time_at(x: float) -> float:
        if x <= ramp:
            return float(np.sqrt(2 * x / a_max))
        if x <= total - ramp:
            return t_ramp + (x - ramp) / v_max
        rest = total - x
        return 2 * t_ramp + cruise - float(np.sqrt(2 * max(rest, 0.0) / a_max))

    return np.array([time_at(x) for x in s])


def make_trajectory(
    points: np.ndarray,
    vmap: VoxelMap | None = None,
    required: float = 0.0,
    v_max: float = 0.15,
    a_max: float = 0.5,
) -> Trajectory:
    curve, smoothed = smooth_path(points, vmap, required)
    return Trajectory(curve, time_parameterise(curve, v_max, a_max), smoothed)
