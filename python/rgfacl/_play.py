"""``rgfacl.play``: one noise-free game, the Python twin of ``rgfacl play``."""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from typing import Any, Union

from rgfacl import _core

ConfigLike = Union[_core.GameConfig, Mapping[str, Any], str, "os.PathLike[str]", None]


def _toml_path(config: object) -> str | None:
    """The file a config argument names: an ``os.PathLike``, or a one-line ``str`` ending in
    ``.toml`` (no TOML text looks like that); ``None`` for anything else."""
    if isinstance(config, os.PathLike):
        return os.fspath(config)
    if isinstance(config, str) and "\n" not in config and config.strip().endswith(".toml"):
        return config.strip()
    return None


def game_config(config: ConfigLike = None) -> _core.GameConfig:
    """A validated :class:`GameConfig` from ``None`` (the paper's game), a ``GameConfig``, a
    mapping with the fields of the TOML form (``{"dt": 0.05, "pursuer": {"speed": 2.0}}``; a
    partial robot table keeps that robot's paper defaults), TOML text (``str``) or the path of a
    TOML file (an ``os.PathLike``, or a one-line ``str`` ending in ``.toml``). Unknown keys and
    invalid values raise ``ValueError``."""
    if config is None:
        return _core.GameConfig()
    if isinstance(config, _core.GameConfig):
        return config
    if isinstance(config, Mapping):
        return _core.GameConfig.from_json(json.dumps(dict(config)))
    path = _toml_path(config)
    if path is not None:
        return _core.GameConfig.from_toml_file(path)
    if isinstance(config, str):
        return _core.GameConfig.from_toml(config)
    raise TypeError(
        "config must be None, a GameConfig, a mapping, TOML text (str) or a path (os.PathLike), "
        f"got {type(config).__name__}"
    )


def play(
    game: int = 1,
    pursuer: str | _core.Fis = "classical",
    evader: str | _core.Fis | None = None,
    evader_start: tuple[float, float] | None = (-5.0, 9.0),
    steps: int | None = None,
    config: ConfigLike = None,
) -> dict[str, Any]:
    """Play one noise-free game between two fixed strategies, as ``rgfacl play`` does.

    Parameters
    ----------
    game:
        The paper's game, 1, 2 or 3; it sets the defaults of ``evader`` and ``steps``.
    pursuer:
        ``"classical"`` (Eqs. 28-29), or a learned actor :class:`Fis` steering
        ``u = Z(delta, delta_dot)`` (noise-free).
    evader:
        ``"classical"``, ``"simple"`` (Eq. 30), ``"intelligent"`` (Eqs. 30-32) or a :class:`Fis`;
        default: simple in game 1, intelligent in game 2, classical in game 3.
    evader_start:
        The evader's start ``(x, y)`` in m (default: Table 2's first start); ``None`` takes the
        config's evader start.
    steps:
        Most steps to play (default: the game's episode length, 600 or 3000).
    config:
        The game constants, anything :func:`game_config` accepts.

    Returns
    -------
    dict
        ``game, pursuer, evader, evader_start, dt, max_steps`` (what was played) and
        ``captured`` (bool), ``capture_time`` (s, ``None`` without capture), ``steps``,
        ``min_distance`` and ``final_distance`` (m), and ``path``: a dict of float64 arrays
        ``t, x_p, y_p, theta_p, x_e, y_e, theta_e, d``, the start and every step.

    The game runs in Rust with the GIL released.
    """
    paper = _core.PaperGame(game)
    cfg = game_config(config)
    evader = paper.evader_strategy if evader is None else evader
    start = cfg.evader_start if evader_start is None else evader_start
    try:
        x, y = (float(v) for v in start)
    except (TypeError, ValueError):
        raise ValueError(f"evader_start must be two numbers (x, y), got {start!r}") from None
    max_steps = paper.episode_steps if steps is None else steps
    result = _core.play_game(cfg, pursuer, evader, (x, y), max_steps, True)
    report: dict[str, Any] = {
        "game": paper.number,
        "pursuer": pursuer if isinstance(pursuer, str) else "fis",
        "evader": evader if isinstance(evader, str) else "fis",
        "evader_start": (x, y),
        "dt": cfg.dt,
        "max_steps": max_steps,
    }
    report.update(result)
    return report
