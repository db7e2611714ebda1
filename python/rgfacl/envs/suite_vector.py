"""The suite's games as native Gymnasium vector environments: ``num_envs`` games of
``rgfacl/HomicidalChauffeur-v0`` (:class:`HomicidalChauffeurVectorEnv`, over
``rgfacl._core.ChauffeurVecGame``) or ``rgfacl/GuardingTerritory-v0``
(:class:`GuardingTerritoryVectorEnv`, over ``rgfacl._core.TerritoryVecGame``) advanced by one
call into Rust, the opponent's action computed there (``docs/suite.md``).

``gymnasium.make_vec(id, num_envs=N)`` returns them (their ``vector_entry_point``;
``vectorization_mode="sync"`` still gives Gymnasium's ``SyncVectorEnv`` over ``N`` single
environments, with the same results)."""

from __future__ import annotations

import math
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space
from numpy.typing import ArrayLike, NDArray

from rgfacl import _core
from rgfacl.envs.chauffeur import _EVADERS, _PURSUERS
from rgfacl.envs.territory import _DEFENDERS, _INVADERS
from rgfacl.envs.vector import _reset_mask, _seed_list, _whole

_StepResult = tuple[
    NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_], NDArray[np.bool_], dict[str, Any]
]


def _opponent(role: str, roles: tuple[str, str], opponents: dict[str, tuple[str, ...]],
              opponent: str | None) -> str:
    if role not in roles:
        raise ValueError(f"role must be {roles[0]!r} or {roles[1]!r}, got {role!r}")
    allowed = opponents[role]
    chosen = opponent if opponent is not None else allowed[0]
    if chosen not in allowed:
        raise ValueError(f"opponent for role {role!r} must be one of {allowed}, got {chosen!r}")
    return chosen


def _no_render(render_mode: str | None) -> None:
    if render_mode is not None:
        raise ValueError(
            f"render_mode must be None (the vector environment does not render), got {render_mode!r}"
        )


class _SuiteVectorEnv(gym.vector.VectorEnv[NDArray[np.float64], NDArray[np.float64], NDArray[Any]]):
    """What both suite vector environments share: spaces, seeds, the reset mask, ordering."""

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}
    render_mode = None

    def _spaces(self, n: int, obs_dim: int, action_bound: float) -> None:
        self.num_envs = n
        self.single_observation_space = spaces.Box(-np.inf, np.inf, shape=(obs_dim,), dtype=np.float64)
        self.single_action_space = spaces.Box(
            -action_bound, action_bound, shape=(1,), dtype=np.float64
        )
        self.observation_space = batch_space(self.single_observation_space, n)
        self.action_space = batch_space(self.single_action_space, n)
        self.metadata = dict(type(self).metadata)
        self._ones = np.ones(n, dtype=np.bool_)
        self._has_reset = False

    def _reset_args(
        self, seed: int | list[int | None] | None, options: dict[str, Any] | None
    ) -> tuple[list[int | None], NDArray[np.bool_]]:
        seeds = _seed_list(seed, self.num_envs)
        mask = _reset_mask({} if options is None else options, self.num_envs)
        self._has_reset = True
        return seeds, (self._ones.copy() if mask is None else mask.copy())

    def _check_reset(self) -> None:
        if not self._has_reset:
            # As gymnasium.make's OrderEnforcing does for the single environment.
            raise gym.error.ResetNeeded("Cannot call step() before calling reset()")

    def render(self) -> None:
        gym.logger.warn("the vector environment does not render")
        return None


