"""The game's value solved independently with ``hj-reachability`` (the optional extra
``rgfacl[hj]``), to cross-check :func:`rgfacl.game_value` (``docs/optimal.md``, Error).

``hj-reachability`` solves Hamilton-Jacobi-Isaacs equations by finite differences (ENO/WENO
upwinding, Lax-Friedrichs dissipation, TVD Runge-Kutta) on a uniform Cartesian grid, in JAX.
Its ``Air3d`` system is this game's relative dynamics: the state ``(x, y, psi)`` is one car's
position in the other's frame and their heading difference. Here the frame car is the pursuer
(Air3d's "evader" and its *control*, which minimises) and the other car is the evader (Air3d's
"pursuer" and its *disturbance*, which maximises), so the state is exactly the one
``pe_value`` uses: the evader ``x`` ahead of and ``y`` to the left of the pursuer,
``psi = theta_e - theta_p``. Each car's turn rate is bounded by ``V tan(u_max) / L``.

The capture time is computed as a time-to-reach: the backward reachable tube of the capture
disc (``hamiltonian_postprocessor=backwards_reachable_tube``, target function
``sqrt(x^2 + y^2) - d_c``) is grown in steps of ``output_step``; a node's time is the first
time its value is at or below zero, linearly interpolated between the two steps that bracket
the crossing. This is the continuous-time game: the steering changes at any instant and capture
happens the moment ``d = d_c``. rgfacl's grids solve the sampled game (steering held for ``T``,
capture tested after each sample, the capture time counted as ``(steps + 1) T`` by default), so
rgfacl's values are expected to be higher by roughly ``T`` to ``1.5 T``.

**The box edge.** The grid is a box ``|x|, |y| <= half_width`` in the pursuer's frame. The
frame turns with the pursuer, so states near the box edge move at up to ``omega_p * r`` (over
25 m/s at 7 m) and the edge's extrapolated values are carried inwards: values near the edge
are wrong. Compare only well inside it: ``docs/optimal.md`` measures how far in (two boxes,
one grid step, compared state by state).

Only this module needs ``jax`` and ``hj_reachability``; they are imported when a solve starts,
and their absence is an ``ImportError`` saying how to install the extra. Importing
``rgfacl.hj`` itself needs neither.
"""

from __future__ import annotations

import json
import math
import time as _time
from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np

from rgfacl._core import GameConfig, game_value

__all__ = [
    "BANDS",
    "TimeToCapture",
    "band_table",
    "compare",
    "game_constants",
    "rgfacl_values",
    "sample_states",
    "solve",
]

BANDS: tuple[tuple[float, float], ...] = ((0.5, 1.0), (1.0, 2.0), (2.0, 3.0), (3.0, 5.0))
"""The distance bands (m) of the comparison tables in ``docs/optimal.md``."""

_INSTALL = (
    "rgfacl.hj needs hj-reachability and jax, the optional extra rgfacl[hj]: "
    "pip install 'rgfacl[hj]' (or pip install $(python3 scripts/extras.py hj) from a checkout, "
    "as scripts/python_tests.sh does in .venv-hj)"
)


def _modules() -> tuple[Any, Any]:
    """``(jax.numpy, hj_reachability)``, or an ``ImportError`` saying how to install them."""
    try:
        import hj_reachability as hj
        import jax.numpy as jnp
    except ImportError as e:
        raise ImportError(f"{_INSTALL} ({e})") from e
    return jnp, hj


