"""``rgfacl.train``, ``rgfacl.reproduce``, ``rgfacl.load_checkpoint``: the Python twins of
``rgfacl train`` and ``rgfacl reproduce --table N | --figure N``."""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping
from typing import Any, Union

from rgfacl import _core
from rgfacl._paths import _toml_path

RunConfigLike = Union[_core.RunConfig, Mapping[str, Any], str, "os.PathLike[str]", None]
PathArg = Union[str, "os.PathLike[str]", None]


def run_config(config: RunConfigLike = None) -> _core.RunConfig:
    """A validated :class:`RunConfig` from ``None`` (the defaults), a ``RunConfig``, a mapping with
    the sections of the TOML form (``{"learner": {"gamma": 0.9}, "fis": {"n_mfs": 5}}``; missing
    keys keep their defaults), TOML text (``str``), or the path of a TOML file (an
    ``os.PathLike``, or a one-line ``str`` ending in ``.toml``), read as ``--config FILE.toml``
    is. Unknown keys and invalid values raise ``ValueError``."""
    if config is None:
        return _core.RunConfig()
    if isinstance(config, _core.RunConfig):
        return config
    if isinstance(config, Mapping):
        return _core.RunConfig.from_dict(config)
    path = _toml_path(config)
    if path is not None:
        return _core.RunConfig.from_toml_file(path)
    if isinstance(config, str):
        return _core.RunConfig.from_toml(config)
    raise TypeError(
        "config must be None, a RunConfig, a mapping, TOML text (str) or a path (os.PathLike), "
        f"got {type(config).__name__}"
    )


def _starts(eval_starts: Iterable[Any] | None) -> list[tuple[float, float]] | None:
    if eval_starts is None:
        return None
    starts = []
    for p in eval_starts:
        try:
            x, y = (float(v) for v in p)
        except (TypeError, ValueError):
            raise ValueError(f"eval_starts must hold (x, y) pairs of numbers, got {p!r}") from None
        starts.append((x, y))
    return starts


def _path(out: PathArg) -> str | None:
    return None if out is None else os.fspath(out)


def train(
    algo: str | None = None,
    game: int | None = None,
    episodes: int | None = None,
    steps: int | None = None,
    trials: int | None = None,
    seed: int | None = None,
    config: RunConfigLike = None,
    eval_starts: Iterable[tuple[float, float]] | None = None,
    out: PathArg = None,
    progress: bool = False,
    force: bool = False,
    resume: bool = False,
) -> dict[str, Any]:
    """Train one learner for ``trials`` independent trials and evaluate each trained pursuer
    (noise-free) from the evaluation starts, as ``rgfacl train`` does. Every argument left
    ``None`` takes the library's default, the same as the command line's.

    Parameters
    ----------
    algo:
        ``"rgfacl"`` (the proposed algorithm; the default), ``"qlfis"`` or ``"facl"``.
    game:
        The paper's game: 1 (simple evader), 2 (intelligent evader; the default), 3 (both robots
        learn; evaluated learned pursuer vs learned evader).
    episodes, steps, trials, seed:
        Training episodes per trial (default 200); steps per episode and in the evaluation games
        (default: the game's episode length, 600 or 3000); trials, trained in parallel (default
        20); the run seed (default 1; trial ``k`` is seeded from ``(seed, k)``, so results do
        not depend on the thread count).
    config:
        The run configuration, anything :func:`run_config` accepts (``--config``).
    eval_starts:
        Evader starts ``(x, y)`` of the evaluation games (default: the game's paper starts).
    out:
        A folder to write the run to, as the binary does (``config.toml``, ``controllers/``,
        ``curves.csv``, ``trials.csv``, ``result.json``). Default: nothing is written (the
        binary's default is ``runs/game<G>__<algo>__seed<S>``).
    progress:
        Write ``done/total episodes`` to ``sys.stderr`` while training.
    force, resume:
        What to do when ``out`` is not empty (as the binary's ``--force`` and ``--resume``):
        by default a folder holding anything but this same run is refused (``ValueError``);
        ``force=True`` clears it first; ``resume=True`` continues the interrupted run there
        (same arguments, configuration and version) from the trials it finished.

    Returns
    -------
    dict
        The binary's ``--json`` output, key for key and value for value: ``game, episodes, steps,
        trials, seed`` and ``rows`` (one dict per start: ``algorithm, start``, then the summary
        of its games that every command shares, each named by its estimator: ``games, captures,
        capture_rate, capture_rate_lo, capture_rate_hi, mean_capture_time,
        capture_time_sd_population, capture_time_sd_sample, capture_time_lo, capture_time_hi,
        mean_min_distance``; ``paper`` where the paper has the cell). Then ``text``
        (the binary's table), ``curves`` (``{algo: {"capture_time", "return", "mean_abs_td",
        "steps", "captured"}}``, arrays of shape ``(trials, episodes)``, ``capture_time`` NaN
        without capture), ``trial_rows`` (one dict per trial and start, the columns of
        ``trials.csv`` and of a sweep's ``games.csv``: ``point`` (``None`` outside a sweep),
        ``algorithm, starts, trial, start_index, start_x, start_y, captured, capture_time,
        min_distance``) and ``controllers`` (one dict
        per trial: ``algorithm, game, trial, seed, episodes, steps`` and the trained ``actor``,
        ``critic``, ``evader_actor``, ``evader_critic`` as :class:`Fis`, the evader's ``None``
        outside game 3).

    Training runs in Rust with the GIL released; Ctrl-C (or interrupting a Jupyter kernel)
    stops it within about 0.1 s plus one episode and raises ``KeyboardInterrupt``, keeping the
    finished trials in ``out`` for ``resume=True``. Bad arguments raise ``ValueError``, a
    missing config file ``FileNotFoundError``.
    """
    return _core.train(
        algo,
        game,
        episodes,
        steps,
        trials,
        seed,
        None if config is None else run_config(config),
        _starts(eval_starts),
        _path(out),
        progress,
        force,
        resume,
    )


