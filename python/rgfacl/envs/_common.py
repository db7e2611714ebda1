"""What the Gymnasium and PettingZoo environments share besides Rust's ``GameEnv`` (which owns the
start sampler, the truncation and the checks): spaces, options, drawing."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rgfacl import _core

RENDER_FPS = 20  # one frame per sample at the paper's T = 0.05 s
RENDER_MODES = ("rgb_array",)


def check_render_mode(render_mode: str | None) -> str | None:
    """``render_mode``, checked: ``None`` or ``"rgb_array"``; ``"human"`` is refused with the
    reason (a window needs pygame, which this package does not use)."""
    if render_mode is None or render_mode in RENDER_MODES:
        return render_mode
    if render_mode == "human":
        raise ValueError(
            "render_mode='human' is not supported: a window would need pygame, which rgfacl does "
            "not depend on; use render_mode='rgb_array' and show the frames yourself "
            "(e.g. with matplotlib's imshow)"
        )
    raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")


def steering(action: Any, name: str = "action") -> float:
    """One steering angle (rad) from an action: a number, or an array holding exactly one
    number (shape ``()``, ``(1,)``, ...); anything else is a ``ValueError`` naming ``name``."""
    try:
        a = np.asarray(action, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise ValueError(f"{name} must be one steering angle (rad), got {action!r}") from e
    if a.size != 1:
        raise ValueError(
            f"{name} must hold exactly one steering angle (rad), got shape {a.shape}"
        )
    # Finiteness is checked by Game.step, which names u_p / u_e.
    return float(a.reshape(-1)[0])


def observation_bounds(cfg: _core.GameConfig) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Bounds of (delta, delta_dot): delta in (-pi, pi], delta_dot = wrap(diff) / T."""
    high = np.array([math.pi, math.pi / cfg.dt], dtype=np.float64)
    return -high, high


def check_start_options(
    start_range: float, min_start_distance: float
) -> tuple[float, float]:
    """The random-start settings, checked by the one Rust check (the vector environment's):
    ``start_range`` a finite number > 0, ``min_start_distance`` >= 0 and below it."""
    try:
        r, m = float(start_range), float(min_start_distance)
    except (TypeError, ValueError):
        raise ValueError(
            f"start_range and min_start_distance must be numbers, got {start_range!r} and "
            f"{min_start_distance!r}"
        ) from None
    return _core.check_start_square(r, m)


def evader_start_option(options: dict[str, Any] | None) -> tuple[float, float] | None:
    if not options or options.get("evader_start") is None:
        return None
    start = options["evader_start"]
    try:
        x, y = (float(v) for v in start)
    except (TypeError, ValueError):
        raise ValueError(f'options["evader_start"] must be two numbers (x, y), got {start!r}') from None
    return x, y


# -- drawing ---------------------------------------------------------------------------------

PURSUER_RGB = (214, 39, 40)
EVADER_RGB = (31, 119, 180)
GRID_RGB = (225, 225, 225)
AXIS_RGB = (170, 170, 170)