def game_constants(config: GameConfig | None = None) -> dict[str, float]:
    """The constants the continuous game needs, from a :class:`rgfacl.GameConfig` (default the
    paper's): ``pursuer_speed``, ``evader_speed`` (m/s), ``pursuer_turn_rate``,
    ``evader_turn_rate`` (rad/s, ``V tan(u_max) / L``), ``capture_radius`` (m) and ``dt``
    (s, the sampled game's step, used only to describe the expected offset)."""
    if config is not None and not isinstance(config, GameConfig):
        raise ValueError(f"config must be an rgfacl.GameConfig or None, found {type(config).__name__}")
    cfg = json.loads((config or GameConfig()).to_json())
    p, e = cfg["pursuer"], cfg["evader"]
    return {
        "pursuer_speed": float(p["speed"]),
        "evader_speed": float(e["speed"]),
        "pursuer_turn_rate": float(p["speed"]) * math.tan(float(p["max_steer"])) / float(p["wheelbase"]),
        "evader_turn_rate": float(e["speed"]) * math.tan(float(e["max_steer"])) / float(e["wheelbase"]),
        "capture_radius": float(cfg["capture_radius"]),
        "dt": float(cfg["dt"]),
    }


@dataclass
class TimeToCapture:
    """A solved capture-time grid (:func:`solve`): ``times[i, j, k]`` (s) at
    ``(x[i], y[j], psi[k])``, ``math.inf`` where the tube had not reached the node by
    ``horizon``. ``settings`` records what was solved, ``wall`` the solve's wall time (s) and
    ``steps`` the number of ``hj_reachability.step`` calls."""

    x: np.ndarray
    y: np.ndarray
    psi: np.ndarray
    times: np.ndarray
    horizon: float
    settings: dict[str, Any] = field(default_factory=dict)
    wall: float = 0.0
    steps: int = 0

    @property
    def spacing(self) -> float:
        """The grid step in x and y (m)."""
        return float(self.x[1] - self.x[0])

    def at(self, x: Any, y: Any, psi: Any) -> np.ndarray:
        """Capture times (s) at relative states, by trilinear interpolation (periodic in
        ``psi``): ``math.inf`` where a surrounding node is beyond the horizon, ``nan`` outside
        the box. Arguments broadcast like numpy arrays."""
        xs, ys, ps = np.broadcast_arrays(
            np.asarray(x, dtype=float), np.asarray(y, dtype=float), np.asarray(psi, dtype=float)
        )
        h, n_psi = self.spacing, len(self.psi)
        dpsi = 2 * math.pi / n_psi
        fx = (xs - self.x[0]) / h
        fy = (ys - self.y[0]) / h
        fp = np.mod(ps - self.psi[0], 2 * math.pi) / dpsi
        inside = (fx >= 0) & (fx <= len(self.x) - 1) & (fy >= 0) & (fy <= len(self.y) - 1)
        fx = np.clip(fx, 0, len(self.x) - 1)
        fy = np.clip(fy, 0, len(self.y) - 1)
        i0 = np.minimum(np.floor(fx).astype(int), len(self.x) - 2)
        j0 = np.minimum(np.floor(fy).astype(int), len(self.y) - 2)
        k0 = np.floor(fp).astype(int) % n_psi
        wx, wy, wp = fx - i0, fy - j0, fp - np.floor(fp)
        out = np.zeros(xs.shape)
        infinite = np.zeros(xs.shape, dtype=bool)
        for di, ax in ((0, 1 - wx), (1, wx)):
            for dj, ay in ((0, 1 - wy), (1, wy)):
                for dk, ap in ((0, 1 - wp), (1, wp)):
                    v = self.times[i0 + di, j0 + dj, (k0 + dk) % n_psi]
                    infinite |= ~np.isfinite(v)
                    out += ax * ay * ap * np.where(np.isfinite(v), v, 0.0)
        out[infinite] = math.inf
        out[~inside] = math.nan
        return out


