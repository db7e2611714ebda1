"""rgfacl.hj: the game's capture time solved by hj-reachability (an independent finite-difference
HJI solver on a Cartesian grid) agrees with rgfacl.game_value's semi-Lagrangian polar grid
inside the box, and the same comparison fails when the roles or the speeds are wrong.

The solves run in the separate environment .venv-hj (jax; scripts/python_tests.sh); they are
skipped where hj_reachability is not importable, unless RGFACL_REQUIRE_HJ=1. The argument checks
and the ImportError without the extra run in the main environment too."""

from __future__ import annotations

import importlib.util
import os

import numpy as np
import pytest

import rgfacl
from rgfacl import hj

HAVE_HJ = importlib.util.find_spec("hj_reachability") is not None
needs_hj = pytest.mark.skipif(
    not HAVE_HJ and os.environ.get("RGFACL_REQUIRE_HJ") != "1",
    reason="hj-reachability is not installed (the extra rgfacl[hj]; see scripts/python_tests.sh)",
)

# The CI-sized comparison: the 3 m test grid of rgfacl (level "ci") against a coarse hj box.
# States within 2 m only: the box's edge (4 m) is 2 m away (docs/optimal.md measures the edge's
# reach), and the CI grid ends at 3 m. Near-field values reach 5.5 s, hence the horizon.
BOX = dict(half_width=4.0, spacing=0.25, n_psi=32, horizon=6.0)
BANDS = ((0.5, 1.0), (1.0, 2.0))
PER_BAND = 60
# Tolerances (s) on |rgfacl - hj| per band. The sampled game counts capture as (steps + 1) T and
# tests it only after each sample, so it is expected to be about T to 1.5 T (0.05-0.075 s) above
# the continuous game; both grids are coarse here (rgfacl's CI grid errs high, like level 0), and
# the value's jumps near capture smear differently on the two grids. Measured here: mean 0.36
# and 0.28 s, 90th percentile 0.66 and 0.50 s (docs/optimal.md); the tolerances leave room.
MEAN_TOL = 0.5
P90_TOL = 0.9
# The wrong games are solved to a shorter horizon (cheaper) and compared on the states of the
# 1-2 m band whose right-game hj time is below it, where the right game agrees too. (The short
# times of the 0.5-1 m band include the states where the two grids disagree most: the jumps.)
SHORT = 2.0


@pytest.fixture(scope="module")
def cache(tmp_path_factory: pytest.TempPathFactory) -> str:
    return str(tmp_path_factory.mktemp("grids"))


@pytest.fixture(scope="module")
def states() -> dict[str, np.ndarray]:
    return hj.sample_states(BANDS, PER_BAND, seed=3)


@pytest.fixture(scope="module")
def ours(states: dict[str, np.ndarray], cache: str) -> np.ndarray:
    return hj.rgfacl_values(states["x"], states["y"], states["psi"], level="ci", cache_dir=cache)


@pytest.fixture(scope="module")
def right() -> hj.TimeToCapture:
    return hj.solve(**BOX)  # type: ignore[arg-type]


def at(sol: hj.TimeToCapture, states: dict[str, np.ndarray]) -> np.ndarray:
    return sol.at(states["x"], states["y"], states["psi"])


def agrees(rows: list[dict[str, float]]) -> bool:
    return all(r["hj_beyond"] == 0 and r["mean_abs"] <= MEAN_TOL and r["p90_abs"] <= P90_TOL for r in rows)


def short_subset(
    right: hj.TimeToCapture, states: dict[str, np.ndarray], ours: np.ndarray
) -> tuple[dict[str, np.ndarray], np.ndarray]:
    keep = (at(right, states) <= SHORT - 0.1) & (states["band"] == 1)
    return {k: v[keep] for k, v in states.items()}, ours[keep]


@needs_hj
def test_hj_agrees_with_the_polar_grid_inside_the_box(
    right: hj.TimeToCapture, states: dict[str, np.ndarray], ours: np.ndarray
) -> None:
    rows = hj.band_table(states, at(right, states), ours, BANDS)
    assert agrees(rows), rows
    # The sampled game is the slower one: rgfacl's values lie above hj's, mostly.
    assert all(0.0 <= r["median_signed"] <= 0.4 for r in rows), rows
    # The straight chase of a fleeing evader: no faster than (d - d_c) / (V_p - V_e).
    for d in (1.0, 2.0):
        t = float(right.at(d, 0.0, 0.0))
        assert (d - 0.1) - 0.02 <= t <= (d - 0.1) + 0.25, (d, t)