def reproduce(
    table: int | None = None,
    figure: int | None = None,
    all: bool = False,
    trials: int | None = None,
    seed: int | None = None,
    config: RunConfigLike = None,
    out: PathArg = None,
    progress: bool = False,
    force: bool = False,
    resume: bool = False,
    *,
    _episodes: int | None = None,
    _steps: int | None = None,
) -> dict[str, Any]:
    """Run one of the paper's Tables 2-4 or Figures 4-9, or all of them, as ``rgfacl reproduce
    --table N``, ``--figure N`` or ``--all`` does.

    Parameters
    ----------
    table, figure, all:
        Exactly one: table 2 (game 1, 200 episodes x 600 steps), 3 (game 2, 200 x 3000), 4 (game
        2, 1000 x 3000); figure 4-6 (game 3, 200 episodes) or 7-9 (500 episodes), learners FACL,
        QLFIS, RGFACL; or ``all=True`` (with ``out``, the folder of ``reproduce --all``, with
        ``REPORT.md``; the dict is ``--all --json``'s, ``seed`` and ``experiments``, plus
        ``text``).
    trials:
        Trials per learner (default: the paper's, 20 for tables and 1 for figures).
    seed, config, out, progress, force, resume:
        As for :func:`train` (seed default 1); without ``out`` nothing is written (the binary's default is
        ``runs/table<N>`` or ``runs/figure<N>``).
    _episodes, _steps:
        Replace the paper's episodes and steps, like the binary's hidden ``--episodes`` and
        ``--steps``: for quick checks and tests only.

    Returns
    -------
    dict
        For a table, the binary's ``--json`` output (``table, game, episodes, steps, trials,
        seed, rows``; each row also has ``paper``, the paper's cell, where it reports one) and
        ``text``, ``curves``, ``trial_rows``, ``controllers`` as for :func:`train` (all three
        learners). For a figure, the binary's ``--json`` output (``figure, game, algorithm,
        episodes, steps, trials, seed, start, learned, classical, paper``), the same four keys,
        and ``learned_paths`` (one per trial) and ``classical_path``: dicts of float64 arrays
        ``t, x_p, y_p, theta_p, x_e, y_e, theta_e, d``, ready for :func:`rgfacl.plot.paths`.
    """
    return _core.reproduce(
        table,
        figure,
        all,
        trials,
        seed,
        None if config is None else run_config(config),
        _path(out),
        progress,
        _episodes,
        _steps,
        force,
        resume,
    )


def load_checkpoint(path: str | os.PathLike[str]) -> dict[str, Any]:
    """The controllers of one trained trial from a ``controllers/<algo>_trial<NN>.json`` file
    written by a run with ``out`` (or the binary's ``--out``): the dict of ``train(...)
    ["controllers"]``, with the :class:`Fis` exactly as trained."""
    return _core.load_checkpoint(os.fspath(path))
