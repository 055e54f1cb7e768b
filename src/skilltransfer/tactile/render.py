"""GelSight Mini frames from height maps with taxim (JAX backend on the CPU)."""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from skilltransfer.tactile.image import HEIGHT, WIDTH


@lru_cache(maxsize=1)
def simulator():
    """The taxim simulator with the GelSight Mini calibration shipped in its wheel."""
    import taxim

    return taxim.Taxim(calib_folder=taxim.CALIB_GELSIGHT_MINI, backend="jax")


def render(
    height_map: np.ndarray,
    press_depth_mm: float = 1.0,
    shadow: bool = True,
    noise_std: float = 0.0,
    rng: np.random.Generator | None = None,
) -> np.ndarray:
    """RGB uint8 320x240 frame of a height map (mm, see :mod:`taxim`) pressed into the gel."""
    img = simulator().render(
        np.asarray(height_map, np.float32), with_shadow=shadow, press_depth=float(press_depth_mm)
    )
    return _to_uint8(np.asarray(img), noise_std, rng)


def background(noise_std: float = 0.0, rng: np.random.Generator | None = None) -> np.ndarray:
    """The no-contact frame of the simulated sensor."""
    flat = np.full((HEIGHT, WIDTH), 10.0, np.float32)
    img = simulator().render(flat, with_shadow=False, press_depth=None)
    return _to_uint8(np.asarray(img), noise_std, rng)


def _to_uint8(img: np.ndarray, noise_std: float, rng: np.random.Generator | None) -> np.ndarray:
    out = np.clip(img, 0.0, 1.0) * 255.0
    if noise_std > 0:
        out = out + (rng or np.random.default_rng()).normal(0.0, noise_std, out.shape)
    return np.clip(out, 0, 255).round().astype(np.uint8)
