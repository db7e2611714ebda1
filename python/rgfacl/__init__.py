"""rgfacl: residual gradient fuzzy actor-critic learning for differential games.

A Rust implementation of Awheda & Schwartz (2017) with Python bindings. The numerics live in
the Rust crates ``fuzzy-core`` (the fuzzy inference system and its learners) and ``pe-sim``
(the pursuit-evasion game); this package re-exports them from the native module
``rgfacl._core`` (names mirror the Rust types) and adds the Gymnasium and PettingZoo
environments and plots.

- :class:`Fis` -- zero-order Takagi-Sugeno FIS (Eqs. 12-17) with exact gradients.
- :class:`GameConfig`, :class:`Game`, :class:`Strategy`, :class:`PaperGame` -- the game
  (Eqs. 27-33), its fixed strategies and the paper's three games.
- :func:`play` -- one noise-free game, like ``rgfacl play`` on the command line.
- :func:`train`, :func:`reproduce` -- training and the paper's Tables 2-4 and Figures 4-9, like
  ``rgfacl train`` and ``rgfacl reproduce``: the binary's JSON as a dict, plus learning curves as
  numpy arrays, the trained controllers as :class:`Fis`, and the paths of a figure;
  :func:`load_checkpoint` reads a trained trial back from a run folder; :class:`RunConfig` is
  ``--config``.
- :func:`baird` -- Baird's counterexample through the learners' critic: the direct update's
  weights diverge, the residual gradient's converge (``rgfacl baird``).
- :func:`game_value` -- the game's value (the capture time under optimal play) of a pursuer
  and an evader pose, from grids solved on first use and cached (``rgfacl value``;
  ``docs/optimal.md``); :func:`game_value_slice` the value over a plane slice, and
  :class:`OptimalPlayer` either side's optimal strategy (``"optimal"`` as a strategy name in
  :func:`play`, the run configuration's ``[evader]`` and the Gymnasium environment);
  :mod:`rgfacl.hj` solves the same game's capture time independently with hj-reachability, as
  a cross-check (``pip install 'rgfacl[hj]'``).
- :func:`exploit` -- ``rgfacl exploit``: evaders trained against a saved pursuer (frozen); the
  capture time they force from each start (a lower bound on its exploitability) beside the
  intelligent evader's and the game's value.
- :mod:`rgfacl.stats` -- Wilson and t intervals, exact McNemar and paired t tests, Holm.
- :func:`sweep` -- ``rgfacl sweep``: a grid of run configurations, locally or on a Ray cluster
  (``backend="ray"``, ``pip install 'rgfacl[ray]'``); the rows as a list of dicts
  (``pandas.DataFrame(rows)``), :func:`rgfacl.plot.heatmap` draws one metric over two axes.
- ``rgfacl/PursuitEvasion-v0`` -- the Gymnasium environment (registered on import),
  :class:`rgfacl.envs.PursuitEvasionEnv`; ``gymnasium.make_vec`` on it gives the native vector
  environment :class:`rgfacl.envs.PursuitEvasionVectorEnv` (``num_envs`` games stepped in one
  Rust call); :class:`rgfacl.envs.PursuitEvasionParallelEnv` is the PettingZoo version of game 3
  (needs ``pettingzoo``).
- :class:`FuzzyActorCritic` -- RGFACL / QLFIS / FACL on any Gymnasium environment with ``Box``
  spaces (:mod:`rgfacl.agent`; SB3-like ``learn`` / ``predict`` / ``save`` / ``load``).
- :mod:`rgfacl.plot` -- the paper's path figures, learning curves, membership functions (needs
  ``matplotlib``: ``pip install .[plot]``).
"""

from __future__ import annotations

from rgfacl._core import (
    Fis,
    Game,
    GameConfig,
    PaperGame,
    OptimalPlayer,
    RunConfig,
    Strategy,
    VecGame,
    __version__,
)
from rgfacl._core import baird, game_value, game_value_slice
from rgfacl._exploit import exploit
from rgfacl._play import game_config, play
from rgfacl._sweep import sweep
from rgfacl._train import load_checkpoint, reproduce, run_config, train
from rgfacl.agent import FuzzyActorCritic

__all__ = [
    "ENV_ID",
    "Fis",
    "FuzzyActorCritic",
    "Game",
    "GameConfig",
    "OptimalPlayer",
    "PaperGame",
    "RunConfig",
    "Strategy",
    "VecGame",
    "__version__",
    "baird",
    "exploit",
    "game_config",
    "game_value",
    "game_value_slice",
    "load_checkpoint",
    "play",
    "reproduce",
    "run_config",
    "sweep",
    "train",
]

ENV_ID = "rgfacl/PursuitEvasion-v0"
"""The Gymnasium id of :class:`rgfacl.envs.PursuitEvasionEnv`, registered on ``import rgfacl``."""


def _register() -> None:
    try:
        import gymnasium
    except ImportError:  # the Fis and the game work without gymnasium
        return
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(
            id=ENV_ID,
            entry_point="rgfacl.envs.pursuit_evasion:PursuitEvasionEnv",
            vector_entry_point="rgfacl.envs.vector:PursuitEvasionVectorEnv",
        )
    if "rgfacl/HomicidalChauffeur-v0" not in gymnasium.registry:
        # Isaacs' homicidal chauffeur (docs/suite.md)
        gymnasium.register(
            id="rgfacl/HomicidalChauffeur-v0",
            entry_point="rgfacl.envs.chauffeur:HomicidalChauffeurEnv",
            vector_entry_point="rgfacl.envs.suite_vector:HomicidalChauffeurVectorEnv",
        )
    if "rgfacl/GuardingTerritory-v0" not in gymnasium.registry:
        # guarding a territory (docs/suite.md)
        gymnasium.register(
            id="rgfacl/GuardingTerritory-v0",
            entry_point="rgfacl.envs.territory:GuardingTerritoryEnv",
            vector_entry_point="rgfacl.envs.suite_vector:GuardingTerritoryVectorEnv",
        )


_register()
