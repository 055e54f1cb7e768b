"""Tactile contour extraction (the paper's Algorithm 1), vectorised numpy.

Pixels: x to the right, y down. Line angles are directions in [0, 180) degrees measured from +x
towards +y.

Steps: intensity (or the difference to the no-contact reference) -> Gaussian smoothing ->
central-difference gradient magnitude G and direction -> T_texture = floor(mean of non-zero G)
-> non-maximum suppression -> dual thresholds with hysteresis -> Hough lines -> the dominant line
direction refined by a least-squares fit of the contour points of the dominant line family.

Following the paper's three regions (non-contact, texture, contour), two bands of dual
thresholds are used: the *contour* band (``T_low = LOW_FACTOR * T_texture``, ``T_high =
HIGH_FACTOR * T_texture``) gives the contour points C, and the lower *texture* band
(``TEXTURE_FACTORS``) adds the texture edges (e.g. a cup's ridges) from which, together with C,
the Hough lines and the pose are taken. The *fixed* baseline uses :data:`FIXED_THRESHOLDS` and
:data:`FIXED_TEXTURE_THRESHOLDS` whatever the image.
"""

from __future__ import annotations

import math
from typing import Literal

import cv2
import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from skilltransfer.tactile.errors import TactileError

Method = Literal["adaptive", "fixed"]
SIGMA = 2.0
"""Gaussian smoothing, pixels."""
LOW_FACTOR, HIGH_FACTOR = 4.0, 8.0
"""Adaptive thresholds as multiples of T_texture (chosen on taxim renders, seed 1)."""
FIXED_THRESHOLDS = (8.0, 16.0)
"""The fixed baseline's (low, high): the adaptive thresholds of a nominal frame (1 mm press,
shadows, no noise, T_texture = 2 on the difference image), frozen for every frame."""
PEAK_CAP = 0.5
"""The adaptive T_high is at most this share of the frame's strongest gradient."""
TEXTURE_FACTORS = (1.5, 3.0)
"""The texture band as multiples of T_texture."""
FIXED_TEXTURE_THRESHOLDS = (3.0, 6.0)
"""The fixed baseline's texture band (the adaptive one of the same nominal frame)."""
CONTACT_GRADIENT = 6.0
"""A frame is in contact when at least MIN_EDGE_PIXELS edge points have a gradient this
strong (absolute, so that adaptive thresholds on a noise-only frame do not report contact)."""
MIN_COMPONENT = 15
"""Contour pieces of fewer 8-connected pixels are dropped (both methods)."""
MIN_EDGE_PIXELS = 30
"""Fewer contour points than this means no contact."""
FAMILY_TOLERANCE_DEG = 6.0
"""Hough segments within this of the dominant direction form its line family."""


class Line(BaseModel):
    x1: float
    y1: float
    x2: float
    y2: float
    angle_deg: float


class Contour(BaseModel):
    """Result of one extraction."""

    model_config = ConfigDict(arbitrary_types_allowed=True)
    points: np.ndarray = Field(description="N x 2 contour points (x, y), pixels")
    texture_points: np.ndarray = Field(description="K x 2 texture-band edge points (x, y)")
    lines: list[Line]
    dominant_angle_deg: float | None
    T_texture: float
    thresholds: tuple[float, float]
    contact: bool
    method: Method

    def to_json(self) -> dict:
        return {
            "contour_points": self.points.astype(int).tolist(),
            "lines": [ln.model_dump() for ln in self.lines],
            "dominant_angle_deg": self.dominant_angle_deg,
            "T_texture": self.T_texture,
            "thresholds": list(self.thresholds),
            "contact": self.contact,
        }


def intensity(frame: np.ndarray, reference: np.ndarray | None = None) -> np.ndarray:
    """Float 0-255 image: the frame's mean channel, or its absolute difference to ``reference``."""
    f = frame.astype(np.float32)
    if reference is None:
        return f.mean(axis=2)
    if reference.shape != frame.shape:
        raise TactileError(f"reference frame {reference.shape} differs from frame {frame.shape}")
    return np.abs(f - reference.astype(np.float32)).sum(axis=2)


