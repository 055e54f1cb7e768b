"""The tactile experiment (paper Table II, regenerated) and real-frame checks.

- Synthetic: per shape, ``renders`` taxim frames with random position, rotation, press depth
  (0.5-1.5 mm), shadows on or off and image noise (sigma 0-3 of 255); RMSE in pixels from the
  extracted contour points to the true contour and back (missing edges count), adaptive vs
  fixed thresholds, always against the simulated no-contact frame.
- Stripe angle: ridged-cup contacts at random in-hand angles; error of the dominant direction.
- Real frames: the 24 GelSight Mini ball presses inside the taxim wheel (circle fitted to the
  contour points against the labelled contact circle, at 320x240), and contact vs no-contact on
  ``../shared/tactile-real`` (GelSight Mini folders), when that folder exists.
"""

from __future__ import annotations

import json
import statistics
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from rich.console import Console
from rich.progress import Progress

from skilltransfer.experiments.figures import pyplot, save
from skilltransfer.tactile import check_frame, extract, load_frame, overlay
from skilltransfer.tactile.contour import FIXED_THRESHOLDS, HIGH_FACTOR, LOW_FACTOR
from skilltransfer.tactile.metrics import angle_error_deg, contour_rmse, fit_circle
from skilltransfer.tactile.render import background, render
from skilltransfer.tactile.shapes import SHAPES, cup_contact, make_shape

METHODS = ("adaptive", "fixed")
REAL_CONTACT_SETS = {
    # folder: (no-contact reference, [no-contact frames], [contact frames])
    "gelsight-mini-gs_sdk": ("background.png", [], ["key.png", "bead.png", "seed.png"]),
    "gelsight-mini-markers-gsrobotics": (
        "mini_example_frame000.png",
        ["mini_example_frame020.png", "mini_example_frame040.png"],
        [f"mini_example_frame{k:03d}.png" for k in (100, 120, 140, 160, 180, 200)],
    ),
}


def _mean(values: list[float]) -> float | None:
    return round(statistics.fmean(values), 3) if values else None


def synthetic(renders: int, seed: int, progress: Progress) -> tuple[dict[str, Any], list]:
    rng = np.random.default_rng(seed)
    reference = background(noise_std=1.0, rng=rng)
    table: dict[str, Any] = {}
    examples = []
    task = progress.add_task("synthetic shapes", total=renders * len(SHAPES))
    for kind in SHAPES:
        acc = {m: {"to_truth": [], "from_truth": [], "missed": 0} for m in METHODS}
        for k in range(renders):
            shape = make_shape(kind, rng)
            frame = render(
                shape.height_map,
                press_depth_mm=rng.uniform(0.5, 1.5),
                shadow=bool(rng.integers(2)),
                noise_std=rng.uniform(0, 3),
                rng=rng,
            )
            for m in METHODS:
                c = extract(frame, reference, m)
                to_truth, from_truth = contour_rmse(c.points, shape.contour)
                if to_truth is None:
                    acc[m]["missed"] += 1
                    continue
                acc[m]["to_truth"].append(to_truth)
                acc[m]["from_truth"].append(from_truth)
                if k == 0 and m == "adaptive":
                    examples.append((kind, overlay(frame, c)))
            progress.advance(task)
        table[kind] = {
            m: {
                "rmse_to_truth_px": _mean(a["to_truth"]),
                "rmse_from_truth_px": _mean(a["from_truth"]),
                "missed": a["missed"],
                "renders": renders,
            }
            for m, a in acc.items()
        }
    return table, examples


def stripe_angles(renders: int, seed: int, progress: Progress) -> dict[str, Any]:
    rng = np.random.default_rng(seed + 1)
    reference = background(noise_std=1.0, rng=rng)
    errors: dict[str, list[float]] = {m: [] for m in METHODS}
    missed = dict.fromkeys(METHODS, 0)
    task = progress.add_task("striped cup angles", total=renders)
    for _ in range(renders):
        truth = rng.uniform(0, 180)
        shape = cup_contact(truth, rng)
        frame = render(
            shape.height_map,
            press_depth_mm=rng.uniform(0.6, 1.2),
            shadow=True,
            noise_std=rng.uniform(0, 2),
            rng=rng,
        )
        for m in METHODS:
            c = extract(frame, reference, m)
            if c.dominant_angle_deg is None:
                missed[m] += 1
            else:
                errors[m].append(angle_error_deg(c.dominant_angle_deg, truth))
        progress.advance(task)
    return {
        m: {
            "mean_error_deg": _mean(errors[m]),
            "median_error_deg": round(statistics.median(errors[m]), 3) if errors[m] else None,
            "max_error_deg": round(max(errors[m]), 3) if errors[m] else None,
            "missed": missed[m],
            "renders": renders,
        }
        for m in METHODS
    }


