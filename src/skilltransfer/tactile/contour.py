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
from typing import Literal, NamedTuple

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
HOUGH_THETA = np.pi / 180
"""Hough angle resolution, rad. 2-degree bins (tried at full resolution, 3-px family bands)
halved the Hough time but doubled the mean stripe-angle error, 0.10 -> 0.19 degrees."""
HOUGH_POOL = 2
"""The Hough transform runs on the edge map max-pooled by this factor (half the points, about
half the time); its segments are scaled back to full-resolution pixels, and the dominant
direction is refined on the full-resolution points."""
HOUGH_VOTES, HOUGH_MIN_LENGTH, HOUGH_MAX_GAP = 10, 8, 1
"""``cv2.HoughLinesP`` threshold, minimum length and gap, in pooled pixels (x2 at full size)."""
FAMILY_BAND = 5
"""Width in pixels of the square band around each dominant-family segment whose points it
fits."""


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
    segments: np.ndarray = Field(description="L x 4 Hough segments (x1, y1, x2, y2), pixels")
    dominant_angle_deg: float | None
    T_texture: float
    thresholds: tuple[float, float]
    contact: bool
    method: Method

    @property
    def lines(self) -> list[Line]:
        """The Hough segments with their directions in [0, 180) degrees."""
        angles = np.round(segment_angles(self.segments), 3)
        return [
            Line(x1=x1, y1=y1, x2=x2, y2=y2, angle_deg=a)
            for (x1, y1, x2, y2), a in zip(self.segments.tolist(), angles.tolist(), strict=True)
        ]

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
    """Float 0-255 image: the frame's mean channel, or the sum over channels of its absolute
    difference to ``reference`` (uint8 frames; OpenCV, so one pass over the pixels)."""
    if reference is None:
        return cv2.transform(frame.astype(np.float32), _MEAN)
    if reference.shape != frame.shape:
        raise TactileError(f"reference frame {reference.shape} differs from frame {frame.shape}")
    return cv2.transform(cv2.absdiff(frame, reference).astype(np.float32), _SUM)


_MEAN = np.full((1, 3), 1.0 / 3.0, np.float32)
_SUM = np.ones((1, 3), np.float32)
_TAN_22_5, _TAN_67_5 = math.tan(math.pi / 8), math.tan(3 * math.pi / 8)


class Gradients(NamedTuple):
    """Central-difference gradients of a smoothed image, zero on the 1-px border (float32)."""

    magnitude: np.ndarray
    gx: np.ndarray
    gy: np.ndarray


def gradients(smoothed: np.ndarray) -> Gradients:
    """Central-difference gradient magnitude and components (x to the right, y down)."""
    img = np.ascontiguousarray(smoothed, np.float32)
    gx = cv2.Sobel(img, cv2.CV_32F, 1, 0, ksize=1, borderType=cv2.BORDER_REPLICATE)
    gy = cv2.Sobel(img, cv2.CV_32F, 0, 1, ksize=1, borderType=cv2.BORDER_REPLICATE)
    mag = cv2.magnitude(gx, gy)
    mag[0, :] = mag[-1, :] = mag[:, 0] = mag[:, -1] = 0.0
    return Gradients(mag, gx, gy)


def texture_threshold(mag: np.ndarray) -> float:
    """T_texture = floor(mean of the non-zero gradient values)."""
    n = cv2.countNonZero(mag)
    return float(math.floor(float(mag.sum(dtype=np.float64)) / n)) if n else 0.0


class Maxima(NamedTuple):
    """Non-maximum-suppression survivors, sparse: flat pixel indices (row-major, ascending) and
    their gradient magnitudes, in an image of ``shape`` (rows, columns)."""

    index: np.ndarray
    value: np.ndarray
    shape: tuple[int, int]

    def mask(self, selected: np.ndarray | None = None) -> np.ndarray:
        """uint8 image, 255 at the (selected) maxima."""
        out = np.zeros(self.shape[0] * self.shape[1], np.uint8)
        out[self.index if selected is None else self.index[selected]] = 255
        return out.reshape(self.shape)

    def points(self, selected: np.ndarray) -> np.ndarray:
        """N x 2 (x, y) pixels of the selected maxima, in row-major order."""
        ys, xs = np.divmod(self.index[selected], self.shape[1])
        return np.column_stack([xs, ys]).astype(float)


