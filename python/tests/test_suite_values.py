"""``rgfacl.game_value(..., game=...)``: the homicidal chauffeur and guarding a territory
(docs/suite.md)."""

import math

import pytest

import rgfacl


def test_chauffeur_straight_ahead_is_the_straight_chase():
    d = rgfacl.game_value((1.0, 1.0, math.pi / 2), (1.0, 3.0), game="homicidal_chauffeur",
                          level="ci", details=True)
    assert abs(d["value"] - 3.0) <= d["error_bound"]
    assert d["escapes"] is False and d["unit"] == "s"


def test_chauffeur_below_the_capture_condition_escapes_beside_the_car():
    v = rgfacl.game_value((0.0, 0.0, 0.0), (0.0, 0.3), game="homicidal_chauffeur", level="ci",
                          config={"capture_radius": 0.15})
    assert v == math.inf


def test_territory_closed_form():
    v = rgfacl.game_value((-1.0, 0.0), (-3.0, 0.0), game="guarding_territory",
                          config={"defender_speed": 2.0, "territory": (0.0, 0.0)})
    assert abs(v - 11.0 / 6.0) < 1e-12


@pytest.mark.parametrize("kwargs", [
    dict(game="chess"),
    dict(game="homicidal_chauffeur", level="ci", config={"evader_speed": 1.0}),
    dict(game="homicidal_chauffeur", level="ci", config={"spede": 1.0}),
    dict(game="homicidal_chauffeur", level="ci", config={"evader_speed": float("nan")}),
    dict(game="homicidal_chauffeur", level="7"),
    dict(game="homicidal_chauffeur", level="ci", config=[1, 2]),
])
def test_bad_input_is_a_value_error(kwargs):
    with pytest.raises(ValueError):
        rgfacl.game_value((0.0, 0.0, 0.0), (2.0, 0.5), **kwargs)


def test_bad_territory_input():
    with pytest.raises(ValueError):
        rgfacl.game_value((0.0, 0.0), (0.0, 0.0), game="guarding_territory")
    with pytest.raises(ValueError):
        rgfacl.game_value((0.0, 0.0, 0.0), (1.0, 0.0), game="guarding_territory")
    with pytest.raises(TypeError):
        rgfacl.game_value((0.0, 0.0), (1.0, 0.0), game="guarding_territory",
                          config={"invader_speed": True})