def gradients(smoothed: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Central-difference gradient magnitude and direction (rad); zero on the 1-px border."""
    gx = np.zeros_like(smoothed)
    gy = np.zeros_like(smoothed)
    gx[:, 1:-1] = smoothed[:, 2:] - smoothed[:, :-2]
    gy[1:-1, :] = smoothed[2:, :] - smoothed[:-2, :]
    mag = np.hypot(gx, gy)
    mag[0, :] = mag[-1, :] = mag[:, 0] = mag[:, -1] = 0.0
    return mag, np.arctan2(gy, gx)


def texture_threshold(mag: np.ndarray) -> float:
    """T_texture = floor(mean of the non-zero gradient values)."""
    nz = mag[mag > 0]
    return float(math.floor(nz.mean())) if nz.size else 0.0


def non_maximum_suppression(mag: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """Keep pixels that are maxima along their gradient direction (4 quantised directions)."""
    q = np.rint(theta * (4.0 / np.pi)).astype(np.int8) % 4  # 0: x, 1: diag +, 2: y, 3: diag -
    p = np.pad(mag, 1)
    c = p[1:-1, 1:-1]
    neighbours = (
        (p[1:-1, 2:], p[1:-1, :-2]),
        (p[2:, 2:], p[:-2, :-2]),
        (p[2:, 1:-1], p[:-2, 1:-1]),
        (p[2:, :-2], p[:-2, 2:]),
    )
    keep = np.zeros(mag.shape, bool)
    for k, (a, b) in enumerate(neighbours):
        keep |= (q == k) & (c >= a) & (c >= b)
    return np.where(keep, mag, 0.0).astype(mag.dtype)


def hysteresis(nms: np.ndarray, low: float, high: float) -> np.ndarray:
    """Weak pixels (>= low) survive when 8-connected to a strong one (>= high)."""
    weak = nms >= low
    strong = nms >= high
    n, labels = cv2.connectedComponents(weak.astype(np.uint8), connectivity=8)
    has_strong = np.zeros(n, bool)
    has_strong[np.unique(labels[strong])] = True
    has_strong[0] = False
    return has_strong[labels]


def drop_small(edges: np.ndarray, min_pixels: int = MIN_COMPONENT) -> np.ndarray:
    """Remove 8-connected edge pieces smaller than ``min_pixels``."""
    _, labels, stats, _ = cv2.connectedComponentsWithStats(edges.astype(np.uint8), connectivity=8)
    keep = stats[:, cv2.CC_STAT_AREA] >= min_pixels
    keep[0] = False
    return keep[labels]


def line_angle(dx: float, dy: float) -> float:
    """Direction of a line in [0, 180) degrees from +x towards +y (image y down)."""
    return float(np.rad2deg(np.arctan2(dy, dx)) % 180.0)


def _angle_diff(a: np.ndarray, b: float) -> np.ndarray:
    d = np.abs(a - b) % 180.0
    return np.minimum(d, 180.0 - d)


def dominant_direction(lines: list[Line], points: np.ndarray) -> float | None:
    """Length-weighted peak of the segment directions, refined by least squares on the points."""
    if not lines:
        return None
    angles = np.array([ln.angle_deg for ln in lines])
    lengths = np.array([math.hypot(ln.x2 - ln.x1, ln.y2 - ln.y1) for ln in lines])
    hist = np.bincount(np.round(angles).astype(int) % 180, weights=lengths, minlength=180)
    smooth = sum(np.roll(hist, k) for k in range(-3, 4))
    peak = float(np.argmax(smooth))
    family = [
        ln
        for ln, a in zip(lines, angles, strict=True)
        if _angle_diff(np.array([a]), peak)[0] <= FAMILY_TOLERANCE_DEG
    ]
    # label the pixels within ~1.5 px of each family segment, centre the contour points of each
    # segment on their own mean, and fit one direction to all of them (total least squares)
    label = np.zeros((int(points[:, 1].max()) + 2, int(points[:, 0].max()) + 2), np.int32)
    for k, ln in enumerate(family, start=1):
        cv2.line(label, (int(ln.x1), int(ln.y1)), (int(ln.x2), int(ln.y2)), k, thickness=3)
    ids = label[points[:, 1].astype(int), points[:, 0].astype(int)]
    counts = np.bincount(ids, minlength=len(family) + 1)
    sel = (ids > 0) & (counts[ids] >= 5)
    if sel.sum() < 5:
        return round(peak % 180.0, 3)
    pts, grp = points[sel], ids[sel]
    means = (
        np.column_stack([np.bincount(grp, pts[:, d], minlength=len(family) + 1) for d in (0, 1)])
        / np.maximum(counts, 1)[:, None]
    )
    _, _, vt = np.linalg.svd(pts - means[grp], full_matrices=False)
    return round(line_angle(vt[0, 0], vt[0, 1]), 3)


def extract(
    frame: np.ndarray, reference: np.ndarray | None = None, method: Method = "adaptive"
) -> Contour:
    """Contour points, Hough lines and the dominant direction of a 320x240 RGB frame."""
    if method not in ("adaptive", "fixed"):
        raise TactileError(f"method: expected adaptive or fixed, not {method!r}")
    smoothed = cv2.GaussianBlur(intensity(frame, reference), (0, 0), SIGMA)
    mag, theta = gradients(smoothed)
    t_texture = texture_threshold(mag)
    if method == "adaptive":
        # the cap keeps a clean (noise-free) frame, whose mean gradient is all edge, usable
        high = max(min(HIGH_FACTOR * t_texture, PEAK_CAP * float(mag.max())), 2.0)
        low = max(min(LOW_FACTOR * t_texture, high / 2), 1.0)
        t_low, t_high = (max(f * t_texture, 0.5) for f in TEXTURE_FACTORS)
    else:
        (low, high), (t_low, t_high) = FIXED_THRESHOLDS, FIXED_TEXTURE_THRESHOLDS
    nms = non_maximum_suppression(mag, theta)
    edges = drop_small(hysteresis(nms, low, high))
    texture = drop_small(hysteresis(nms, t_low, t_high)) & ~edges
    points = _points(edges)
    both = edges | texture
    contact = int(np.count_nonzero(both & (mag >= CONTACT_GRADIENT))) >= MIN_EDGE_PIXELS
    lines: list[Line] = []
    if contact:
        segs = cv2.HoughLinesP(
            both.astype(np.uint8) * 255,
            rho=1,
            theta=np.pi / 180,
            threshold=20,
            minLineLength=15,
            maxLineGap=3,
        )
        for x1, y1, x2, y2 in [] if segs is None else segs[:, 0, :]:
            lines.append(
                Line(
                    x1=float(x1),
                    y1=float(y1),
                    x2=float(x2),
                    y2=float(y2),
                    angle_deg=round(line_angle(x2 - x1, y2 - y1), 3),
                )
            )
    return Contour(
        points=points,
        texture_points=_points(texture),
        lines=lines,
        dominant_angle_deg=dominant_direction(lines, _points(both)) if contact else None,
        T_texture=t_texture,
        thresholds=(float(low), float(high)),
        contact=contact,
        method=method,
    )


def _points(mask: np.ndarray) -> np.ndarray:
    ys, xs = np.nonzero(mask)
    return np.column_stack([xs, ys]).astype(float)


def overlay(frame: np.ndarray, contour: Contour) -> np.ndarray:
    """The paper's figure: contour points in blue, Hough lines in green (RGB uint8)."""
    out = frame.copy()
    pts = contour.points.astype(int)
    out[pts[:, 1], pts[:, 0]] = (0, 0, 255)
    for ln in contour.lines:
        cv2.line(out, (int(ln.x1), int(ln.y1)), (int(ln.x2), int(ln.y2)), (0, 255, 0), 1)
    return out
