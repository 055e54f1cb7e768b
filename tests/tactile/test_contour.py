"""Contour extraction on exact shapes, and stripe angles on a taxim render."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from skilltransfer.tactile import extract, overlay
from skilltransfer.tactile.contour import (
    Maxima,
    gradients,
    hough_segments,
    hysteresis,
    non_maximum_suppression,
    segment_angles,
)
from skilltransfer.tactile.metrics import angle_error_deg, contour_rmse, fit_circle

H, W = 240, 320


def draw(polys: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """An RGB frame with the polygons filled (anti-aliased) and their exact outline."""
    ss = 8
    mask = np.zeros((H * ss, W * ss), np.uint8)
    cv2.fillPoly(mask, [np.round((p + 0.5) * ss - 0.5).astype(np.int32) for p in polys], 255)
    cover = cv2.resize(mask, (W, H), interpolation=cv2.INTER_AREA)[..., None] / 255.0
    frame = np.array([60.0, 120.0, 90.0]) * (1 - cover) + np.array([200.0, 90.0, 160.0]) * cover
    truth = []
    for p in polys:
        for a, b in zip(p, np.roll(p, -1, axis=0), strict=True):
            t = np.linspace(0, 1, int(np.linalg.norm(b - a) * 2), endpoint=False)[:, None]
            truth.append(a + t * (b - a))
    return frame.round().astype(np.uint8), np.vstack(truth)


def regular(n: int, centre, radius: float, phase: float = 0.3) -> np.ndarray:
    t = phase + np.arange(n) * 2 * math.pi / n
    return np.column_stack([centre[0] + radius * np.cos(t), centre[1] + radius * np.sin(t)])


@pytest.mark.parametrize(
    "name,polys",
    [
        ("rect", [np.array([[70.0, 60], [250, 75], [240, 185], [60, 170]])]),
        ("pentagon", [regular(5, (160, 120), 70)]),
        ("circle", [regular(360, (150, 125), 55)]),
        ("right_angle", [np.array([[100.0, 50], [280, 50], [280, 230], [100, 230]])]),
    ],
)
def test_exact_shapes_rmse_both_ways_under_2px(name: str, polys) -> None:
    frame, truth = draw(polys)
    contour = extract(frame, method="adaptive")
    to_truth, from_truth = contour_rmse(contour.points, truth)
    assert contour.contact
    assert to_truth < 2.0 and from_truth < 2.0, (name, to_truth, from_truth)


def test_circle_fit_recovers_centre_and_radius() -> None:
    frame, _ = draw([regular(360, (150, 125), 55)])
    centre, radius = fit_circle(extract(frame).points)
    assert np.linalg.norm(centre - [150, 125]) < 1.0 and abs(radius - 55) < 1.5


def test_bundle_direction_is_sub_degree() -> None:
    theta = math.radians(23.4)
    u, n = (
        np.array([math.cos(theta), math.sin(theta)]),
        np.array([-math.sin(theta), math.cos(theta)]),
    )
    c = np.array([160.0, 120.0])
    bars = [
        np.array(
            [
                c + k * 22 * n + s * 60 * u + w * 4 * n
                for s, w in ((-1, -1), (1, -1), (1, 1), (-1, 1))
            ]
        )
        for k in (-2, -1, 0, 1, 2)
    ]
    frame, _ = draw(bars)
    contour = extract(frame)
    assert angle_error_deg(contour.dominant_angle_deg, 23.4) < 0.5
    assert contour.lines and all(0 <= ln.angle_deg < 180 for ln in contour.lines)


def test_no_contact_on_a_noise_frame_against_its_reference() -> None:
    rng = np.random.default_rng(0)
    ref = np.full((H, W, 3), 120, np.uint8) + rng.integers(0, 3, (H, W, 3), dtype=np.uint8)
    frame = np.clip(ref.astype(int) + rng.integers(-2, 3, ref.shape), 0, 255).astype(np.uint8)
    for method in ("adaptive", "fixed"):
        contour = extract(frame, ref, method)
        assert not contour.contact and contour.dominant_angle_deg is None


def test_steps_are_vectorised_building_blocks() -> None:
    img = np.zeros((20, 20), np.float32)
    img[:, 10:] = 10.0
    grad = gradients(img)
    assert grad.magnitude[5, 9] == 10.0 and grad.magnitude[5, 10] == 10.0
    assert grad.magnitude[5, 5] == 0.0 and grad.magnitude[0, 9] == 0.0  # zero on the border
    maxima = non_maximum_suppression(grad)
    assert np.all(maxima.points(np.ones(len(maxima.index), bool))[:, 0] <= 10)
    assert np.count_nonzero(maxima.mask()[5]) <= 2
    # a weak run connected to a strong pixel survives, an isolated weak pixel does not
    shape = (5, 5)
    index = np.array([10, 11, 12, 24])  # row 2, columns 0-2, and (4, 4)
    kept = hysteresis(Maxima(index, np.array([5.0, 1, 1, 1]), shape), low=1, high=5)
    assert kept.tolist() == [True, True, True, False]
    # pieces under min_pixels are dropped even with a strong pixel
    assert not hysteresis(Maxima(index, np.array([5.0, 1, 1, 1]), shape), 1, 5, 4).any()


def test_hough_segments_are_in_full_resolution_pixels() -> None:
    edges = np.zeros((H, W), np.uint8)
    cv2.line(edges, (40, 100), (280, 160), 255, 1)
    segments = hough_segments(edges)
    assert len(segments) >= 1
    longest = segments[np.argmax(np.hypot(*(segments[:, 2:] - segments[:, :2]).T))]
    xs = longest[[0, 2]]
    assert xs.min() < 50 and xs.max() > 270  # scaled back from the pooled map
    true_angle = np.rad2deg(np.arctan2(60, 240))
    assert abs(segment_angles(longest[None])[0] - true_angle) < 2.0


def test_overlay_draws_points_blue_and_lines_green() -> None:
    frame, _ = draw([np.array([[70.0, 60], [250, 75], [240, 185], [60, 170]])])
    contour = extract(frame)
    fig = overlay(frame, contour)
    x, y = contour.points[0].astype(int)
    assert tuple(fig[y, x]) in {(0, 0, 255), (0, 255, 0)}
    assert np.any(np.all(fig == (0, 255, 0), axis=2))


def test_taxim_striped_cup_angle_under_half_a_degree() -> None:
    from skilltransfer.tactile.render import background, render
    from skilltransfer.tactile.shapes import cup_contact

    rng = np.random.default_rng(3)
    ref = background(noise_std=1.0, rng=rng)
    for truth in (12.5, 71.0, 133.3):
        frame = render(
            cup_contact(truth, rng).height_map, press_depth_mm=1.0, noise_std=1.0, rng=rng
        )
        contour = extract(frame, ref)
        assert contour.contact
        assert angle_error_deg(contour.dominant_angle_deg, truth) < 0.5, truth
