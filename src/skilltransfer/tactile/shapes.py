"""Synthetic contact shapes with exact ground-truth contours, as height maps for taxim.

Every shape is a set of polygons in pixel coordinates of the 320 x 240 view (x right, y down).
The pressed object is flat inside the polygons (height 0 mm) and :data:`CLEARANCE_MM` away
outside; taxim presses it ``press_depth_mm`` into the gel. The ground-truth contour is the
polygon outline sampled every 0.5 px, kept where it lies inside the view.

Kinds (the paper's Table II): ``rect`` (a straight edge), ``acute`` and ``right`` (angles),
``circle``, ``pentagon`` and ``bundle`` (parallel bars), each ``general`` (near the centre) or
``edge`` (cut by the border of the view). ``cup`` is the side of a cylinder with ridges
parallel to its axis (a vertically striped cup held in the gripper), for the angle experiment.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from skilltransfer.tactile.image import HEIGHT, WIDTH

CLEARANCE_MM = 2.0
MM_PER_PX = 0.0295 * 640 / WIDTH
"""GelSight Mini: 0.0295 mm per pixel at 640 px wide (taxim calibration), so 0.059 at 320."""
SHAPES = (
    "rect",
    "acute",
    "right",
    "circle",
    "pentagon_general",
    "pentagon_edge",
    "bundle_general",
    "bundle_edge",
)
SUPERSAMPLE = 4


@dataclass
class Shape:
    kind: str
    height_map: np.ndarray
    """H x W, mm: 0 on the object's face, CLEARANCE_MM where it does not touch."""
    contour: np.ndarray
    """M x 2 ground-truth contour points (x, y), pixels, inside the view."""
    angle_deg: float | None = None
    """The true line direction in [0, 180), where the shape has one (rect, bundle, cup)."""


def _rot(theta: float) -> np.ndarray:
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s], [s, c]])


def _outline(polys: list[np.ndarray], step: float = 0.5) -> np.ndarray:
    pts = []
    for poly in polys:
        for a, b in zip(poly, np.roll(poly, -1, axis=0), strict=True):
            n = max(int(np.linalg.norm(b - a) / step), 1)
            t = np.linspace(0, 1, n, endpoint=False)[:, None]
            pts.append(a + t * (b - a))
    out = np.vstack(pts)
    inside = (
        (out[:, 0] >= 0) & (out[:, 0] <= WIDTH - 1) & (out[:, 1] >= 0) & (out[:, 1] <= HEIGHT - 1)
    )
    return out[inside]


def _height_map(polys: list[np.ndarray]) -> np.ndarray:
    mask = np.zeros((HEIGHT * SUPERSAMPLE, WIDTH * SUPERSAMPLE), np.uint8)
    scaled = [np.round((p + 0.5) * SUPERSAMPLE - 0.5).astype(np.int32) for p in polys]
    cv2.fillPoly(mask, scaled, 255)
    cover = cv2.resize(mask, (WIDTH, HEIGHT), interpolation=cv2.INTER_AREA) / 255.0
    return ((1.0 - cover) * CLEARANCE_MM).astype(np.float32)


def _big_poly(points: list[tuple[float, float]]) -> np.ndarray:
    return np.array(points, float)


def make_shape(kind: str, rng: np.random.Generator) -> Shape:
    """A random instance of ``kind`` (position, rotation, size drawn from ``rng``)."""
    c = np.array([WIDTH / 2, HEIGHT / 2]) + rng.uniform(-30, 30, 2)
    theta = rng.uniform(0, math.pi)
    far = 1000.0
    angle = None
    if kind == "rect":  # a half plane: one straight edge through c
        r = _rot(theta)
        poly = [c + r @ p for p in ((-far, 0), (far, 0), (far, far), (-far, far))]
        polys = [_big_poly(poly)]
        angle = math.degrees(theta) % 180
        contour = _outline(polys)
        contour = contour[np.abs((contour - c) @ (r @ np.array([0.0, 1.0]))) < 1e-6]
    elif kind in ("acute", "right"):
        opening = math.radians(rng.uniform(30, 60)) if kind == "acute" else math.pi / 2
        d1 = np.array([math.cos(theta), math.sin(theta)])
        d2 = np.array([math.cos(theta + opening), math.sin(theta + opening)])
        polys = [_big_poly([tuple(c), tuple(c + far * d1), tuple(c + far * d2)])]
        contour = _outline(polys)
        far_edge = np.abs(np.cross(contour - (c + far * d1), d2 - d1)) < 1e-3 * far
        contour = contour[~far_edge]
    elif kind == "circle":
        radius = rng.uniform(35, 70)
        t = np.linspace(0, 2 * math.pi, 360, endpoint=False)
        polys = [np.column_stack([c[0] + radius * np.cos(t), c[1] + radius * np.sin(t)])]
        contour = _outline(polys)
    elif kind.startswith("pentagon"):
        radius = rng.uniform(50, 75)
        if kind.endswith("edge"):
            c = np.array([rng.choice([20.0, WIDTH - 20.0]), HEIGHT / 2 + rng.uniform(-40, 40)])
        t = theta + np.arange(5) * 2 * math.pi / 5
        polys = [np.column_stack([c[0] + radius * np.cos(t), c[1] + radius * np.sin(t)])]
        contour = _outline(polys)
    elif kind.startswith("bundle"):
        if kind.endswith("edge"):
            c = np.array([rng.choice([30.0, WIDTH - 30.0]), HEIGHT / 2 + rng.uniform(-40, 40)])
        r = _rot(theta)
        n, width, pitch, length = 4, rng.uniform(6, 9), rng.uniform(18, 24), rng.uniform(90, 130)
        polys = []
        for k in range(n):
            off = (k - (n - 1) / 2) * pitch
            corners = [
                (-length / 2, off - width / 2),
                (length / 2, off - width / 2),
                (length / 2, off + width / 2),
                (-length / 2, off + width / 2),
            ]
            polys.append(np.array([c + r @ np.array(p) for p in corners]))
        angle = math.degrees(theta) % 180
        contour = _outline(polys)
    else:
        raise ValueError(f"unknown shape {kind!r}; known: {', '.join((*SHAPES, 'cup'))}")
    return Shape(kind, _height_map(polys), contour, angle)


def cup_contact(
    angle_deg: float,
    rng: np.random.Generator | None = None,
    radius_mm: float = 30.0,
    pitch_mm: float = 1.6,
    ridge_mm: float = 0.12,
) -> Shape:
    """The side of a ridged cup pressed on the pad, its axis at ``angle_deg`` in the image."""
    rng = rng or np.random.default_rng(0)
    c = np.array([WIDTH / 2, HEIGHT / 2]) + rng.uniform(-10, 10, 2)
    th = math.radians(angle_deg)
    normal = np.array([-math.sin(th), math.cos(th)])
    ys, xs = np.mgrid[0:HEIGHT, 0:WIDTH]
    s_mm = ((np.stack([xs, ys], axis=-1) - c) @ normal) * MM_PER_PX
    s_mm = np.clip(s_mm, -radius_mm * 0.99, radius_mm * 0.99)
    phase = rng.uniform(0, 2 * math.pi)
    surface = radius_mm - np.sqrt(radius_mm**2 - s_mm**2)
    ridges = ridge_mm * (0.5 + 0.5 * np.cos(2 * math.pi * s_mm / pitch_mm + phase))
    return Shape("cup", (surface - ridges).astype(np.float32), np.empty((0, 2)), angle_deg % 180)
