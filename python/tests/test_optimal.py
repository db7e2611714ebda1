"""rgfacl.game_value: the game's value on the small test grid, and its input checks."""

from __future__ import annotations

import math

import numpy as np
import pytest

import rgfacl


@pytest.fixture(scope="module")
def cache(tmp_path_factory: pytest.TempPathFactory) -> str:
    return str(tmp_path_factory.mktemp("grids"))


def test_straight_chase_is_no_faster_than_the_bound(cache: str) -> None:
    v = rgfacl.game_value((0.0, 0.0, 0.0), (2.0, 0.0, 0.0), level="ci", cache_dir=cache, quiet=True)
    assert isinstance(v, float)
    assert 1.9 <= v <= 1.9 + 0.35
    # The same geometry moved and turned has the same value.
    c, s = math.cos(1.0), math.sin(1.0)
    w = rgfacl.game_value(
        [5.0, -3.0, 1.0], [5.0 + 2 * c, -3.0 + 2 * s, 1.0], level="ci", cache_dir=cache, quiet=True
    )
    assert abs(w - v) < 1e-6
    d = rgfacl.game_value((0, 0, 0), (2, 0, 0), level="ci", cache_dir=cache, quiet=True, details=True)
    assert d["value"] == pytest.approx(v)
    assert d["straight_chase_bound"] == pytest.approx(1.9)
    assert d["level"] == "ci"


