"""The game bindings (Game, GameConfig, Strategy, PaperGame) and rgfacl.play against the paper's
tables and against each other; argument checking."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

import rgfacl
from rgfacl import _core

TABLE2 = [((-5.0, 9.0), 10.70), ((-10.0, -6.0), 12.40), ((7.0, 4.0), 8.05), ((5.0, -10.0), 11.20)]


@pytest.mark.parametrize("start,paper_time", TABLE2)
def test_classical_pursuer_captures_the_simple_evader_as_in_table_2(start, paper_time) -> None:
    r = rgfacl.play(1, evader_start=start)
    assert r["captured"] and r["game"] == 1 and r["evader"] == "simple" and r["max_steps"] == 600
    assert abs(r["capture_time"] - paper_time) <= 0.05 + 1e-9
    path = r["path"]
    assert set(path) == {"t", "x_p", "y_p", "theta_p", "x_e", "y_e", "theta_e", "d"}
    assert all(v.shape == (r["steps"] + 1,) and v.dtype == np.float64 for v in path.values())
    assert path["x_e"][0] == start[0] and path["y_e"][0] == start[1]
    assert path["d"].min() == r["min_distance"] and path["d"][-1] == r["final_distance"]


def test_classical_pursuer_never_captures_the_intelligent_evader_table_3() -> None:
    for start in rgfacl.PaperGame(2).evaluation_starts:
        r = rgfacl.play(2, evader_start=start)
        assert not r["captured"] and r["capture_time"] is None and r["steps"] == 3000
        assert r["min_distance"] > 0.1


def test_play_defaults_follow_the_binary() -> None:
    r = rgfacl.play()
    assert (r["game"], r["pursuer"], r["evader"], r["evader_start"]) == (1, "classical", "simple", [-10.0, -10.0])
    r3 = rgfacl.play(3, evader_start=None, steps=10)
    assert r3["evader"] == "classical" and r3["evader_start"] == [-10.0, -10.0] and r3["steps"] == 10
    moved = rgfacl.play(1, steps=5, config={"game": {"evader": {"x": 3.0, "y": -4.0}}})
    assert moved["evader_start"] == [3.0, -4.0]
    assert rgfacl.PaperGame(3).evaluation_starts == [(-10.0, -10.0)]
    assert [rgfacl.PaperGame(g).episode_steps for g in (1, 2, 3)] == [600, 3000, 3000]


def test_play_is_deterministic_bit_for_bit() -> None:
    a = rgfacl.play(2, evader_start=(3.0, -9.0))
    b = rgfacl.play(2, evader_start=(3.0, -9.0))
    for k in a["path"]:
        assert a["path"][k].tobytes() == b["path"][k].tobytes()


def test_game_binding_replays_play_exactly() -> None:
    r = rgfacl.play(2, evader_start=(-7.0, -10.0), steps=500)
    game = rgfacl.Game(None, (-7.0, -10.0))
    pursuer, evader = rgfacl.Strategy("classical"), rgfacl.Strategy("intelligent")
    xs = [game.pursuer[0]]
    for _ in range(500):
        captured, distance, reward = game.step(pursuer.steer(game, "pursuer"), evader.steer(game, "evader"))
        assert distance == game.distance and captured == game.is_captured
        xs.append(game.pursuer[0])
    assert np.array_equal(np.array(xs), r["path"]["x_p"])
    assert game.evader == (r["path"]["x_e"][-1], r["path"]["y_e"][-1], r["path"]["theta_e"][-1])
    assert game.steps == 500 and game.time == pytest.approx(25.0)


def test_observation_and_reward_match_the_equations() -> None:
    game = rgfacl.Game(rgfacl.GameConfig(), (-5.0, 9.0))
    los = math.atan2(9.0, -5.0)
    assert np.array_equal(game.observe("pursuer"), [los, 0.0])
    assert game.delta("evader") == los and game.los_angle == los
    d0 = game.distance
    captured, d1, r = game.step(0.1, -0.2)
    assert not captured
    assert r == pytest.approx((d0 - d1) / ((2.0 + 1.0) * 0.05), rel=1e-12)
    delta, rate = game.observe("pursuer")
    x_p, y_p, th_p = game.pursuer
    x_e, y_e, _ = game.evader
    assert delta == pytest.approx(math.remainder(math.atan2(y_e - y_p, x_e - x_p) - th_p, 2 * math.pi))
    assert rate == pytest.approx((delta - los) / 0.05)
    a, b = game.observe("pursuer"), game.observe("pursuer")
    assert not np.shares_memory(a, b)
    # steering beyond the limit is clamped: same as the limit
    g1, g2 = rgfacl.Game(None, (1.0, 5.0)), rgfacl.Game(None, (1.0, 5.0))
    g1.step(3.0, -7.0)
    g2.step(0.5, -1.0)
    assert g1.pursuer == g2.pursuer and g1.evader == g2.evader
    copy = g1.copy()
    g1.step(0.0, 0.0)
    assert copy.steps == 1 and g1.steps == 2


def test_reset_and_reset_states() -> None:
    game = rgfacl.Game(None, (3.0, 4.0))
    for _ in range(5):
        game.step(0.2, 0.3)
    game.reset((3.0, 4.0))
    assert game.steps == 0 and game.pursuer == (0.0, 0.0, 0.0) and game.evader == (3.0, 4.0, 0.0)
    assert game.distance == 5.0
    game.reset_states((1.0, 1.0, 0.5), (2.0, 1.0, -0.5))
    assert game.pursuer == (1.0, 1.0, 0.5) and game.distance == 1.0


def test_config_from_dict_toml_file_and_pickle(tmp_path) -> None:
    default = rgfacl.GameConfig()
    assert (default.dt, default.capture_radius, default.pursuer_max_steer, default.evader_max_steer) == (0.05, 0.1, 0.5, 1.0)
    assert default.d_bar == pytest.approx(0.3 / math.tan(0.5))
    cfg = rgfacl.game_config({"dt": 0.1, "pursuer": {"speed": 3.0}})
    assert cfg.dt == 0.1 and cfg.pursuer_max_steer == 0.5  # partial table keeps the paper's values
    assert rgfacl.game_config(cfg.to_toml()) == cfg
    f = tmp_path / "game.toml"
    f.write_text("capture_radius = 0.2\n")
    assert rgfacl.game_config(f).capture_radius == 0.2
    assert pickle.loads(pickle.dumps(cfg)) == cfg
    assert rgfacl.GameConfig.from_json(cfg.to_json()) == cfg
    assert rgfacl.game_config(None) == default and rgfacl.game_config(default) is default
    r = rgfacl.play(1, evader_start=(7.0, 4.0), config={"game": {"dt": 0.025}})
    assert r["dt"] == 0.025 and r["captured"]
    # A GameConfig is accepted as it is, and equals the same [game] section of a run config.
    g = rgfacl.play(1, evader_start=(7.0, 4.0), config=rgfacl.game_config({"dt": 0.025}))
    del g["path"], r["path"]
    assert g == r


@pytest.mark.parametrize(
    "call,message",
    [
        (lambda: rgfacl.play(4), "the paper has no game 4"),
        (lambda: rgfacl.play(0), "the paper has no game 0"),
        (lambda: rgfacl.play(1, pursuer="simple"), "strategy `simple` cannot steer the pursuer"),
        (lambda: rgfacl.play(1, evader="clever"), 'unknown strategy "clever"'),
        (lambda: rgfacl.play(1, steps=0), "steps must be a whole number >= 1, found 0"),
        (lambda: rgfacl.play(1, steps=-5), "steps must be a whole number >= 1"),
        (lambda: rgfacl.play(1, evader_start=(float("nan"), 1.0)), "evader_start must be two finite numbers"),
        (lambda: rgfacl.play(1, evader_start=(1e308, 1.0)), "within +-10000 m"),
        (lambda: rgfacl.play(1, evader_start=(1.0, 2.0, 3.0)), "evader_start must be two numbers"),
        (lambda: rgfacl.play(1, config={"game": {"dt": -1.0}}), "`dt` must be a finite number > 0, found -1"),
        (lambda: rgfacl.play(1, config={"game": {"pursuer": {"spede": 1.0}}}), "unknown field `spede`"),
        (lambda: rgfacl.play(1, config="[game]\ndt = 'fast'"), "invalid config"),
        (lambda: rgfacl.play(1, config={"dt": 0.05}), "unknown field `dt`"),
        (lambda: rgfacl.game_config({"evader": {"max_steer": 2.0}}), "must be below pi/2"),
        (lambda: rgfacl.Game(None, (float("inf"), 0.0)), "evader_start must be two finite numbers within +-10000 m"),
        (lambda: rgfacl.Game(None, (2e4, 0.0)), "evader_start must be two finite numbers within +-10000 m"),
        (lambda: rgfacl.Game().step(float("nan"), 0.0), "u_p must be a finite steering angle, got NaN"),
        (lambda: rgfacl.Game().step(0.0, float("inf")), "u_e must be a finite steering angle"),
        (lambda: rgfacl.Game().observe("referee"), 'side must be "pursuer" or "evader", got "referee"'),
        (lambda: rgfacl.Game().reset((1.0, float("nan"))), "evader_start must be two finite numbers within +-10000 m"),
        (lambda: rgfacl.Game().reset((1.0, -1e300)), "evader_start must be two finite numbers within +-10000 m"),
        (lambda: rgfacl.Game().reset_states((0.0, 0.0, float("nan")), (1.0, 1.0, 0.0)), "pursuer pose must be three finite numbers"),
        (lambda: rgfacl.Game().reset_states((0.0, 0.0, 0.0), (1e5, 1.0, 0.0)), "evader pose must be three finite numbers (x, y, theta) with |x|, |y| <= 10000 m"),
        (lambda: rgfacl.Strategy("fast"), 'unknown strategy "fast"'),
        (lambda: rgfacl.PaperGame(-1), "the paper has no game -1"),
    ],
)
def test_bad_arguments_raise_value_error(call, message) -> None:
    with pytest.raises(ValueError) as info:
        call()
    assert message in str(info.value)


def test_wrong_types_raise_type_error() -> None:
    with pytest.raises(TypeError):
        rgfacl.play("two")  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        rgfacl.game_config(3.5)  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        rgfacl.Game().step("left", 0.0)  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        _core.play(1, "classical", "simple", (0.0, 1.0), 1.5)  # type: ignore[arg-type]


def test_no_panic_exception_for_extreme_inputs() -> None:
    # The farthest start allowed, huge steering values: the game stays finite and raises nothing.
    game = rgfacl.Game(None, (1e4, -1e4))
    for _ in range(3):
        game.step(1e300, -1e300)
    assert math.isfinite(game.pursuer[0])
    r = rgfacl.play(1, evader_start=(0.0, 0.0), steps=1)  # starts captured
    assert r["captured"] and r["steps"] == 0 and r["capture_time"] == 0.0


def test_play_with_a_fis_actor_matches_a_hand_rolled_loop() -> None:
    # A linear-ish actor u = Z(delta, delta_dot) with consequents that steer toward the evader.
    actor = rgfacl.Fis.grid([(-np.pi / 2, np.pi / 2), (-1.0, 1.0)], 3)
    actor.consequents = np.repeat([-0.5, 0.0, 0.5], 3)
    r = rgfacl.play(2, pursuer=actor, evader_start=(6.0, 9.0), steps=800)
    assert r["pursuer"] == "fis" and r["evader"] == "intelligent"
    game = rgfacl.Game(None, (6.0, 9.0))
    evader = rgfacl.Strategy("intelligent")
    for _ in range(r["steps"]):
        u_p = actor.evaluate(game.observe("pursuer"))
        game.step(u_p, evader.steer(game, "evader"))
    assert game.pursuer == (r["path"]["x_p"][-1], r["path"]["y_p"][-1], r["path"]["theta_p"][-1])
    both = rgfacl.play(3, pursuer=actor, evader=actor, evader_start=(-10.0, -10.0), steps=50)
    assert both["evader"] == "fis" and both["steps"] == 50
    with pytest.raises(TypeError, match="pursuer must be a strategy name"):
        rgfacl.play(1, pursuer=3.0)  # type: ignore[arg-type]


@pytest.mark.parametrize("mapping,needle", [
    ({"pursuer": {"sped": 2.0}}, "`pursuer.sped`: unknown field `sped`"),
    ({"pursuer": {"speed": "fast"}}, "`pursuer.speed`: TypeError: must be real number"),
    ({"capture_test": "sometimes"}, "`capture_test`: unknown variant `sometimes`"),
    ({"dt": float("nan")}, "`dt` must be a finite number > 0"),
    ({"evader": [1, 2]}, "`evader`: unexpected type"),
])
def test_a_bad_config_mapping_names_the_key_path(mapping: dict, needle: str) -> None:
    # The mapping is read by Rust as it is (no JSON text in between), so the error names the
    # key, never a line and column of text the user did not write.
    with pytest.raises(ValueError) as e:
        rgfacl.game_config(mapping)
    assert needle in str(e.value), str(e.value)
    assert "line 1" not in str(e.value)


@pytest.mark.parametrize("mapping,needle", [
    ({"learner": {"gama": 0.9}}, "`learner.gama`: unknown field `gama`"),
    ({"fis": {"n_mfs": 2.5}}, "`fis.n_mfs`: TypeError: 'float' object cannot be interpreted"),
    ({"learner": {"sigma_n": {"kind": "exponential"}}}, "sigma_n: missing field `start`"),
    ({"game": {"pursuer": {"x": "a"}}}, "`game.pursuer.x`: TypeError"),
])
def test_a_bad_run_config_mapping_names_the_key_path(mapping: dict, needle: str) -> None:
    with pytest.raises(ValueError) as e:
        rgfacl.run_config(mapping)
    assert needle in str(e.value), str(e.value)
