"""``rgfacl.play``: one noise-free game, the Python twin of ``rgfacl play``; and
``rgfacl.game_config``, a :class:`GameConfig` from any of its forms."""

from __future__ import annotations

import os
from collections.abc import Mapping
from typing import Any, Union

from rgfacl import _core
from rgfacl._paths import _toml_path

ConfigLike = Union[_core.GameConfig, Mapping[str, Any], str, "os.PathLike[str]", None]
PlayConfigLike = Union[
    _core.RunConfig, _core.GameConfig, Mapping[str, Any], str, "os.PathLike[str]", None
]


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
        return _core.GameConfig.from_dict(config)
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
    game: int | None = None,
    pursuer: str | _core.Fis | _core.OptimalPlayer | None = None,
    evader: str | _core.Fis | _core.OptimalPlayer | None = None,
    evader_start: tuple[float, float] | None = None,
    steps: int | None = None,
    config: PlayConfigLike = None,
    optimal_level: int | str | None = None,
    cache_dir: str | os.PathLike[str] | None = None,
) -> dict[str, Any]:
    """Play one noise-free game, as ``rgfacl play`` does. Every argument left ``None`` takes the
    library's default, the same as the command line's.

    Parameters
    ----------
    game:
        The paper's game, 1, 2 or 3 (default 1); it sets the defaults of ``evader`` and ``steps``.
    pursuer:
        ``"classical"`` (Eqs. 28-29; the default), ``"optimal"`` (lookahead on the game's
        upper-value grid), an ``OptimalPlayer``, or a learned actor :class:`Fis` steering
        ``u = Z(delta, delta_dot)`` (noise-free).
    evader:
        ``"classical"``, ``"simple"`` (Eq. 30), ``"intelligent"`` (Eqs. 30-32), ``"optimal"``
        (lookahead on the lower-value grid), an ``OptimalPlayer`` or a :class:`Fis`; default:
        the configuration's ``[evader] strategy``, else simple in game 1, intelligent in game 2,
        classical in game 3.
    evader_start:
        The evader's start ``(x, y)`` in m; default: the configuration's evader start
        (``game.evader.x``, ``game.evader.y``: (-10, -10) unless changed).
    steps:
        Most steps to play (default: the game's episode length, 600 or 3000).
    config:
        The run configuration whose ``[game]`` section is played: anything
        :func:`rgfacl.run_config` accepts (the layout of every run folder's ``config.toml``),
        or a :class:`GameConfig`.
    optimal_level:
        The grid of an ``"optimal"`` side: 0, 1, 2 (18 m) or ``"ci"`` (3 m); default: the
        configuration's ``evader.optimal_level``, 0. Solved on first use (minutes at 0; a note
        on stderr), then cached as ``rgfacl value`` caches. The game must start within the
        grid's domain (``ValueError`` otherwise).
    cache_dir:
        Where an ``"optimal"`` side's grid is cached, as ``rgfacl play --cache`` (default: as
        ``rgfacl value``: ``$RGFACL_CACHE_DIR``, ``$XDG_CACHE_HOME/rgfacl`` or
        ``~/.cache/rgfacl``, then ``optimal/``).

    Returns
    -------
    dict
        ``rgfacl play --json``'s keys: ``game, pursuer, evader, evader_start, dt, max_steps``
        (what was played; a learned side is named ``"fis"``), ``captured``, ``capture_time``
        (s, ``None`` without capture), ``steps``, ``min_distance`` and ``final_distance`` (m);
        then ``path``: a dict of float64 arrays ``t, x_p, y_p, theta_p, x_e, y_e, theta_e, d``,
        the start and every step.

    The game runs in Rust with the GIL released.
    """
    from rgfacl._train import run_config

    cfg = config if isinstance(config, _core.GameConfig) else run_config(config)
    start = None
    if evader_start is not None:
        try:
            x, y = (float(v) for v in evader_start)
        except (TypeError, ValueError):
            raise ValueError(
                f"evader_start must be two numbers (x, y), got {evader_start!r}"
            ) from None
        start = (x, y)
    return _core.play(game, pursuer, evader, start, steps, cfg, True, optimal_level, cache_dir)
