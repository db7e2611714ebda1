"""``rgfacl/PursuitEvasion-v0`` as a native Gymnasium vector environment: ``num_envs`` games
advanced by one call into Rust (``rgfacl._core.VecGame``) instead of one Python call per game.

``gymnasium.make_vec("rgfacl/PursuitEvasion-v0", num_envs=N)`` returns it (its
``vector_entry_point``; ``vectorization_mode="sync"`` still gives Gymnasium's ``SyncVectorEnv``
over ``N`` copies of :class:`~rgfacl.envs.PursuitEvasionEnv`, with the same results)."""

from __future__ import annotations

import operator
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space
from numpy.typing import ArrayLike, NDArray

from rgfacl import _core
from rgfacl._play import ConfigLike, game_config
from rgfacl.envs import _common


def _whole(value: object, name: str) -> int:
    if isinstance(value, bool):
        raise ValueError(f"{name} must be a whole number >= 1, got {value!r}")
    try:
        v = operator.index(value)  # type: ignore[arg-type]
    except TypeError:
        raise ValueError(f"{name} must be a whole number >= 1, got {value!r}") from None
    if v < 1:
        raise ValueError(f"{name} must be a whole number >= 1, got {v}")
    return v


def _seed_list(seed: int | list[int | None] | None, n: int) -> list[int | None]:
    """Per-env seeds as Gymnasium's vector environments derive them: ``None`` for all, an int
    ``s`` gives ``s, s + 1, ..., s + n - 1``, a list gives one per env."""
    if seed is None:
        return [None] * n
    if isinstance(seed, (int, np.integer)) and not isinstance(seed, bool):
        seeds: list[Any] = [int(seed) + i for i in range(n)]
    elif isinstance(seed, (list, tuple)):
        seeds = list(seed)
    else:
        raise ValueError(
            f"seed must be None, a whole number >= 0 or a list of num_envs = {n} of them, got {seed!r}"
        )
    if len(seeds) != n:
        raise ValueError(f"seed must be a list of num_envs = {n} seeds, got {len(seeds)}")
    out: list[int | None] = []
    for i, s in enumerate(seeds):
        if s is None:
            out.append(None)
            continue
        if isinstance(s, bool) or not isinstance(s, (int, np.integer)) or s < 0:
            raise ValueError(f"seed[{i}] must be None or a whole number >= 0, got {s!r}")
        out.append(int(s))
    return out


def _reset_mask(options: dict[str, Any], n: int) -> NDArray[np.bool_] | None:
    if "reset_mask" not in options:
        return None
    mask = options["reset_mask"]
    if not isinstance(mask, np.ndarray) or mask.dtype != np.bool_ or mask.shape != (n,):
        shape = getattr(mask, "shape", None)
        dtype = getattr(mask, "dtype", type(mask).__name__)
        raise ValueError(
            f'options["reset_mask"] must be a numpy bool array of shape ({n},), '
            f"got {dtype} with shape {shape}"
        )
    if not mask.any():
        raise ValueError('options["reset_mask"] must select at least one environment')
    return mask


def _start_array(starts: NDArray[np.float64], mask: NDArray[np.bool_]) -> NDArray[np.object_]:
    out = np.full(len(mask), None, dtype=object)
    for i in np.flatnonzero(mask):
        out[i] = (float(starts[i, 0]), float(starts[i, 1]))
    return out


