"""Game 3 of the paper (both robots learn) as a PettingZoo ``ParallelEnv``, a thin class over the
Rust environment ``rgfacl._core.GameEnv`` (both robots steered by the agents: ``step_both``)."""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium import spaces
from gymnasium.utils import seeding
from numpy.typing import NDArray
from pettingzoo import ParallelEnv

from rgfacl import _core
from rgfacl._play import ConfigLike, game_config
from rgfacl.envs import _common

AGENTS = ("pursuer", "evader")
"""The agents of the parallel environment, in order."""


class PursuitEvasionParallelEnv(ParallelEnv[str, NDArray[np.float64], NDArray[np.float64]]):
    r"""
    ## Description

    Game 3 of the paper: the pursuer and the evader both learn, acting at the same instant every
    $T$. The game, its dynamics (Eq. 27), observation, reward and capture test are those of
    :class:`rgfacl.envs.PursuitEvasionEnv`, seen from each side.

    ## Agents

    ``"pursuer"`` and ``"evader"``. Both leave ``agents`` when the episode ends.

    ## Observation Spaces

    Each agent sees its own $(\delta_\kappa, \dot\delta_\kappa)$: the angle between its heading
    and the line of sight from the pursuer to the evader (Eq. 29, wrapped into $(-\pi, \pi]$; rad)
    and its rate (rad/s, 0 after a reset). ``Box([-pi, -pi/T], [pi, pi/T], float64)``.

    ## Action Spaces

    The agent's steering angle in rad: ``Box(-0.5, 0.5, (1,))`` for the pursuer, ``Box(-1, 1, (1,))``
    for the evader by default (the config's steering limits).

    ## Rewards

    The pursuer gets $r_t = (D_t - D_{t+1}) / ((V_p + V_e) T)$, the evader $-r_t$.

    ## Starting State

    As in :class:`rgfacl.envs.PursuitEvasionEnv`: the pursuer at its configured pose, the evader
    at ``options["evader_start"]`` or at a random start from the environment's generator (seeded
    by ``reset(seed=...)``).

    ## Episode End

    Both agents are terminated on capture ($d < d_c$, Eq. 33) and truncated after ``max_steps``
    steps (default 3000).

    ## Parameters

    ``max_steps`` (steps, default 3000), ``config`` (game constants), ``start_range`` (m, 10),
    ``min_start_distance`` (m, 2), ``render_mode`` (``None`` or ``"rgb_array"``).
    """

    metadata = {
        "name": "rgfacl_pursuit_evasion_v0",
        "render_modes": list(_common.RENDER_MODES),
        "render_fps": _common.RENDER_FPS,
        "is_parallelizable": True,
    }

    def __init__(
        self,
        max_steps: int | None = None,
        config: ConfigLike = None,
        start_range: float = _core.DEFAULT_START_RANGE,
        min_start_distance: float = _core.DEFAULT_MIN_START_DISTANCE,
        render_mode: str | None = None,
    ) -> None:
        paper = _core.PaperGame(3)
        self.config = game_config(config)
        steps = paper.episode_steps if max_steps is None else max_steps
        if isinstance(steps, bool) or not isinstance(steps, (int, np.integer)) or steps < 1:
            raise ValueError(f"max_steps must be a whole number >= 1, got {steps!r}")
        self.max_steps = int(steps)
        self.start_range, self.min_start_distance = _common.check_start_options(
            start_range, min_start_distance
        )
        # Rust's GameEnv: the start sampler, truncation and checks; both robots are agents, so
        # every step is step_both (the law named here is never used).
        self._env = _core.GameEnv(
            self.config, "classical", self.max_steps, self.start_range, self.min_start_distance
        )
        self.render_mode = _common.check_render_mode(render_mode)
        self.possible_agents = list(AGENTS)
        self.agents: list[str] = []
        low, high = _common.observation_bounds(self.config)
        self.observation_spaces = {
            a: spaces.Box(low, high, shape=(2,), dtype=np.float64) for a in AGENTS
        }
        limits = {"pursuer": self.config.pursuer_max_steer, "evader": self.config.evader_max_steer}
        self.action_spaces = {
            a: spaces.Box(-limits[a], limits[a], shape=(1,), dtype=np.float64) for a in AGENTS
        }
        self.np_random, _ = seeding.np_random(None)
        self._seeded = False
        self._trail_p: list[tuple[float, float]] = []
        self._trail_e: list[tuple[float, float]] = []

    def observation_space(self, agent: str) -> spaces.Box:
        return self.observation_spaces[agent]

    def action_space(self, agent: str) -> spaces.Box:
        return self.action_spaces[agent]

    def _observations(self) -> dict[str, NDArray[np.float64]]:
        return {a: self._env.observe(a) for a in AGENTS}

    def reset(
        self, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, NDArray[np.float64]], dict[str, dict[str, Any]]]:
        if seed is not None:
            self.np_random, _ = seeding.np_random(seed)
        if seed is not None or not self._seeded:
            # Rust draws the starts from numpy's stream: seeded with the same integer as
            # np_random, the same starts; unseeded, from np_random's own random entropy.
            self._env.seed(seed if seed is not None else int(self.np_random.integers(2**63)))
            self._seeded = True
        start = self._env.reset(_common.evader_start_option(options))
        self.agents = list(AGENTS)
        if self.render_mode is not None:
            self._trail_p = [self._env.pursuer[:2]]
            self._trail_e = [self._env.evader[:2]]
        info = {"distance": self._env.distance, "time": 0.0, "evader_start": start}
        return self._observations(), {a: dict(info) for a in AGENTS}

    def step(self, actions: dict[str, Any]) -> tuple[
        dict[str, NDArray[np.float64]],
        dict[str, float],
        dict[str, bool],
        dict[str, bool],
        dict[str, dict[str, Any]],
    ]:
        if not self.agents:
            raise ValueError("the episode is over: call reset() first")
        missing = [a for a in AGENTS if a not in actions]
        if missing:
            raise ValueError(f"actions are missing for {missing}")
        u = {a: _common.steering(actions[a], f"actions[{a!r}]") for a in AGENTS}
        captured, truncated, reward, distance, time, _ = self._env.step_both(
            u["pursuer"], u["evader"]
        )
        if self.render_mode is not None:
            self._trail_p.append(self._env.pursuer[:2])
            self._trail_e.append(self._env.evader[:2])
        obs = self._observations()
        rewards = {"pursuer": reward, "evader": -reward}
        terminations = {a: captured for a in AGENTS}
        truncations = {a: truncated for a in AGENTS}
        info = {"distance": distance, "time": time}
        infos = {a: dict(info) for a in AGENTS}
        if captured or truncated:
            self.agents = []
        return obs, rewards, terminations, truncations, infos

    def render(self) -> NDArray[np.uint8] | None:
        if self.render_mode is None:
            return None
        return _common.render_frame(
            self._trail_p,
            self._trail_e,
            self._env.pursuer,
            self._env.evader,
            self.config.capture_radius,
        )

    def close(self) -> None:
        pass
