"""Issue #27 in Python: booleans are not numbers, counts or levels (refused before any work); a
player is checked for its side where it is used; ``rgfacl.play(cache_dir=)``; the Gymnasium
env's ``start_range`` checked before a grid is solved; Ctrl-C during a solve raises
``KeyboardInterrupt`` and caches nothing."""

from __future__ import annotations

import os
import signal
import threading
import time
from pathlib import Path
from typing import Any, Callable

import gymnasium as gym
import pytest

import rgfacl

GRID = str(Path(__file__).resolve().parents[2] / "tests" / "fixtures" / "sweep-2x2.toml")


def grids(d: Path) -> list[str]:
    return sorted(p.name for p in d.rglob("*.grid")) if d.exists() else []


@pytest.fixture()
def cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    # Also the default cache: a refusal that came after solving would leave a grid here.
    monkeypatch.setenv("RGFACL_CACHE_DIR", str(tmp_path / "default"))
    return tmp_path / "cache"


BOOLS: list[tuple[str, Callable[[Path], Any], type[Exception], str]] = [
    ("game_value level", lambda c: rgfacl.game_value((0, 0, 0), (2, 0, 0), level=True,
                                                     cache_dir=c), TypeError, "bool"),
    ("game_value_slice level", lambda c: rgfacl.game_value_slice([1.0], [1.0], level=True,
                                                                 cache_dir=c), TypeError, "bool"),
    ("OptimalPlayer level", lambda c: rgfacl.OptimalPlayer("evader", level=True, cache_dir=c),
     TypeError, "bool"),
    ("play optimal_level", lambda c: rgfacl.play(game=1, pursuer="optimal", optimal_level=True,
                                                 cache_dir=c), TypeError, "bool"),
    ("gym.make optimal_level", lambda c: gym.make("rgfacl/PursuitEvasion-v0", evader="optimal",
                                                  optimal_level=True), TypeError, "bool"),
    ("sweep trials", lambda c: rgfacl.sweep(GRID, trials=True), TypeError, "bool"),
    ("sweep seed", lambda c: rgfacl.sweep(GRID, seed=False), TypeError, "bool"),
    ("sweep num_cpus", lambda c: rgfacl.sweep(GRID, backend="ray", num_cpus=True), ValueError,
     "num_cpus"),
    ("train episodes", lambda c: rgfacl.train(episodes=True), TypeError, "bool"),
    ("play steps", lambda c: rgfacl.play(steps=True), TypeError, "bool"),
    ("GameConfig dt", lambda c: rgfacl.GameConfig.from_dict({"dt": True}), ValueError,
     "`dt`: expected a number, found a bool"),
    ("GameConfig pursuer.speed", lambda c: rgfacl.GameConfig.from_dict({"pursuer": {"speed": True}}),
     ValueError, "`pursuer.speed`"),
    ("run_config learner.gamma", lambda c: rgfacl.run_config({"learner": {"gamma": True}}),
     ValueError, "`learner.gamma`"),
]


@pytest.mark.parametrize("name, call, error, match", BOOLS, ids=[b[0] for b in BOOLS])
def test_booleans_are_not_numbers(
    cache: Path, name: str, call: Callable[[Path], Any], error: type[Exception], match: str
) -> None:
    with pytest.raises(error, match=match):
        call(cache)
    assert grids(cache.parent) == []


def test_booleans_still_pass_where_a_bool_is_meant() -> None:
    cfg = rgfacl.run_config({"game": {"dt": 0.1}})
    assert cfg is not None
    assert rgfacl.GameConfig.from_dict({"dt": 0.1}).dt == 0.1


def test_a_player_is_checked_for_its_side_and_play_takes_cache_dir(cache: Path) -> None:
    p = rgfacl.OptimalPlayer("pursuer", level="ci", cache_dir=cache, quiet=True)
    assert len(grids(cache)) == 1
    with pytest.raises(ValueError, match="OptimalPlayer of the pursuer"):
        rgfacl.play(game=1, evader=p, evader_start=(1.0, 1.0))
    with pytest.raises(ValueError, match="OptimalPlayer of the pursuer"):
        rgfacl.play(game=1, pursuer="classical", evader=p, evader_start=(1.0, 1.0))
    out = rgfacl.play(game=1, pursuer=p, evader_start=(1.0, 1.0), steps=50)
    assert out["pursuer"] == "optimal"
    # cache_dir as the CLI's --cache: the evader's (lower-value) grid is solved there.
    other = cache.parent / "other"
    rgfacl.play(game=1, evader="optimal", evader_start=(1.0, 1.0), steps=5, optimal_level="ci",
                cache_dir=other)
    assert len(grids(other)) == 1
    assert grids(cache.parent / "default") == []


def test_game_3_with_a_configured_evader_is_refused_before_solving(cache: Path) -> None:
    cfg = rgfacl.run_config({"evader": {"strategy": "optimal", "optimal_level": "ci"}})
    with pytest.raises(ValueError, match="applies to games 1 and 2"):
        rgfacl.play(game=3, config=cfg, cache_dir=cache)
    assert grids(cache.parent) == []


def test_start_range_is_checked_before_the_grid_is_solved(cache: Path) -> None:
    # Level 0 would take minutes to solve: the refusal comes first.
    with pytest.raises(ValueError, match="start_range = 1000000000.0"):
        gym.make("rgfacl/PursuitEvasion-v0", evader="optimal", start_range=1e9)
    with pytest.raises(ValueError, match="start_range"):
        gym.make("rgfacl/PursuitEvasion-v0", evader="optimal", optimal_level="ci", start_range=5.0)
    assert grids(cache.parent) == []


def test_ctrl_c_during_a_solve_raises_keyboard_interrupt_and_caches_nothing(cache: Path) -> None:
    # dt = 0.01 s makes the ci grids take ten times the sweeps (several seconds), so the
    # signal comes while they are solved.
    cfg = rgfacl.GameConfig.from_dict({"dt": 0.01})
    sent = threading.Event()

    def interrupt() -> None:
        time.sleep(0.5)
        sent.set()
        os.kill(os.getpid(), signal.SIGINT)

    threading.Thread(target=interrupt, daemon=True).start()
    with pytest.raises(KeyboardInterrupt):
        rgfacl.game_value((0, 0, 0), (2, 0, 0), level="ci", config=cfg, cache_dir=cache,
                          quiet=True)
        # Not interrupted: wait for the signal so that it is not raised in the next test.
        sent.wait()
        time.sleep(0.1)
    assert sent.is_set()
    left = [p.name for p in cache.iterdir()] if cache.exists() else []
    assert left == []
