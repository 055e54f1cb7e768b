"""Contour accuracy: RMSE both ways between point sets, and circle fits. Units: pixels."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree


def rmse_to(points: np.ndarray, truth: np.ndarray) -> float | None:
    """RMSE of the distance from each of ``points`` to the nearest of ``truth`` (None if empty)."""
    if len(points) == 0 or len(truth) == 0:
        return None
    dist, _ = cKDTree(truth).query(points)
    return float(np.sqrt(np.mean(dist**2)))


def contour_rmse(extracted: np.ndarray, truth: np.ndarray) -> tuple[float | None, float | None]:
    """(extracted -> truth, truth -> extracted): spurious points count in the first, missing
    edges in the second."""
    return rmse_to(extracted, truth), rmse_to(truth, extracted)


def fit_circle(points: np.ndarray) -> tuple[np.ndarray, float] | None:
    """Least-squares (Kasa) circle through 2-D points: (centre, radius), or None."""
    if len(points) < 3:
        return None
    x, y = points[:, 0], points[:, 1]
    a = np.column_stack([x, y, np.ones_like(x)])
    b = x**2 + y**2
    (cx2, cy2, c), *_ = np.linalg.lstsq(a, b, rcond=None)
    cx, cy = cx2 / 2, cy2 / 2
    r2 = c + cx**2 + cy**2
    if r2 <= 0:
        return None
    return np.array([cx, cy]), float(np.sqrt(r2))


def angle_error_deg(estimated: float, truth: float) -> float:
    """Absolute difference of two line directions, modulo 180 degrees."""
    d = abs(estimated - truth) % 180.0
    return min(d, 180.0 - d)
