"""The default game model (``integrator = "exact_arc"``, ``capture_time = "steps_plus_one"``)
gives Table 2's classical row exactly; the earlier Euler model reaches Python through the game
config."""

from __future__ import annotations

import numpy as np
import pytest

import rgfacl

TABLE2 = {(-5.0, 9.0): 10.70, (-10.0, -6.0): 12.40, (7.0, 4.0): 8.05, (5.0, -10.0): 11.20}


def test_the_default_model_gives_table2() -> None:
    for start, want in TABLE2.items():
        r = rgfacl.play(1, evader_start=start)
        assert r["captured"]
        assert r["capture_time"] == pytest.approx(want, abs=1e-9)
        assert r["capture_time"] == pytest.approx((r["steps"] + 1) * 0.05, abs=1e-12)
        # The path's sample times stay steps x T.
        assert r["path"]["t"][-1] == pytest.approx(r["steps"] * 0.05, abs=1e-12)


def test_the_default_model_is_the_exact_arc_and_bad_names_are_errors() -> None:
    default = rgfacl.play(1, evader_start=(7.0, 4.0))
    explicit = rgfacl.play(1, evader_start=(7.0, 4.0), config={"game": {"integrator": "exact_arc", "capture_time": "steps_plus_one"}})
    assert default["capture_time"] == explicit["capture_time"]
    np.testing.assert_array_equal(default["path"]["x_p"], explicit["path"]["x_p"])
    toml = rgfacl.GameConfig().to_toml()
    assert 'integrator = "exact_arc"' in toml and 'capture_time = "steps_plus_one"' in toml
    euler = rgfacl.play(1, evader_start=(7.0, 4.0), config={"game": {"integrator": "euler", "capture_time": "steps"}})
    assert euler["capture_time"] == pytest.approx(8.00, abs=1e-9)
    # A GameConfig of the same model plays the same game.
    same = rgfacl.play(1, evader_start=(7.0, 4.0), config=rgfacl.game_config({"integrator": "euler", "capture_time": "steps"}))
    np.testing.assert_array_equal(euler["path"]["x_p"], same["path"]["x_p"])
    assert not np.array_equal(default["path"]["x_p"][:50], euler["path"]["x_p"][:50])
    with pytest.raises(ValueError, match="integrator|exact_arc"):
        rgfacl.game_config({"integrator": "rk4"})
    with pytest.raises(ValueError, match="steps_plus_one"):
        rgfacl.game_config({"capture_time": "steps_plus_two"})