def non_maximum_suppression(grad: Gradients, floor: float = 0.0) -> Maxima:
    """Pixels that are maxima of the magnitude along their gradient direction rounded to 45
    degrees; pixels at or under ``floor`` are left out without being examined."""
    mag = grad.magnitude
    w = mag.shape[1]
    flat = mag.ravel()
    idx = np.flatnonzero(mag > max(floor, 0.0))  # the border is zero: interior pixels only
    gx, gy = grad.gx.ravel()[idx], grad.gy.ravel()[idx]
    ax, ay = np.abs(gx), np.abs(gy)
    # neighbour step: along x, the (+x, +y) diagonal, along y, or the (+x, -y) diagonal
    step = np.where(gx * gy > 0, w + 1, w - 1)
    step[ay <= _TAN_22_5 * ax] = 1
    step[ay >= _TAN_67_5 * ax] = w
    c = flat[idx]
    peak = (c >= flat[idx + step]) & (c >= flat[idx - step])
    return Maxima(idx[peak], c[peak], (mag.shape[0], w))


def hysteresis(maxima: Maxima, low: float, high: float, min_pixels: int = 1) -> np.ndarray:
    """Which maxima survive (bool per maximum): weak ones (>= low) 8-connected to a strong one
    (>= high), in pieces of at least ``min_pixels`` (a piece that survives is a whole weak
    component, so one labelling)."""
    weak = maxima.value >= low
    n, labels = cv2.connectedComponents(maxima.mask(weak), connectivity=8)
    label = labels.ravel()[maxima.index[weak]]
    keep = np.zeros(n, bool)
    keep[label[maxima.value[weak] >= high]] = True
    keep &= np.bincount(label, minlength=n) >= min_pixels
    out = np.zeros(len(maxima.index), bool)
    out[weak] = keep[label]
    return out


def line_angle(dx: float, dy: float) -> float:
    """Direction of a line in [0, 180) degrees from +x towards +y (image y down)."""
    return float(np.rad2deg(np.arctan2(dy, dx)) % 180.0)


def segment_angles(segments: np.ndarray) -> np.ndarray:
    """Directions of N x 4 segments (x1, y1, x2, y2) in [0, 180) degrees, as :func:`line_angle`."""
    d = segments[:, 2:] - segments[:, :2]
    return np.rad2deg(np.arctan2(d[:, 1], d[:, 0])) % 180.0


def _angle_diff(a: np.ndarray, b: float) -> np.ndarray:
    d = np.abs(a - b) % 180.0
    return np.minimum(d, 180.0 - d)


def dominant_direction(
    segments: np.ndarray, points: np.ndarray, shape: tuple[int, int]
) -> float | None:
    """Length-weighted peak of the directions of ``segments`` (N x 4: x1, y1, x2, y2), refined
    by total least squares on the ``points`` (M x 2: x, y) of an image of ``shape`` (rows,
    columns) that lie on the dominant family."""
    if len(segments) == 0:
        return None
    d = segments[:, 2:] - segments[:, :2]
    angles = segment_angles(segments)
    lengths = np.hypot(d[:, 0], d[:, 1])
    hist = np.bincount(np.round(angles).astype(int) % 180, weights=lengths, minlength=180)
    smooth = np.convolve(np.concatenate([hist[-3:], hist, hist[:3]]), np.ones(7), "valid")
    peak = float(np.argmax(smooth))
    family = np.round(segments[_angle_diff(angles, peak) <= FAMILY_TOLERANCE_DEG]).astype(int)
    # label the pixels in a band around each family segment (where bands overlap, the later
    # segment's), centre the points of each segment on their own mean, and fit one direction
    # to all of them (total least squares)
    label = np.zeros(shape, np.uint16)
    for k, (x1, y1, x2, y2) in enumerate(family[:65535].tolist(), start=1):
        cv2.line(label, (x1, y1), (x2, y2), k)
    label = cv2.dilate(label, np.ones((FAMILY_BAND, FAMILY_BAND), np.uint8))
    ids = label[points[:, 1].astype(int), points[:, 0].astype(int)].astype(np.intp)
    counts = np.bincount(ids, minlength=len(family) + 1)
    sel = (ids > 0) & (counts[ids] >= 5)
    if sel.sum() < 5:
        return round(peak % 180.0, 3)
    pts, grp = points[sel], ids[sel]
    means = (
        np.column_stack([np.bincount(grp, pts[:, d], minlength=len(family) + 1) for d in (0, 1)])
        / np.maximum(counts, 1)[:, None]
    )
    centred = pts - means[grp]
    _, vecs = np.linalg.eigh(centred.T @ centred)  # the major axis of the 2 x 2 scatter
    return round(line_angle(vecs[0, 1], vecs[1, 1]), 3)