def solve(
    config: GameConfig | None = None,
    *,
    half_width: float,
    spacing: float,
    n_psi: int,
    horizon: float,
    output_step: float = 0.02,
    accuracy: str = "very_high",
    pursuer_minimises: bool = True,
) -> TimeToCapture:
    """The capture time of the continuous game on the box ``|x|, |y| <= half_width`` (m) of
    the pursuer's frame, grid step ``spacing`` (m) in x and y, ``n_psi`` headings, up to
    ``horizon`` (s), the tube's value read every ``output_step`` (s). ``accuracy`` is
    ``hj_reachability.SolverSettings.with_accuracy``'s (``"low"``, ``"medium"``, ``"high"``,
    ``"very_high"``). ``pursuer_minimises=False`` inverts the roles (the pursuer maximises,
    the evader minimises): a wrong game, for tests that must fail.

    ``ValueError`` on bad arguments (``2 half_width / spacing`` must be a whole number, within
    1e-6); ``ImportError`` without the extra ``rgfacl[hj]``."""
    for name, v in (("half_width", half_width), ("spacing", spacing), ("horizon", horizon),
                    ("output_step", output_step)):
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be a finite number > 0, found {v!r}")
    cells = 2 * half_width / spacing
    if abs(cells - round(cells)) > 1e-6 or round(cells) < 4:
        raise ValueError(
            f"2 * half_width / spacing must be a whole number >= 4, found {2 * half_width} / {spacing} = {cells:.6g}"
        )
    if not (isinstance(n_psi, int) and 8 <= n_psi <= 1024):
        raise ValueError(f"n_psi must be an integer in [8, 1024], found {n_psi!r}")
    if accuracy not in ("low", "medium", "high", "very_high"):
        raise ValueError(f"accuracy must be low, medium, high or very_high, found {accuracy!r}")
    c = game_constants(config)
    if half_width <= c["capture_radius"] + 2 * spacing:
        raise ValueError(f"half_width must exceed the capture radius by two grid steps, found {half_width}")
    jnp, hj = _modules()

    n = int(round(cells)) + 1
    grid = hj.Grid.from_lattice_parameters_and_boundary_conditions(
        hj.sets.Box(np.array([-half_width, -half_width, -math.pi]), np.array([half_width, half_width, math.pi])),
        (n, n, n_psi),
        periodic_dims=2,
    )
    # Air3d's "evader" is the frame car and its control; here that is the pursuer, which
    # minimises the time to reach the capture disc. Its "pursuer" (the disturbance) is our evader.
    dynamics = hj.systems.Air3d(
        evader_speed=c["pursuer_speed"],
        pursuer_speed=c["evader_speed"],
        evader_max_turn_rate=c["pursuer_turn_rate"],
        pursuer_max_turn_rate=c["evader_turn_rate"],
        control_mode="min" if pursuer_minimises else "max",
        disturbance_mode="max" if pursuer_minimises else "min",
    )
    settings = hj.SolverSettings.with_accuracy(
        accuracy, hamiltonian_postprocessor=hj.solver.backwards_reachable_tube
    )
    target = jnp.linalg.norm(grid.states[..., :2], axis=-1) - c["capture_radius"]

    start = _time.perf_counter()
    values = target
    before = np.asarray(target, dtype=np.float64)
    times = np.where(before <= 0, 0.0, math.inf)
    k_max = int(math.ceil(horizon / output_step - 1e-9))
    for k in range(1, k_max + 1):
        values = hj.step(settings, dynamics, grid, -(k - 1) * output_step, values, -k * output_step,
                         progress_bar=False)
        now = np.asarray(values, dtype=np.float64)
        new = ~np.isfinite(times) & (now <= 0)
        if new.any():
            frac = np.clip(before[new] / np.maximum(before[new] - now[new], 1e-30), 0.0, 1.0)
            times[new] = (k - 1 + frac) * output_step
        before = now
    wall = _time.perf_counter() - start
    return TimeToCapture(
        x=np.asarray(grid.coordinate_vectors[0], dtype=np.float64),
        y=np.asarray(grid.coordinate_vectors[1], dtype=np.float64),
        psi=np.asarray(grid.coordinate_vectors[2], dtype=np.float64),
        times=times,
        horizon=k_max * output_step,
        settings={"half_width": half_width, "spacing": spacing, "n_psi": n_psi, "output_step": output_step,
                  "accuracy": accuracy, "pursuer_minimises": pursuer_minimises, **c},
        wall=wall,
        steps=k_max,
    )