class HomicidalChauffeurVectorEnv(_SuiteVectorEnv):
    r"""``num_envs`` homicidal-chauffeur games stepped together in Rust.

    Each game is one :class:`~rgfacl.envs.HomicidalChauffeurEnv`: the same observation (the
    evader in the car's frame), action, reward, termination at capture, truncation after
    ``config["max_steps"]`` samples, opponent (``"optimal"`` included) and random starts, and it
    takes the same arguments (``role``, ``opponent``, ``config``, ``start_distance``, ``level``)
    plus ``num_envs``. Seeded alike and given the same actions, it returns what Gymnasium's
    ``SyncVectorEnv`` over ``num_envs`` single environments returns, infos included:

    - ``reset(seed=s)`` seeds game ``i`` with ``s + i`` (a list gives one seed per game, ``None``
      keeps each game's stream); ``options["reset_mask"]`` (a bool array) resets only the games
      selected.
    - Autoreset is ``AutoresetMode.NEXT_STEP``: the step after a game's episode ends resets it,
      returning its first observation with reward 0, not terminated, not truncated; its action
      is ignored.
    - ``infos`` holds ``distance`` for every game (with its ``_distance`` mask).

    Actions are an array of shape ``(num_envs, 1)`` or ``(num_envs,)``, all finite (that of a
    game being reset too). ``step`` before the first ``reset`` raises
    ``gymnasium.error.ResetNeeded``. Rendering is not supported (``render_mode`` must be
    ``None``).
    """

    def __init__(
        self,
        num_envs: int = 1,
        role: str = "pursuer",
        opponent: str | None = None,
        config: dict[str, Any] | None = None,
        start_distance: tuple[float, float] = (1.0, 3.0),
        level: str | int = "ci",
        render_mode: str | None = None,
    ) -> None:
        n = _whole(num_envs, "num_envs")
        self.role = role
        self.opponent = _opponent(
            role, ("pursuer", "evader"), {"pursuer": _EVADERS, "evader": _PURSUERS}, opponent
        )
        try:
            lo, hi = (float(v) for v in start_distance)
        except (TypeError, ValueError):
            raise ValueError(
                f"start_distance must be two numbers (low, high), got {start_distance!r}"
            ) from None
        if not (math.isfinite(lo) and math.isfinite(hi) and 0.0 < lo <= hi):
            raise ValueError(f"start_distance must be 0 < low <= high, got {start_distance!r}")
        _no_render(render_mode)
        self.vec_game = _core.ChauffeurVecGame(
            n, role, self.opponent, config, (lo, hi), level
        )
        self.config = self.vec_game.config
        self._spaces(n, 2, 1.0 if role == "pursuer" else math.pi)

    def reset(
        self,
        *,
        seed: int | list[int | None] | None = None,
        options: dict[str, Any] | None = None,
    ) -> tuple[NDArray[np.float64], dict[str, Any]]:
        seeds, chosen = self._reset_args(seed, options)
        obs, distance = self.vec_game.reset(seeds, chosen.tolist())
        return obs, {"distance": np.where(chosen, distance, 0.0), "_distance": chosen}

    def step(self, actions: ArrayLike) -> _StepResult:
        self._check_reset()
        obs, reward, terminated, truncated, distance, _reset = self.vec_game.step(actions)
        infos = {"distance": distance, "_distance": self._ones.copy()}
        return obs, reward, terminated, truncated, infos


class GuardingTerritoryVectorEnv(_SuiteVectorEnv):
    r"""``num_envs`` games of guarding a territory stepped together in Rust.

    Each game is one :class:`~rgfacl.envs.GuardingTerritoryEnv`: the same observation
    $(x_d, y_d, x_i, y_i)$, action (a heading), reward, termination (capture or the territory
    reached), truncation, opponent (the closed-form optimal players included) and random
    starts, and it takes the same arguments (``role``, ``opponent``, ``config``) plus
    ``num_envs``. Seeded alike and given the same actions, it returns what Gymnasium's
    ``SyncVectorEnv`` over ``num_envs`` single environments returns, infos included: seeds,
    ``options["reset_mask"]`` and autoreset (``AutoresetMode.NEXT_STEP``) as
    :class:`HomicidalChauffeurVectorEnv`'s; ``infos`` holds ``payoff`` for every game and
    ``value`` (the closed-form value at the reset) for the games reset, each with its ``_key``
    mask.

    Actions are an array of shape ``(num_envs, 1)`` or ``(num_envs,)``, finite and within
    +-1e6 rad (that of a game being reset too).
    """

    def __init__(
        self,
        num_envs: int = 1,
        role: str = "defender",
        opponent: str | None = None,
        config: dict[str, Any] | None = None,
        render_mode: str | None = None,
    ) -> None:
        n = _whole(num_envs, "num_envs")
        self.role = role
        self.opponent = _opponent(
            role, ("defender", "invader"), {"defender": _INVADERS, "invader": _DEFENDERS}, opponent
        )
        _no_render(render_mode)
        self.vec_game = _core.TerritoryVecGame(n, role, self.opponent, config)
        self._spaces(n, 4, math.pi)

    def reset(
        self,
        *,
        seed: int | list[int | None] | None = None,
        options: dict[str, Any] | None = None,
    ) -> tuple[NDArray[np.float64], dict[str, Any]]:
        seeds, chosen = self._reset_args(seed, options)
        obs, payoff, value = self.vec_game.reset(seeds, chosen.tolist())
        infos: dict[str, Any] = {
            "payoff": np.where(chosen, payoff, 0.0),
            "_payoff": chosen,
            "value": np.where(chosen, value, 0.0),
            "_value": chosen.copy(),
        }
        return obs, infos

    def step(self, actions: ArrayLike) -> _StepResult:
        self._check_reset()
        obs, reward, terminated, truncated, payoff, reset, value = self.vec_game.step(actions)
        infos: dict[str, Any] = {"payoff": payoff, "_payoff": self._ones.copy()}
        if value is not None:
            infos["value"] = np.where(reset, value, 0.0)
            infos["_value"] = reset
        return obs, reward, terminated, truncated, infos