@needs_hj
def test_the_comparison_fails_with_the_roles_inverted(
    right: hj.TimeToCapture, states: dict[str, np.ndarray], ours: np.ndarray
) -> None:
    sub, ours_sub = short_subset(right, states, ours)
    assert len(ours_sub) >= 15
    assert agrees([hj.compare(at(right, sub), ours_sub)])
    # The pursuer maximising and the evader minimising: the faster pursuer runs from the chasing
    # evader, and no state of the subset is captured within the horizon.
    wrong = hj.solve(**{**BOX, "horizon": SHORT}, pursuer_minimises=False)  # type: ignore[arg-type]
    row = hj.compare(at(wrong, sub), ours_sub)
    assert not agrees([row]), row
    assert row["hj_beyond"] == row["n"], row


@needs_hj
def test_the_comparison_fails_with_the_speeds_swapped(
    right: hj.TimeToCapture, states: dict[str, np.ndarray], ours: np.ndarray
) -> None:
    sub, ours_sub = short_subset(right, states, ours)
    swapped = rgfacl.game_config({"pursuer": {"speed": 1.0}, "evader": {"speed": 2.0}})
    wrong = hj.solve(swapped, **{**BOX, "horizon": SHORT})  # type: ignore[arg-type]
    row = hj.compare(at(wrong, sub), ours_sub)
    assert not agrees([row]), row
    print(f"speeds swapped: {row}")


def test_bad_arguments_are_value_errors() -> None:
    good = dict(half_width=2.0, spacing=0.25, n_psi=16, horizon=1.0)
    for bad, match in [
        (dict(spacing=0.3), "whole number"),
        (dict(spacing=-0.25), "spacing"),
        (dict(half_width=float("nan")), "half_width"),
        (dict(horizon=0.0), "horizon"),
        (dict(n_psi=4), "n_psi"),
        (dict(n_psi=16.0), "n_psi"),
        (dict(accuracy="best"), "accuracy"),
        (dict(half_width=0.25, spacing=0.125), "capture radius"),
    ]:
        with pytest.raises(ValueError, match=match):
            hj.solve(**{**good, **bad})  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="GameConfig"):
        hj.game_constants("paper")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="band"):
        hj.sample_states([(2.0, 1.0)])
    with pytest.raises(ValueError, match="one shape"):
        hj.compare(np.zeros(3), np.zeros(2))


def test_constants_are_the_configured_games() -> None:
    c = hj.game_constants()
    assert (c["pursuer_speed"], c["evader_speed"], c["capture_radius"]) == (2.0, 1.0, 0.1)
    assert c["pursuer_turn_rate"] == pytest.approx(2.0 * np.tan(0.5) / 0.3)
    assert c["evader_turn_rate"] == pytest.approx(1.0 * np.tan(1.0) / 0.3)
    c2 = hj.game_constants(rgfacl.game_config({"evader": {"speed": 1.5, "max_steer": 0.7}}))
    assert c2["evader_turn_rate"] == pytest.approx(1.5 * np.tan(0.7) / 0.3)


@pytest.mark.skipif(HAVE_HJ, reason="hj-reachability is installed here")
def test_without_the_extra_solving_is_an_import_error_naming_it() -> None:
    with pytest.raises(ImportError, match=r"rgfacl\[hj\]"):
        hj.solve(half_width=2.0, spacing=0.25, n_psi=16, horizon=1.0)


def test_interpolation_reads_nodes_and_wraps_psi() -> None:
    x = np.linspace(-1, 1, 5)
    psi = np.linspace(-np.pi, np.pi, 8, endpoint=False)
    times = np.add.outer(np.add.outer(x, 2 * x), np.cos(psi)) + 5.0
    times[0, 0, 0] = np.inf
    sol = hj.TimeToCapture(x=x, y=x.copy(), psi=psi, times=times, horizon=9.0)
    assert sol.at(0.5, -0.5, psi[3]) == pytest.approx(times[3, 1, 3])
    assert sol.at(0.5, -0.5, psi[3] + 2 * np.pi) == pytest.approx(times[3, 1, 3])
    # Halfway between the last and the first heading (periodic).
    mid = psi[-1] + np.pi / 8
    assert sol.at(0.0, 0.0, mid) == pytest.approx((times[2, 2, -1] + times[2, 2, 0]) / 2)
    assert np.isinf(sol.at(-0.9, -0.9, psi[0]))
    assert np.isnan(sol.at(1.2, 0.0, 0.0))