def sample_states(
    bands: Sequence[tuple[float, float]] = BANDS, per_band: int = 200, seed: int = 1
) -> dict[str, np.ndarray]:
    """Relative states spread uniformly (by area) over each distance band ``(lo, hi)`` (m),
    bearings and heading differences uniform: ``{"x", "y", "psi", "r", "band"}`` (``band``
    the band's index)."""
    if per_band < 1:
        raise ValueError(f"per_band must be >= 1, found {per_band}")
    for lo, hi in bands:
        if not (0 <= lo < hi):
            raise ValueError(f"a band must be (lo, hi) with 0 <= lo < hi, found {(lo, hi)}")
    rng = np.random.default_rng(seed)
    rs, bs = [], []
    for i, (lo, hi) in enumerate(bands):
        rs.append(np.sqrt(rng.uniform(lo * lo, hi * hi, per_band)))
        bs.append(np.full(per_band, i))
    r = np.concatenate(rs)
    bearing = rng.uniform(-math.pi, math.pi, len(r))
    psi = rng.uniform(-math.pi, math.pi, len(r))
    return {"x": r * np.cos(bearing), "y": r * np.sin(bearing), "psi": psi, "r": r, "band": np.concatenate(bs)}


def rgfacl_values(
    x: Any, y: Any, psi: Any, *, level: int | str = 0, config: GameConfig | None = None,
    cache_dir: str | None = None,
) -> np.ndarray:
    """:func:`rgfacl.game_value` (the upper value) of the pursuer at the origin heading 0 and
    the evader at each relative state ``(x, y, psi)``: ``math.inf`` where it escapes."""
    out = np.empty(np.shape(x))
    for idx, (a, b, c) in enumerate(zip(np.ravel(x), np.ravel(y), np.ravel(psi))):
        out.flat[idx] = game_value((0.0, 0.0, 0.0), (float(a), float(b), float(c)), level=level,
                                   config=config, cache_dir=cache_dir, quiet=True)
    return out


def compare(hj_times: np.ndarray, ours: np.ndarray) -> dict[str, float]:
    """Agreement of two arrays of capture times over the states where ``ours`` is finite:
    ``n``, ``hj_beyond`` (states where ``hj_times`` is not finite: beyond its horizon, or
    outside its box), and over the rest ``mean_abs``, ``max_abs``, ``p90_abs``, ``mean_signed``
    and ``median_signed`` (ours - hj) (s)."""
    hj_times, ours = np.asarray(hj_times, dtype=float), np.asarray(ours, dtype=float)
    if hj_times.shape != ours.shape:
        raise ValueError(f"the arrays must have one shape, found {hj_times.shape} and {ours.shape}")
    keep = np.isfinite(ours)
    both = keep & np.isfinite(hj_times)
    d = ours[both] - hj_times[both]
    if d.size == 0:
        stats = {k: math.nan for k in ("mean_abs", "max_abs", "p90_abs", "mean_signed", "median_signed")}
    else:
        stats = {"mean_abs": float(np.mean(np.abs(d))), "max_abs": float(np.max(np.abs(d))),
                 "p90_abs": float(np.quantile(np.abs(d), 0.9)), "mean_signed": float(np.mean(d)),
                 "median_signed": float(np.median(d))}
    return {"n": float(keep.sum()), "hj_beyond": float((keep & ~np.isfinite(hj_times)).sum()), **stats}


def band_table(
    states: dict[str, np.ndarray], hj_times: np.ndarray, ours: np.ndarray,
    bands: Sequence[tuple[float, float]] = BANDS,
) -> list[dict[str, float]]:
    """:func:`compare` per distance band of ``states`` (from :func:`sample_states`): one dict
    per band, with its ``lo`` and ``hi`` (m)."""
    rows = []
    for i, (lo, hi) in enumerate(bands):
        sel = states["band"] == i
        rows.append({"lo": lo, "hi": hi, **compare(hj_times[sel], ours[sel])})
    return rows
