"""The pursuit-evasion game of Awheda & Schwartz (2017) as a Gymnasium environment
(``rgfacl/PursuitEvasion-v0``), a thin class over the Rust environment ``rgfacl._core.GameEnv``
(the start sampler, truncation and checks of every environment here)."""

from __future__ import annotations

import json
import math
from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from rgfacl import _core
from rgfacl._play import ConfigLike, game_config
from rgfacl.envs import _common


class PursuitEvasionEnv(gym.Env[NDArray[np.float64], NDArray[np.float64]]):
    r"""
    ## Description

    A fast car-like pursuer tries to come within the capture radius of a slower but more
    manoeuvrable car-like evader (Section 4 of the paper, Fig. 2). The agent steers the pursuer;
    the evader follows a fixed strategy computed in Rust: the *simple* evader of Eq. (30) (game
    1), the *intelligent* evader of Eqs. (30)-(32) that turns sharply once the pursuer is within
    its turning radius (game 2), the *classical* law of Eqs. (28)-(29) (game 3's baseline), or
    the *optimal* evader (``evader="optimal"``: lookahead on the game's lower-value grid,
    :class:`rgfacl.OptimalPlayer`). Both cars move at constant speed and choose only a
    steering angle.

    ## Observation Space

    ``Box(low=[-pi, -pi/T], high=[pi, pi/T], shape=(2,), dtype=float64)``: the pursuer's angle
    difference to the line of sight and its rate,

    | index | observation | unit | range |
    |---|---|---|---|
    | 0 | $\delta_p = \operatorname{wrap}(\operatorname{atan2}(y_e - y_p, x_e - x_p) - \theta_p)$ (Eq. 29) | rad | $(-\pi, \pi]$ |
    | 1 | $\dot\delta_p = \operatorname{wrap}(\delta_{p,t} - \delta_{p,t-1}) / T$, 0 after a reset | rad/s | $(-\pi/T, \pi/T]$ |

    ## Action Space

    ``Box(low=-u_p_max, high=u_p_max, shape=(1,), dtype=float64)``: the pursuer's steering
    angle $u_p$ in rad ($u_{p\max} = 0.5$ by default). Values outside are clamped by the game.

    ## Dynamics

    Both cars follow Eq. (27), one explicit Euler step of $T$ each from the same instant:

    $$ \dot x_\kappa = V_\kappa \cos\theta_\kappa, \quad
       \dot y_\kappa = V_\kappa \sin\theta_\kappa, \quad
       \dot\theta_\kappa = \frac{V_\kappa}{L_\kappa}\tan u_\kappa . $$

    ## Reward

    The closing distance in the step over its largest possible value,
    $r_t = (D_t - D_{t+1}) / ((V_p + V_e) T) \in [-1, 1]$ (or, with ``reward = "sparse"`` in the
    config, 1 on the capturing step and 0 otherwise), exactly as the Rust game computes it.

    ## Starting State

    The pursuer at its configured pose ($(0, 0)$, heading 0); the evader with heading 0 at
    ``options["evader_start"]`` if given to ``reset``, otherwise at a point drawn uniformly from
    the square $[-R, R]^2$ (``start_range`` $R$), redrawn while closer than
    ``min_start_distance`` to the pursuer. The drawing is Rust's (``rgfacl._core.GameEnv``, the
    one sampler of every environment here) from numpy's stream: ``reset(seed=s)`` draws exactly
    what ``np.random.default_rng(s).uniform(-R, R, size=2)`` would, as ``np_random`` seeded with
    ``s`` did before.

    ## Episode End

    ``terminated`` on capture, $d = \sqrt{(x_e - x_p)^2 + (y_e - y_p)^2} < d_c$ (Eq. 33);
    ``truncated`` when ``max_steps`` steps have been taken without capture.

    ## Parameters

    | argument | default | unit | meaning |
    |---|---|---|---|
    | ``game`` | 2 | | the paper's game, 1, 2 or 3: sets the evader's strategy and ``max_steps`` |
    | ``evader`` | by game | | ``"simple"``, ``"intelligent"``, ``"classical"`` or ``"optimal"`` |
    | ``optimal_level`` | 0 | | the optimal evader's grid: 0, 1, 2 (18 m) or ``"ci"`` (3 m); solved on first use (minutes at 0), then cached |
    | ``max_steps`` | 600 (game 1), 3000 | steps | episode length |
    | ``config`` | the paper's | | game constants (anything ``rgfacl.game_config`` accepts): $V_p = 2$ m/s, $L_p = 0.3$ m, $u_{p\max} = 0.5$ rad, $V_e = 1$ m/s, $L_e = 0.3$ m, $u_{e\max} = 1$ rad, $T = 0.05$ s, $d_c = 0.1$ m |
    | ``start_range`` | 10 | m | half-width $R$ of the square of random evader starts |
    | ``min_start_distance`` | 2 | m | smallest random start distance |
    | ``render_mode`` | None | | ``"rgb_array"``: ``render()`` returns the arena as an RGB image |

    ``info`` holds ``distance`` (m), ``time`` (s) and ``evader_action`` (rad).

    With ``evader="optimal"`` every start must be within the grid's ``r_max`` of the pursuer:
    the constructor raises ``ValueError`` when the square of random starts reaches beyond it,
    and ``reset`` when ``options["evader_start"]`` does. Beyond ``r_max`` mid-episode the
    evader reads the grid's far-field extension.

    ## Version History

    * v0: first version.
    """

    metadata = {"render_modes": list(_common.RENDER_MODES), "render_fps": _common.RENDER_FPS}

    def __init__(
        self,
        game: int = 2,
        evader: str | None = None,
        max_steps: int | None = None,
        config: ConfigLike = None,
        start_range: float = _core.DEFAULT_START_RANGE,
        min_start_distance: float = _core.DEFAULT_MIN_START_DISTANCE,
        render_mode: str | None = None,
        optimal_level: int | str = 0,
    ) -> None:
        paper = _core.PaperGame(game)
        self.config = game_config(config)
        self.game_number = paper.number
        self.evader_strategy: _core.Strategy | _core.OptimalPlayer
        # Everything that can be checked is, before an optimal evader's grid is solved.
        steps = paper.episode_steps if max_steps is None else max_steps
        if isinstance(steps, bool) or not isinstance(steps, (int, np.integer)) or steps < 1:
            raise ValueError(f"max_steps must be a whole number >= 1, got {steps!r}")
        self.max_steps = int(steps)
        start_range, min_start_distance = _common.check_start_options(
            start_range, min_start_distance
        )
        self.render_mode = _common.check_render_mode(render_mode)
        if evader == "optimal":
            pose = json.loads(self.config.to_json())["pursuer"]
            px, py = pose["x"], pose["y"]
            r = start_range
            farthest = max(math.hypot(sx * r - px, sy * r - py) for sx in (-1, 1) for sy in (-1, 1))
            _core.OptimalPlayer.check_level_distance(
                "evader", optimal_level, farthest,
                f"start_range = {r} (random starts up to {farthest:.3f} m away)",
            )
            self.evader_strategy = _core.OptimalPlayer(
                "evader", level=optimal_level, config=self.config
            )
        else:
            self.evader_strategy = _core.Strategy(paper.evader_strategy if evader is None else evader)
            if not self.evader_strategy.supports("evader"):  # every strategy does today
                raise ValueError(f"strategy {self.evader_strategy.name!r} cannot steer the evader")
        # The environment itself (start sampler, truncation, checks) is Rust's GameEnv; an
        # optimal evader is steered here and handed in (step_both), the laws step in Rust.
        law = paper.evader_strategy if isinstance(self.evader_strategy, _core.OptimalPlayer) \
            else self.evader_strategy.name
        self._env = _core.GameEnv(
            self.config, law, self.max_steps, start_range, min_start_distance
        )
        self.start_range, self.min_start_distance = start_range, min_start_distance

        low, high = _common.observation_bounds(self.config)
        self.observation_space = spaces.Box(low, high, shape=(2,), dtype=np.float64)
        u = self.config.pursuer_max_steer
        self.action_space = spaces.Box(-u, u, shape=(1,), dtype=np.float64)

        self._pursuer_xy = self._env.pursuer[:2]
        self._seeded = False
        if isinstance(self.evader_strategy, _core.OptimalPlayer):
            px, py = self._pursuer_xy
            r = self.start_range
            farthest = max(math.hypot(sx * r - px, sy * r - py) for sx in (-1, 1) for sy in (-1, 1))
            self.evader_strategy.check_distance(
                farthest, f"start_range = {r} (random starts up to {farthest:.3f} m away)"
            )
        self._trail_p: list[tuple[float, float]] = []
        self._trail_e: list[tuple[float, float]] = []

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[NDArray[np.float64], dict[str, Any]]:
        super().reset(seed=seed)
        if seed is not None or not self._seeded:
            # Rust draws the starts from numpy's stream: seeded with the same integer as
            # np_random, the same starts; unseeded, from np_random's own random entropy.
            self._env.seed(seed if seed is not None else int(self.np_random.integers(2**63)))
            self._seeded = True
        start = _common.evader_start_option(options)
        if start is not None and isinstance(self.evader_strategy, _core.OptimalPlayer):
            d = math.hypot(start[0] - self._pursuer_xy[0], start[1] - self._pursuer_xy[1])
            self.evader_strategy.check_distance(d, f"the evader start ({start[0]}, {start[1]})")
        start = self._env.reset(start)
        if self.render_mode is not None:
            self._trail_p = [self._env.pursuer[:2]]
            self._trail_e = [self._env.evader[:2]]
        info = {"distance": self._env.distance, "time": 0.0, "evader_start": start}
        return self._env.observe("pursuer"), info

    def step(
        self, action: NDArray[np.float64] | SupportsFloat
    ) -> tuple[NDArray[np.float64], float, bool, bool, dict[str, Any]]:
        u_p = _common.steering(action)
        if isinstance(self.evader_strategy, _core.OptimalPlayer):
            u_e = self.evader_strategy.steer(self._env.game)
            captured, truncated, reward, distance, time, _ = self._env.step_both(u_p, u_e)
        else:
            captured, truncated, reward, distance, time, u_e = self._env.step(u_p)
        if self.render_mode is not None:
            self._trail_p.append(self._env.pursuer[:2])
            self._trail_e.append(self._env.evader[:2])
        info = {"distance": distance, "time": time, "evader_action": u_e}
        return self._env.observe("pursuer"), reward, captured, truncated, info

    @property
    def game(self) -> _core.Game:
        """A copy of the game now (poses, distance, observations)."""
        return self._env.game

    def render(self) -> NDArray[np.uint8] | None:
        if self.render_mode is None:
            gym.logger.warn(
                "render() called without a render_mode; "
                'make the env with render_mode="rgb_array"'
            )
            return None
        return _common.render_frame(
            self._trail_p,
            self._trail_e,
            self._env.pursuer,
            self._env.evader,
            self.config.capture_radius,
        )
