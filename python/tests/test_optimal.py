"""rgfacl.game_value: the game's value on the small test grid, and its input checks."""

from __future__ import annotations

import math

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