def ball_presses() -> dict[str, Any]:
    """Circle fits on the 24 real GelSight Mini ball presses shipped in the taxim wheel."""
    import taxim

    data = np.load(taxim.CALIB_GELSIGHT_MINI / "dataPack.npz")
    reference, _ = check_frame(cv2.cvtColor(data["f0"], cv2.COLOR_BGR2RGB))
    scale = reference.shape[1] / data["f0"].shape[1]
    out: dict[str, Any] = {}
    for m in METHODS:
        centre_err, radius_err, missed = [], [], 0
        for i in range(len(data["imgs"])):
            frame, _ = check_frame(cv2.cvtColor(data["imgs"][i], cv2.COLOR_BGR2RGB))
            fit = fit_circle(extract(frame, reference, m).points)
            if fit is None:
                missed += 1
                continue
            centre, radius = fit
            centre_err.append(float(np.linalg.norm(centre - data["touch_center"][i] * scale)))
            radius_err.append(abs(radius - float(data["touch_radius"][i]) * scale))
        out[m] = {
            "frames": len(data["imgs"]),
            "missed": missed,
            "median_centre_error_px": round(statistics.median(centre_err), 2),
            "median_radius_error_px": round(statistics.median(radius_err), 2),
        }
    return out


def real_contact(folder: Path) -> dict[str, Any] | str:
    """Contact detection on the real GelSight Mini frames in ``folder`` (the shared data)."""
    if not folder.is_dir():
        return f"missing: {folder} (real frames not evaluated)"
    out: dict[str, Any] = {}
    for name, (ref_name, free, touching) in REAL_CONTACT_SETS.items():
        sub = folder / name
        if not sub.is_dir():
            out[name] = f"missing: {sub}"
            continue
        reference, _ = load_frame(sub / ref_name)
        per = {}
        for m in METHODS:
            right = 0
            for files, truth in ((free, False), (touching, True)):
                for f in files:
                    frame, _ = load_frame(sub / f)
                    right += extract(frame, reference, m).contact == truth
            per[m] = {"correct": right, "frames": len(free) + len(touching)}
        out[name] = per
    return out


def run_tactile(
    renders: int = 20, seed: int = 0, real_dir: Path | None = None
) -> tuple[dict[str, Any], list]:
    with Progress(console=Console(stderr=True)) as progress:
        table, examples = synthetic(renders, seed, progress)
        angles = stripe_angles(renders, seed, progress)
    result = {
        "settings": {
            "renders_per_shape": renders,
            "seed": seed,
            "adaptive_thresholds": f"({LOW_FACTOR} T_texture, {HIGH_FACTOR} T_texture)",
            "fixed_thresholds": list(FIXED_THRESHOLDS),
        },
        "table_ii_rmse": table,
        "stripe_angle": angles,
        "ball_presses": ball_presses(),
        "real_contact": real_contact(real_dir) if real_dir else "not asked",
    }
    return result, examples


def write_tactile(result: dict[str, Any], examples: list, out_dir: Path) -> tuple[Path, Path]:
    """``tactile.json`` and ``tactile.png`` (RMSE bars and example overlays)."""
    plt = pyplot()

    out_dir.mkdir(parents=True, exist_ok=True)
    js = out_dir / "tactile.json"
    js.write_text(json.dumps(result, indent=2))
    table = result["table_ii_rmse"]
    kinds = list(table)
    fig = plt.figure(figsize=(12, 7))
    ax = fig.add_subplot(2, 1, 1)
    x = np.arange(len(kinds))
    for k, m in enumerate(METHODS):
        for j, key in enumerate(("rmse_to_truth_px", "rmse_from_truth_px")):
            vals = [table[s][m][key] or 0.0 for s in kinds]
            ax.bar(
                x + (2 * k + j - 1.5) * 0.2,
                vals,
                0.2,
                label=f"{m}: {'extracted->true' if j == 0 else 'true->extracted'}",
            )
    ax.set_xticks(x, kinds)
    ax.set_ylabel("RMSE, px")
    ax.legend(fontsize=8)
    ax.set_title("Tactile contour RMSE (taxim GelSight Mini renders)")
    for i, (kind, img) in enumerate(examples[:8]):
        sub = fig.add_subplot(2, 8, 9 + i)
        sub.imshow(img)
        sub.set_title(kind, fontsize=7)
        sub.axis("off")
    png = save(fig, out_dir / "tactile.png", dpi=110)
    return js, png