def hough_segments(edges: np.ndarray) -> np.ndarray:
    """Probabilistic Hough segments (L x 4: x1, y1, x2, y2, full-resolution pixels) of a uint8
    edge map, found on its :data:`HOUGH_POOL` max-pooled copy."""
    h, w = edges.shape
    k = HOUGH_POOL
    pooled = cv2.resize(
        cv2.dilate(edges, np.ones((k, k), np.uint8), anchor=(0, 0)),
        (w // k, h // k),
        interpolation=cv2.INTER_NEAREST,
    )
    found = cv2.HoughLinesP(
        pooled,
        rho=1,
        theta=HOUGH_THETA,
        threshold=HOUGH_VOTES,
        minLineLength=HOUGH_MIN_LENGTH,
        maxLineGap=HOUGH_MAX_GAP,
    )
    if found is None:
        return np.zeros((0, 4), np.float64)
    return found[:, 0, :] * float(k) + (k - 1) / 2.0


def extract(
    frame: np.ndarray, reference: np.ndarray | None = None, method: Method = "adaptive"
) -> Contour:
    """Contour points, Hough lines and the dominant direction of a 320x240 RGB frame."""
    if method not in ("adaptive", "fixed"):
        raise TactileError(f"method: expected adaptive or fixed, not {method!r}")
    smoothed = cv2.GaussianBlur(intensity(frame, reference), (0, 0), SIGMA)
    grad = gradients(smoothed)
    mag = grad.magnitude
    t_texture = texture_threshold(mag)
    if method == "adaptive":
        # the cap keeps a clean (noise-free) frame, whose mean gradient is all edge, usable
        high = max(min(HIGH_FACTOR * t_texture, PEAK_CAP * float(mag.max())), 2.0)
        low = max(min(LOW_FACTOR * t_texture, high / 2), 1.0)
        t_low, t_high = (max(f * t_texture, 0.5) for f in TEXTURE_FACTORS)
    else:
        (low, high), (t_low, t_high) = FIXED_THRESHOLDS, FIXED_TEXTURE_THRESHOLDS
    maxima = non_maximum_suppression(grad, floor=min(low, t_low))
    edges = hysteresis(maxima, low, high, MIN_COMPONENT)
    texture = hysteresis(maxima, t_low, t_high, MIN_COMPONENT) & ~edges
    both = edges | texture
    contact = np.count_nonzero(maxima.value[both] >= CONTACT_GRADIENT) >= MIN_EDGE_PIXELS
    segments = hough_segments(maxima.mask(both)) if contact else np.zeros((0, 4), np.float64)
    points, texture_points = maxima.points(edges), maxima.points(texture)
    dominant = (
        dominant_direction(segments, np.concatenate([points, texture_points]), maxima.shape)
        if contact
        else None
    )
    return Contour.model_construct(
        points=points,
        texture_points=texture_points,
        segments=segments,
        dominant_angle_deg=dominant,
        T_texture=t_texture,
        thresholds=(float(low), float(high)),
        contact=contact,
        method=method,
    )


def overlay(frame: np.ndarray, contour: Contour) -> np.ndarray:
    """The paper's figure: contour points in blue, Hough lines in green (RGB uint8)."""
    out = frame.copy()
    pts = contour.points.astype(int)
    out[pts[:, 1], pts[:, 0]] = (0, 0, 255)
    for ln in contour.lines:
        cv2.line(out, (int(ln.x1), int(ln.y1)), (int(ln.x2), int(ln.y2)), (0, 255, 0), 1)
    return out