class PursuitEvasionVectorEnv(
    gym.vector.VectorEnv[NDArray[np.float64], NDArray[np.float64], NDArray[Any]]
):
    r"""``num_envs`` pursuit-evasion games stepped together in Rust.

    Each game is one :class:`~rgfacl.envs.PursuitEvasionEnv`: the same observation
    $(\delta_p, \dot\delta_p)$, action (the pursuer's steering), reward, termination on capture,
    truncation after ``max_steps`` steps, evader strategy and random starts, and it takes the same
    arguments (``game``, ``evader``, ``max_steps``, ``config``, ``start_range``,
    ``min_start_distance``) plus ``num_envs``. Seeded alike and given the same actions, it
    returns what Gymnasium's ``SyncVectorEnv`` over ``num_envs`` single environments returns,
    infos included:

    - ``reset(seed=s)`` seeds game ``i`` with ``s + i`` (a list gives one seed per game, ``None``
      keeps each game's stream); ``options["evader_start"]`` puts every evader there,
      ``options["reset_mask"]`` (a bool array) resets only the games selected.
    - Autoreset is ``AutoresetMode.NEXT_STEP``: the step after a game's episode ends resets it,
      returning its first observation with reward 0, not terminated, not truncated; its action
      is ignored.
    - ``infos`` holds ``distance`` and ``time`` for every game, ``evader_action`` for the games
      stepped and ``evader_start`` for the games reset, each with its ``_key`` mask.

    Actions are an array of shape ``(num_envs, 1)`` (the batched action space) or
    ``(num_envs,)``, float32 or float64, all finite (that of a game being reset too). Every call
    returns fresh arrays. ``step`` before the first ``reset`` raises
    ``gymnasium.error.ResetNeeded``. Rendering is not supported (``render_mode`` must be
    ``None``).
    """

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(
        self,
        num_envs: int = 1,
        game: int = 2,
        evader: str | None = None,
        max_steps: int | None = None,
        config: ConfigLike = None,
        start_range: float = _core.DEFAULT_START_RANGE,
        min_start_distance: float = _core.DEFAULT_MIN_START_DISTANCE,
        render_mode: str | None = None,
    ) -> None:
        n = _whole(num_envs, "num_envs")
        paper = _core.PaperGame(game)
        self.config = game_config(config)
        self.game_number = paper.number
        if evader == "optimal":
            raise ValueError(
                'evader="optimal" is not available in the vector environment (its games step '
                "fixed evader laws in Rust); use rgfacl.envs.PursuitEvasionEnv (gymnasium.make)"
            )
        self.evader_strategy = _core.Strategy(paper.evader_strategy if evader is None else evader)
        steps = paper.episode_steps if max_steps is None else max_steps
        if isinstance(steps, bool) or not isinstance(steps, (int, np.integer)) or steps < 1:
            raise ValueError(f"max_steps must be a whole number >= 1, got {steps!r}")
        self.max_steps = int(steps)
        self.start_range, self.min_start_distance = _common.check_start_options(
            start_range, min_start_distance
        )
        if render_mode is not None:
            raise ValueError(
                f"render_mode must be None (the vector environment does not render), got {render_mode!r}"
            )
        self.render_mode = None

        self.vec_game = _core.VecGame(
            n,
            self.config,
            self.evader_strategy.name,
            self.max_steps,
            self.start_range,
            self.min_start_distance,
        )
        self.num_envs = n
        low, high = _common.observation_bounds(self.config)
        self.single_observation_space = spaces.Box(low, high, shape=(2,), dtype=np.float64)
        u = self.config.pursuer_max_steer
        self.single_action_space = spaces.Box(-u, u, shape=(1,), dtype=np.float64)
        self.observation_space = batch_space(self.single_observation_space, n)
        self.action_space = batch_space(self.single_action_space, n)
        self.metadata = dict(type(self).metadata)
        self._ones = np.ones(n, dtype=np.bool_)
        self._has_reset = False

    def reset(
        self,
        *,
        seed: int | list[int | None] | None = None,
        options: dict[str, Any] | None = None,
    ) -> tuple[NDArray[np.float64], dict[str, Any]]:
        seeds = _seed_list(seed, self.num_envs)
        options = {} if options is None else options
        mask = _reset_mask(options, self.num_envs)
        start = _common.evader_start_option(options)
        obs, distance, starts = self.vec_game.reset(
            seeds, start, None if mask is None else mask.tolist()
        )
        self._has_reset = True
        chosen = self._ones.copy() if mask is None else mask.copy()
        infos: dict[str, Any] = {
            "distance": np.where(chosen, distance, 0.0),
            "_distance": chosen,
            "time": np.zeros(self.num_envs),
            "_time": chosen.copy(),
            "evader_start": _start_array(starts, chosen),
            "_evader_start": chosen.copy(),
        }
        return obs, infos

    def step(
        self, actions: ArrayLike
    ) -> tuple[
        NDArray[np.float64],
        NDArray[np.float64],
        NDArray[np.bool_],
        NDArray[np.bool_],
        dict[str, Any],
    ]:
        if not self._has_reset:
            # As gymnasium.make's OrderEnforcing does for the single environment.
            raise gym.error.ResetNeeded("Cannot call step() before calling reset()")
        obs, reward, terminated, truncated, distance, time, u_e, reset, starts = (
            self.vec_game.step(actions)
        )
        infos: dict[str, Any] = {
            "distance": distance,
            "_distance": self._ones.copy(),
            "time": time,
            "_time": self._ones.copy(),
        }
        if starts is None:
            infos["evader_action"] = u_e
            infos["_evader_action"] = self._ones.copy()
        else:
            stepped = ~reset
            if stepped.any():
                infos["evader_action"] = u_e
                infos["_evader_action"] = stepped
            infos["evader_start"] = _start_array(starts, reset)
            infos["_evader_start"] = reset
        return obs, reward, terminated, truncated, infos

    def render(self) -> None:
        gym.logger.warn("the vector environment does not render; use PursuitEvasionEnv")
        return None
