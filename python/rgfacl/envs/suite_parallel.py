"""The suite's games with both sides learning, as PettingZoo ``ParallelEnv`` s, thin classes over
the Rust games ``rgfacl._core.ChauffeurGame`` and ``rgfacl._core.TerritoryGame``
(``docs/suite.md``)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from gymnasium import spaces
from gymnasium.utils import seeding
from numpy.typing import NDArray
from pettingzoo import ParallelEnv

from rgfacl import _core


class _SuiteParallel(ParallelEnv[str, NDArray[np.float64], NDArray[np.float64]]):
    """What both games share: two agents acting at the same instant, leaving ``agents`` at the
    episode's end, zero-sum rewards."""

    metadata: dict[str, Any] = {"render_modes": [], "name": "rgfacl_suite_v0"}
    possible_agents: list[str]

    def __init__(self) -> None:
        self.agents: list[str] = []
        self._rng, _ = seeding.np_random(None)

    def observation_space(self, agent: str) -> spaces.Box:
        return self._obs_spaces[agent]

    def action_space(self, agent: str) -> spaces.Box:
        return self._act_spaces[agent]

    def _seed(self, seed: int | None) -> None:
        if seed is not None:
            self._rng, _ = seeding.np_random(seed)

    def _actions(self, actions: dict[str, Any]) -> list[float]:
        out = []
        for agent in self.possible_agents:
            if agent not in actions:
                raise ValueError(f"an action for {agent!r} is missing")
            a = float(np.asarray(actions[agent], dtype=np.float64).reshape(-1)[0])
            if not math.isfinite(a):
                raise ValueError(f"{agent}'s action must be finite, got {a}")
            out.append(a)
        return out


class HomicidalChauffeurParallelEnv(_SuiteParallel):
    r"""
    Isaacs' homicidal chauffeur with both sides learning. Agents ``"pursuer"`` (the car: its turn
    command in $[-1, 1]$) and ``"evader"`` (its heading relative to the car's, in $[-\pi, \pi]$);
    both observe the reduced state $(x, y)$, the evader in the car's frame. Rewards: the closing
    distance for the car, its negative for the evader. Terminated at capture, truncated after
    ``config["max_steps"]``. Starts as :class:`rgfacl.envs.HomicidalChauffeurEnv`.
    """

    possible_agents = ["pursuer", "evader"]

    def __init__(self, config: dict[str, Any] | None = None,
                 start_distance: tuple[float, float] = (1.0, 3.0)) -> None:
        super().__init__()
        self._game = _core.ChauffeurGame(config=config)
        lo, hi = (float(v) for v in start_distance)
        if not (math.isfinite(lo) and math.isfinite(hi)
                and self._game.config["capture_radius"] < lo <= hi):
            raise ValueError(f"start_distance must be l < low <= high, got {start_distance!r}")
        self._start = (lo, hi)
        box = spaces.Box(-np.inf, np.inf, shape=(2,), dtype=np.float64)
        self._obs_spaces = {"pursuer": box, "evader": box}
        self._act_spaces = {
            "pursuer": spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float64),
            "evader": spaces.Box(-math.pi, math.pi, shape=(1,), dtype=np.float64),
        }

    def _obs(self) -> dict[str, NDArray[np.float64]]:
        o = np.array(self._game.observe(), dtype=np.float64)
        return {"pursuer": o, "evader": o.copy()}

    def reset(self, seed: int | None = None, options: dict[str, Any] | None = None):
        self._seed(seed)
        d = float(self._rng.uniform(*self._start))
        b = float(self._rng.uniform(-math.pi, math.pi))
        self._game.reset_polar(d, b)  # rgfacl's own sin_cos, as the vector environment's
        self.agents = list(self.possible_agents)
        return self._obs(), {a: {} for a in self.agents}

    def step(self, actions: dict[str, Any]):
        u, psi = self._actions(actions)
        phi = self._game.pursuer[2] + max(-math.pi, min(math.pi, psi))
        captured, truncated, distance, r = self._game.step(u, phi)
        obs = self._obs()
        rewards = {"pursuer": float(r), "evader": float(-r)}
        term = {a: captured for a in self.possible_agents}
        trunc = {a: truncated for a in self.possible_agents}
        infos = {a: {"distance": distance} for a in self.possible_agents}
        if captured or truncated:
            self.agents = []
        return obs, rewards, term, trunc, infos


class GuardingTerritoryParallelEnv(_SuiteParallel):
    r"""
    Guarding a territory with both sides learning. Agents ``"defender"`` and ``"invader"``, each
    acting by its heading in $[-\pi, \pi]$ and observing $(x_d, y_d, x_i, y_i)$ about the
    territory's centre. Rewards: the invader's progress toward the territory, negated for the
    defender. Terminated at capture or when the invader gets in, truncated after
    ``config["max_steps"]``. Starts as :class:`rgfacl.envs.GuardingTerritoryEnv`.
    """

    possible_agents = ["defender", "invader"]

    def __init__(self, config: dict[str, Any] | None = None) -> None:
        super().__init__()
        self._game = _core.TerritoryGame(config=config)
        box = spaces.Box(-np.inf, np.inf, shape=(4,), dtype=np.float64)
        act = spaces.Box(-math.pi, math.pi, shape=(1,), dtype=np.float64)
        self._obs_spaces = {"defender": box, "invader": box}
        self._act_spaces = {"defender": act, "invader": act}

    def _obs(self) -> dict[str, NDArray[np.float64]]:
        o = np.array(self._game.observe(), dtype=np.float64)
        return {"defender": o, "invader": o.copy()}

    def reset(self, seed: int | None = None, options: dict[str, Any] | None = None):
        self._seed(seed)
        ri, ai = self._rng.uniform(3.0, 5.0), self._rng.uniform(-math.pi, math.pi)
        rd, ad = self._rng.uniform(1.0, 3.0), self._rng.uniform(-math.pi, math.pi)
        # rgfacl's own sin_cos, as the vector environment's
        self._game.reset_polar((float(rd), float(ad)), (float(ri), float(ai)))
        self.agents = list(self.possible_agents)
        value = self._game.value()
        return self._obs(), {a: {"value": value} for a in self.agents}

    def step(self, actions: dict[str, Any]):
        d, i = self._actions(actions)
        captured, reached, truncated, payoff, r = self._game.step(d, i)
        obs = self._obs()
        rewards = {"defender": float(-r), "invader": float(r)}
        done = captured or reached
        term = {a: done for a in self.possible_agents}
        trunc = {a: truncated for a in self.possible_agents}
        infos = {a: {"payoff": payoff} for a in self.possible_agents}
        if done or truncated:
            self.agents = []
        return obs, rewards, term, trunc, infos