@pytest.mark.parametrize(
    "pursuer, evader, match",
    [
        ((0, 0), (1, 0, 0), "three numbers"),
        ((0, 0, 0, 0), (1, 0, 0), "three numbers"),
        ((math.nan, 0, 0), (1, 0, 0), "finite"),
        ((0, 0, 0), (math.inf, 0, 0), "finite"),
        ((0, 0, 0), ("a", 0, 0), "three numbers"),
        ((0, 0, 0), 5, "three numbers"),
        ((0, 0, 0), (2e4, 0, 0), "10000"),
        ((0, 0, 0), (3.5, 0, 0), "beyond the solved domain"),
    ],
)
def test_bad_input_is_a_value_error(cache: str, pursuer: object, evader: object, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        rgfacl.game_value(pursuer, evader, level="ci", cache_dir=cache, quiet=True)  # type: ignore[arg-type]


def test_bad_level_is_a_value_error(cache: str) -> None:
    for level in (3, -1, "fine", 1.5):
        with pytest.raises(ValueError, match="level"):
            rgfacl.game_value((0, 0, 0), (1, 0, 0), level=level, cache_dir=cache, quiet=True)  # type: ignore[arg-type]


# -- optimal as a strategy name (the ci grid, starts within its 3 m) ---------------------------


@pytest.fixture()
def ci_cache(cache: str, monkeypatch: pytest.MonkeyPatch) -> str:
    """The module's grid cache, also as the default cache (envs and training read that one)."""
    monkeypatch.setenv("RGFACL_CACHE_DIR", cache)
    return cache


def test_optimal_player_steers_either_side(ci_cache: str) -> None:
    from rgfacl import _core

    evader = _core.OptimalPlayer("evader", level="ci", quiet=True)
    assert (evader.side, evader.level, evader.r_max) == ("evader", "ci", 3.0)
    game = _core.Game(_core.GameConfig(), (1.5, 1.0))
    u = evader.steer(game)
    assert -1.0 <= u <= 1.0
    pursuer = _core.OptimalPlayer("pursuer", level="ci", quiet=True)
    assert -0.5 <= pursuer.steer(game) <= 0.5
    with pytest.raises(ValueError, match="covers distances up to 3"):
        evader.check_distance(3.5, "the evader start (3.5, 0)")
    with pytest.raises(ValueError, match="optimal_level"):
        _core.OptimalPlayer("evader", level="fine")
    with pytest.raises(ValueError):
        _core.OptimalPlayer("referee", level="ci")


def test_play_with_the_optimal_evader_is_not_the_simple_evader(ci_cache: str) -> None:
    opt = rgfacl.play(1, evader="optimal", evader_start=(1.5, 1.0), steps=200, optimal_level="ci")
    again = rgfacl.play(1, evader="optimal", evader_start=(1.5, 1.0), steps=200, optimal_level="ci")
    simple = rgfacl.play(1, evader="simple", evader_start=(1.5, 1.0), steps=200)
    assert opt["evader"] == "optimal" and simple["evader"] == "simple"
    for k in ("x_e", "y_e", "x_p"):
        assert list(opt["path"][k]) == list(again["path"][k])
    assert list(opt["path"]["y_e"]) != list(simple["path"]["y_e"])
    with pytest.raises(ValueError, match="covers distances up to 3 m"):
        rgfacl.play(1, evader="optimal", evader_start=(-9.0, 7.0), optimal_level="ci")
    with pytest.raises(ValueError, match="unknown strategy"):
        rgfacl.play(1, evader="optimum")
    with pytest.raises(ValueError, match="optimal_level"):
        rgfacl.play(1, evader="optimal", evader_start=(1.5, 1.0), optimal_level=7)


def test_env_with_the_optimal_evader_steps(ci_cache: str) -> None:
    import gymnasium as gym

    env = gym.make(rgfacl.ENV_ID, game=2, evader="optimal", optimal_level="ci", start_range=2.0, min_start_distance=1.0)
    obs, info = env.reset(seed=3)
    actions = []
    for _ in range(20):
        obs, reward, terminated, truncated, info = env.step(np.array([0.5]))
        actions.append(info["evader_action"])
        if terminated or truncated:
            break
    assert all(-1.0 <= a <= 1.0 for a in actions) and len(set(actions)) > 1
    with pytest.raises(ValueError, match="covers distances up to 3 m"):
        env.reset(options={"evader_start": (4.0, 0.0)})
    env.close()
    with pytest.raises(ValueError, match="start_range = 10"):
        gym.make(rgfacl.ENV_ID, game=2, evader="optimal", optimal_level="ci")
    with pytest.raises(ValueError, match="not available in the vector environment"):
        gym.make_vec(rgfacl.ENV_ID, num_envs=2, vectorization_mode="vector_entry_point", evader="optimal")


def test_training_against_the_optimal_evader_is_deterministic(ci_cache: str, tmp_path) -> None:
    cfg = rgfacl.run_config(
        {
            "starts": {"min_distance": 1.0, "max_distance": 2.5},
            "evader": {"strategy": "optimal", "optimal_level": "ci"},
        }
    )
    kw = dict(game=2, episodes=2, steps=60, trials=2, eval_starts=[(1.5, 1.0)], config=cfg)
    a = rgfacl.train("rgfacl", out=tmp_path / "a", **kw)
    b = rgfacl.train("rgfacl", out=tmp_path / "b", **kw)
    assert a["evader"] == "optimal"
    for f in ("result.json", "trials.csv", "curves.csv"):
        assert (tmp_path / "a" / f).read_bytes() == (tmp_path / "b" / f).read_bytes(), f
    far = rgfacl.run_config({"evader": {"strategy": "optimal", "optimal_level": "ci"}})
    with pytest.raises(ValueError, match="starts.max_distance = 15"):
        rgfacl.train("rgfacl", game=2, episodes=1, steps=10, trials=1, eval_starts=[(1.0, 1.0)], config=far)


def test_value_slice_is_drawn(ci_cache: str, tmp_path) -> None:
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import rgfacl.plot
    from rgfacl import _core

    xs = np.linspace(-3.0, 3.0, 25)
    v = _core.game_value_slice(xs, xs, level="ci", quiet=True)
    assert v.shape == (25, 25)
    assert np.isnan(v[0, 0])  # the corner is beyond the 3 m domain
    assert v[12, 12] == 0.0  # the evader on the pursuer: captured
    game = rgfacl.play(1, pursuer="optimal", evader="optimal", evader_start=(1.5, 1.0), steps=200, optimal_level="ci")
    fig = rgfacl.plot.value_slice(v, xs, xs, games={"optimal": game}, title="ci")
    labels = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert labels == ["optimal: pursuer", "optimal: evader"]
    fig.savefig(tmp_path / "slice.png")
    with pytest.raises(ValueError, match="shape"):
        rgfacl.plot.value_slice(v[:3], xs, xs)
    with pytest.raises(ValueError, match="xs and ys"):
        _core.game_value_slice([], xs, level="ci")