def render_frame(
    trail_p: list[tuple[float, float]],
    trail_e: list[tuple[float, float]],
    pursuer: tuple[float, float, float],
    evader: tuple[float, float, float],
    capture_radius: float,
    size: int = 400,
    view: tuple[float, float, float] | None = None,
) -> NDArray[np.uint8]:
    """The arena as an RGB image ``(size, size, 3)``: both trails, both cars (discs with a
    heading tick), the capture radius around the pursuer, a 1 m grid when it is not too dense.
    The view fits both trails with a margin, equal scale on both axes; ``view = (x, y, half)``
    fixes it instead (centre and half-width in m, as :func:`fit_view` gives)."""
    if view is None:
        pts = np.array(trail_p + trail_e + [pursuer[:2], evader[:2]], dtype=np.float64)
        view = fit_view(pts)
    centre = np.array(view[:2], dtype=np.float64)
    half = float(view[2])
    scale = size / (2 * half)  # pixels per metre

    def to_px(xy: NDArray[np.float64]) -> NDArray[np.float64]:
        col = (xy[..., 0] - centre[0] + half) * scale
        row = (centre[1] + half - xy[..., 1]) * scale
        return np.stack([row, col], axis=-1)

    img = np.full((size, size, 3), 255, dtype=np.uint8)
    grid_step = 1.0 if scale >= 8 else 10.0 ** math.ceil(math.log10(8 / scale))
    for axis in range(2):
        first = math.ceil((centre[axis] - half) / grid_step)
        last = math.floor((centre[axis] + half) / grid_step)
        for k in range(first, last + 1):
            v = k * grid_step
            colour = AXIS_RGB if k == 0 else GRID_RGB
            if axis == 0:
                c = int(round((v - centre[0] + half) * scale))
                if 0 <= c < size:
                    img[:, c] = colour
            else:
                r = int(round((centre[1] + half - v) * scale))
                if 0 <= r < size:
                    img[r, :] = colour
    for trail, rgb in ((trail_p, PURSUER_RGB), (trail_e, EVADER_RGB)):
        if len(trail) >= 2:
            _polyline(img, to_px(np.array(trail, dtype=np.float64)), rgb)
    rc = max(capture_radius * scale, 1.0)
    _ring(img, to_px(np.array(pursuer[:2])), rc, PURSUER_RGB)
    for (x, y, th), rgb in ((pursuer, PURSUER_RGB), (evader, EVADER_RGB)):
        centre_px = to_px(np.array([x, y]))
        tip = to_px(np.array([x + math.cos(th) * 12 / scale, y + math.sin(th) * 12 / scale]))
        _polyline(img, np.stack([centre_px, tip]), rgb, radius=1.5)
        _disc(img, centre_px, 5.0, rgb)
    return img


def fit_view(points: NDArray[np.float64]) -> tuple[float, float, float]:
    """The view ``(x, y, half)`` of :func:`render_frame` that fits ``points`` (shape ``(n, 2)``,
    m) with a margin: their bounding box's centre and 1.15 x its larger half-side, at least 2 m."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre = (lo + hi) / 2
    return float(centre[0]), float(centre[1]), max(float((hi - lo).max()) / 2 * 1.15, 2.0)


def _disc(img: NDArray[np.uint8], rc: NDArray[np.float64], radius: float, rgb: tuple[int, int, int]) -> None:
    h, w, _ = img.shape
    r0, r1 = max(int(rc[0] - radius), 0), min(int(rc[0] + radius) + 2, h)
    c0, c1 = max(int(rc[1] - radius), 0), min(int(rc[1] + radius) + 2, w)
    if r0 >= r1 or c0 >= c1:
        return
    rr, cc = np.mgrid[r0:r1, c0:c1]
    mask = (rr - rc[0]) ** 2 + (cc - rc[1]) ** 2 <= radius**2
    img[r0:r1, c0:c1][mask] = rgb


def _ring(img: NDArray[np.uint8], rc: NDArray[np.float64], radius: float, rgb: tuple[int, int, int]) -> None:
    n = max(int(2 * math.pi * radius), 8)
    a = np.linspace(0, 2 * math.pi, n, endpoint=False)
    pts = np.stack([rc[0] + radius * np.sin(a), rc[1] + radius * np.cos(a)], axis=-1)
    _stamp(img, pts, rgb)


def _polyline(
    img: NDArray[np.uint8], pts: NDArray[np.float64], rgb: tuple[int, int, int], radius: float = 1.0
) -> None:
    seg = np.diff(pts, axis=0)
    lengths = np.hypot(seg[:, 0], seg[:, 1])
    n = np.maximum(np.ceil(lengths * 2).astype(int), 1)
    idx = np.repeat(np.arange(len(seg)), n)
    frac = (np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n)) / np.repeat(n, n)
    samples = pts[idx] + seg[idx] * frac[:, None]
    samples = np.concatenate([samples, pts[-1:]])
    for dr in np.arange(-radius, radius + 1e-9):
        for dc in np.arange(-radius, radius + 1e-9):
            if dr * dr + dc * dc <= radius * radius + 1e-9:
                _stamp(img, samples + (dr, dc), rgb)


def _stamp(img: NDArray[np.uint8], pts: NDArray[np.float64], rgb: tuple[int, int, int]) -> None:
    h, w, _ = img.shape
    p = np.rint(pts).astype(np.int64)
    keep = (p[:, 0] >= 0) & (p[:, 0] < h) & (p[:, 1] >= 0) & (p[:, 1] < w)
    p = p[keep]
    img[p[:, 0], p[:, 1]] = rgb
