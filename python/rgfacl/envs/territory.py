"""Guarding a territory as a Gymnasium environment (``rgfacl/GuardingTerritory-v0``), a thin
class over the Rust game ``rgfacl._core.TerritoryGame`` (``docs/suite.md``)."""

from __future__ import annotations

import math
from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from rgfacl import _core

_INVADERS = ("optimal_invader", "straight", "flank")
_DEFENDERS = ("optimal_defender", "pure_pursuit", "guard")


class GuardingTerritoryEnv(gym.Env[NDArray[np.float64], NDArray[np.float64]]):
    r"""
    ## Description

    A defender and an invader with simple motion (Isaacs 1965, §8.5); the invader wants to get
    as close as possible to the territory (a disc), the defender to capture it as far from it as
    it can. The agent plays ``role`` (``"defender"`` or ``"invader"``), the other side
    ``opponent``: the closed-form optimal player (the default) or a fixed strategy.

    ## Observation Space

    ``Box(-inf, inf, shape=(4,), float64)``: $(x_d, y_d, x_i, y_i)$ about the territory's centre.

    ## Action Space

    ``Box(-pi, pi, shape=(1,))``: the agent's heading (rad).

    ## Reward

    The invader's progress toward the territory per $v_i T$ (in $[-1, 1]$), negated for the
    defender: the return is the change of the invader's distance to the territory.

    ## Starting State

    The invader 3-5 m from the territory's centre, the defender 1-3 m, bearings uniform.

    ## Episode End

    Terminated at capture or when the invader reaches the territory; truncated after
    ``config["max_steps"]`` samples. ``info["payoff"]`` is the invader's distance to the
    territory, ``info["value"]`` the closed-form value at the reset.
    """

    metadata: dict[str, Any] = {"render_modes": []}

    def __init__(
        self,
        role: str = "defender",
        opponent: str | None = None,
        config: dict[str, Any] | None = None,
    ) -> None:
        if role not in ("defender", "invader"):
            raise ValueError(f"role must be 'defender' or 'invader', got {role!r}")
        allowed = _INVADERS if role == "defender" else _DEFENDERS
        opponent = opponent if opponent is not None else allowed[0]
        if opponent not in allowed:
            raise ValueError(
                f"opponent for role {role!r} must be one of {allowed}, got {opponent!r}"
            )
        self._game = _core.TerritoryGame(config=config)
        self.role = role
        self.opponent = opponent
        self.observation_space = spaces.Box(-np.inf, np.inf, shape=(4,), dtype=np.float64)
        self.action_space = spaces.Box(-math.pi, math.pi, shape=(1,), dtype=np.float64)

    def _obs(self) -> NDArray[np.float64]:
        return np.array(self._game.observe(), dtype=np.float64)

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[NDArray[np.float64], dict[str, Any]]:
        super().reset(seed=seed)
        ri, ai = self.np_random.uniform(3.0, 5.0), self.np_random.uniform(-math.pi, math.pi)
        rd, ad = self.np_random.uniform(1.0, 3.0), self.np_random.uniform(-math.pi, math.pi)
        # rgfacl's own sin_cos, as the vector environment's (rgfacl.envs.suite_vector)
        self._game.reset_polar((float(rd), float(ad)), (float(ri), float(ai)))
        return self._obs(), {"payoff": self._game.payoff, "value": self._game.value()}

    def step(
        self, action: NDArray[np.float64]
    ) -> tuple[NDArray[np.float64], SupportsFloat, bool, bool, dict[str, Any]]:
        a = float(np.asarray(action, dtype=np.float64).reshape(-1)[0])
        if not math.isfinite(a):
            raise ValueError(f"action must be finite, got {a}")
        other = self._game.strategy_action(self.opponent)
        d, i = (a, other) if self.role == "defender" else (other, a)
        captured, reached, truncated, payoff, r = self._game.step(d, i)
        reward = r if self.role == "invader" else -r
        return self._obs(), float(reward), captured or reached, truncated, {"payoff": payoff}
