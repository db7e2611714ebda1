"""Isaacs' homicidal chauffeur as a Gymnasium environment (``rgfacl/HomicidalChauffeur-v0``), a
thin class over the Rust game ``rgfacl._core.ChauffeurGame`` (``docs/suite.md``)."""

from __future__ import annotations

import math
from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from rgfacl import _core

_EVADERS = ("radial", "swerve", "optimal")
_PURSUERS = ("pure_pursuit", "optimal")


class HomicidalChauffeurEnv(gym.Env[NDArray[np.float64], NDArray[np.float64]]):
    r"""
    ## Description

    A car of speed $v_p$ and smallest turning radius $R$ against a holonomic evader of speed
    $v_e < v_p$ (Isaacs 1965); capture when the distance is at most $l$. The agent plays
    ``role`` (``"pursuer"``: the car, or ``"evader"``), the other side ``opponent``: a fixed
    strategy (``"radial"`` or ``"swerve"`` for the evader, ``"pure_pursuit"`` for the car) or
    ``"optimal"``, the lookahead player on the value grid of ``level`` (``"ci"``, the default, or
    ``0``; solved on first use, once per process).

    ## Observation Space

    ``Box(-inf, inf, shape=(2,), float64)``: the evader in the car's frame $(x, y)$ (m), $x$ along
    the car's heading, $y$ to its left.

    ## Action Space

    ``Box(-1, 1, shape=(1,))`` for the car (its turn command $u$, turn rate $u v_p / R$);
    ``Box(-pi, pi, shape=(1,))`` for the evader (its heading relative to the car's, rad).

    ## Reward

    The closing distance $(D_t - D_{t+1}) / ((v_p + v_e) T) \in [-1, 1]$ for the car, its
    negative for the evader.

    ## Starting State

    The car at the origin heading along $x$; the evader at a distance uniform in
    ``start_distance`` (default 1-3 m) and a bearing uniform on the circle.

    ## Episode End

    Terminated at capture; truncated after ``config["max_steps"]`` samples (default 2000).

    ## Arguments

    ``role``, ``opponent``, ``config`` (a dict of ``pursuer_speed``, ``turn_radius``,
    ``evader_speed``, ``capture_radius``, ``dt``, ``max_steps``; defaults Merz's normalised units
    $v_p = R = 1$, $\gamma = \beta = 0.5$, $T = 0.05$ s), ``start_distance``.
    """

    metadata: dict[str, Any] = {"render_modes": []}

    def __init__(
        self,
        role: str = "pursuer",
        opponent: str | None = None,
        config: dict[str, Any] | None = None,
        start_distance: tuple[float, float] = (1.0, 3.0),
        level: str | int = "ci",
    ) -> None:
        if role not in ("pursuer", "evader"):
            raise ValueError(f"role must be 'pursuer' or 'evader', got {role!r}")
        allowed = _EVADERS if role == "pursuer" else _PURSUERS
        opponent = opponent if opponent is not None else allowed[0]
        if opponent not in allowed:
            raise ValueError(
                f"opponent for role {role!r} must be one of {allowed}, got {opponent!r}"
            )
        lo, hi = (float(v) for v in start_distance)
        if not (math.isfinite(lo) and math.isfinite(hi) and 0.0 < lo <= hi):
            raise ValueError(f"start_distance must be 0 < low <= high, got {start_distance!r}")
        self._game = _core.ChauffeurGame(config=config)
        if lo <= self._game.config["capture_radius"]:
            raise ValueError("start_distance must start beyond the capture radius")
        self.role = role
        self.opponent = opponent
        self._level = level
        if opponent == "optimal":
            # Solve (or fetch) the grid now: a bad level or a slow solve shows here, not mid-episode.
            self._game.optimal_action("evader" if role == "pursuer" else "pursuer", level)
        self._start = (lo, hi)
        self.observation_space = spaces.Box(-np.inf, np.inf, shape=(2,), dtype=np.float64)
        a = 1.0 if role == "pursuer" else math.pi
        self.action_space = spaces.Box(-a, a, shape=(1,), dtype=np.float64)

    def _other(self, side: str) -> float:
        if self.opponent == "optimal":
            return float(self._game.optimal_action(side, self._level))
        return float(self._game.strategy_action(self.opponent))

    def _obs(self) -> NDArray[np.float64]:
        return np.array(self._game.observe(), dtype=np.float64)

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[NDArray[np.float64], dict[str, Any]]:
        super().reset(seed=seed)
        d = float(self.np_random.uniform(*self._start))
        b = float(self.np_random.uniform(-math.pi, math.pi))
        self._game.reset_polar(d, b)  # rgfacl's own sin_cos, as the vector environment's
        return self._obs(), {"distance": self._game.distance}

    def step(
        self, action: NDArray[np.float64]
    ) -> tuple[NDArray[np.float64], SupportsFloat, bool, bool, dict[str, Any]]:
        a = float(np.asarray(action, dtype=np.float64).reshape(-1)[0])
        if not math.isfinite(a):
            raise ValueError(f"action must be finite, got {a}")
        if self.role == "pursuer":
            u, phi = a, self._other("evader")
        else:
            u = self._other("pursuer")
            phi = self._game.pursuer[2] + max(-math.pi, min(math.pi, a))
        captured, truncated, distance, r = self._game.step(u, phi)
        reward = r if self.role == "pursuer" else -r
        return self._obs(), float(reward), captured, truncated, {"distance": distance}
