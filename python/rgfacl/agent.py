"""A fuzzy actor-critic agent for any Gymnasium environment with ``Box`` spaces.

:class:`FuzzyActorCritic` follows Stable-Baselines3's conventions where they fit::

    import gymnasium as gym
    from rgfacl import FuzzyActorCritic
    from rgfacl.agent import pendulum_angle

    env = gym.make("Pendulum-v1")
    agent = FuzzyActorCritic(env, algo="qlfis", n_mfs=9, obs_transform=pendulum_angle,
                             obs_low=[-3.1416, -8.0], obs_high=[3.1416, 8.0], reward_scale=1 / 16)
    agent.learn(total_episodes=1500, seed=0)
    action, _ = agent.predict(obs)          # noise-free, like SB3's predict(deterministic=True)
    agent.save("pendulum.json"); agent = FuzzyActorCritic.load("pendulum.json", env=env)

The learning itself (the fuzzy systems, the RGFACL / QLFIS / FACL updates, the episode loop) is
the Rust library's ``fuzzy_core::agent`` and ``fuzzy_core::episode``; this class only checks the
spaces, turns keyword arguments into the agent's JSON settings and keeps the environment. One
training step costs one ``env.step`` call plus one pass through Rust (see
``python/benchmarks/bench_agent.py`` for the overhead).

Differences from SB3:

- ``learn`` counts **episodes** (``total_episodes``), since the learners' schedules are per
  episode; it returns ``self`` and keeps the curves in :attr:`FuzzyActorCritic.history`.
- ``predict`` always returns the noise-free action (``deterministic`` is accepted and must be
  ``True``); the second element of the pair is always ``None`` (no recurrent state).
- ``save`` writes one JSON file (every float exact), not a zip; the environment is not saved.
"""

from __future__ import annotations

import json
import math
import os
from typing import Any, Callable, Mapping

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rgfacl import _core
from rgfacl._core import Agent, Fis

__all__ = ["FuzzyActorCritic", "TRANSFORMS", "pendulum_angle"]

ALGORITHMS = ("rgfacl", "qlfis", "facl")

#: Validation seeds used by ``learn(eval_every=...)`` start here (``eval_seed`` changes it);
#: keep test seeds elsewhere. Rust owns the value (``fuzzy_core::episode::DEFAULT_EVAL_SEED``).
DEFAULT_EVAL_SEED: int = _core.DEFAULT_EVAL_SEED


def pendulum_angle(obs: NDArray[Any]) -> NDArray[np.float64]:
    """Pendulum-v1's ``(cos th, sin th, thdot)`` as ``(th, thdot)`` with ``th`` in ``[-pi, pi]``
    (0 upright)."""
    return np.array([math.atan2(float(obs[1]), float(obs[0])), float(obs[2])])


TRANSFORMS: dict[str, Callable[[NDArray[Any]], NDArray[np.float64]]] = {
    "pendulum_angle": pendulum_angle,
}
"""Observation transforms that ``save`` can store by name."""


def _box(space: Any, name: str) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    from gymnasium import spaces

    if not isinstance(space, spaces.Box):
        raise ValueError(
            f"{name} must be a gymnasium.spaces.Box, got {type(space).__name__} "
            f"({space}); discrete spaces are not supported"
        )
    low = np.asarray(space.low, dtype=np.float64)
    high = np.asarray(space.high, dtype=np.float64)
    if low.ndim != 1:
        raise ValueError(f"{name} must be a 1-D Box, got shape {low.shape}")
    return low, high


def _schedule(name: str, value: Any) -> Any:
    """A float is a constant schedule; a dict is passed as is (``{"kind": "exponential", ...}``)."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return {"kind": "constant", "value": float(value)}
    if isinstance(value, Mapping):
        return dict(value)
    raise ValueError(f"config[{name!r}] must be a number or a schedule dict, got {value!r}")


def _check_max_steps(max_steps: Any) -> None:
    if max_steps is None:
        return
    if isinstance(max_steps, bool) or not isinstance(max_steps, (int, np.integer)) or max_steps < 1:
        raise ValueError(f"max_steps must be None or a whole number >= 1, got {max_steps!r}")


_LEARNER_KEYS = ("gamma", "alpha", "beta", "sigma_n", "trace_lambda", "actor_rule")


def _config_json(
    config: Mapping[str, Any] | None,
    n_mfs: int,
    input_scale: float,
    reward_scale: float,
    premise_ratio: float,
    noise_scale: ArrayLike | None,
) -> str:
    learner: dict[str, Any] = {}
    for key, value in dict(config or {}).items():
        if key not in _LEARNER_KEYS:
            raise ValueError(
                f"config has an unknown key {key!r}; expected some of {', '.join(_LEARNER_KEYS)}"
            )
        learner[key] = _schedule(key, value) if key in ("alpha", "beta", "sigma_n") else value
    if isinstance(n_mfs, bool) or not isinstance(n_mfs, (int, np.integer)) or n_mfs < 1:
        raise ValueError(f"n_mfs must be a whole number >= 1, got {n_mfs!r}")
    out: dict[str, Any] = {
        "learner": learner,
        "n_mfs": int(n_mfs),
        "input_scale": float(input_scale),
        "reward_scale": float(reward_scale),
        "premise_ratio": float(premise_ratio),
    }
    if noise_scale is not None:
        out["noise_scale"] = [float(v) for v in np.asarray(noise_scale, dtype=np.float64).ravel()]
    for key in ("input_scale", "reward_scale", "premise_ratio"):
        if not math.isfinite(out[key]):
            raise ValueError(f"{key} = {out[key]} is not finite")
    for key, value in [*((f"config[{k!r}]", v) for k, v in learner.items()),
                       ("noise_scale", out.get("noise_scale"))]:
        _check_finite(key, value)
    return json.dumps(out, allow_nan=False)


def _check_finite(name: str, value: Any) -> None:
    """Raise ValueError naming ``name`` if ``value`` holds a NaN or infinite number."""
    if isinstance(value, Mapping):
        for k, v in value.items():
            _check_finite(f"{name}[{k!r}]", v)
    elif isinstance(value, (list, tuple)):
        for i, v in enumerate(value):
            _check_finite(f"{name}[{i}]", v)
    elif isinstance(value, (float, np.floating)) and not math.isfinite(value):
        raise ValueError(f"{name} = {value} is not finite")


class FuzzyActorCritic:
    """RGFACL, QLFIS or FACL on a Gymnasium environment with ``Box`` observation and action
    spaces.

    Parameters
    ----------
    env:
        The environment (``reset(seed=)``, ``step(action)``, ``observation_space``,
        ``action_space``). May be ``None`` when ``observation_space`` and ``action_space`` ranges
        are all given explicitly (``obs_low``/``obs_high`` and ``act_low``/``act_high``).
    algo:
        ``"rgfacl"`` (residual-gradient critic), ``"qlfis"`` (direct gradient) or ``"facl"``
        (direct gradient, consequents only).
    n_mfs:
        Gaussian membership functions per observation component; the FIS have ``n_mfs**n``
        rules.
    obs_low, obs_high:
        The observation range the MF grid covers, one value per component (after
        ``obs_transform``). Default: the observation space's bounds, which must then be finite.
    act_low, act_high:
        Action bounds; default the action space's.
    config:
        Learner settings: ``gamma``, ``alpha`` (critic consequent rate), ``beta`` (actor
        consequent rate), ``sigma_n`` (exploration, in units of ``noise_scale``),
        ``trace_lambda``, ``actor_rule`` (``"gradient"`` or ``"sign"``). Rates and ``sigma_n``
        are numbers (constant) or per-episode schedule dicts such as
        ``{"kind": "exponential", "start": 0.5, "decay": 0.999, "min": 0.05}``. Keys left out
        take the agent defaults: ``gamma=0.95``, ``alpha=0.5``, ``beta=0.1``, ``sigma_n=0.5``,
        ``trace_lambda=0``, ``actor_rule="gradient"``.
    obs_transform:
        ``None``, a callable applied to every observation, or the name of one in
        :data:`TRANSFORMS` (``"pendulum_angle"``). Only named transforms survive ``save``.
    reward_scale:
        Factor on the reward the learner sees (returns are reported unscaled).
    input_scale:
        Observations are mapped to ``[-input_scale, input_scale]``; larger values make premise
        (mean and width) steps smaller relative to the MF spacing.
    premise_ratio:
        Premise learning rates as a fraction of the consequent rates (0 freezes premises). Keep
        it small: at 0.05 no learner solved Pendulum-v1 (see ``docs/gymnasium.md``).
    noise_scale:
        Exploration per action component in action units per unit of ``sigma_n``; default half
        the width of each action range.
    seed:
        Seed of the exploration noise (``learn(seed=...)`` reseeds it).
    """

    def __init__(
        self,
        env: Any,
        algo: str = "rgfacl",
        n_mfs: int = 7,
        obs_low: ArrayLike | None = None,
        obs_high: ArrayLike | None = None,
        config: Mapping[str, Any] | None = None,
        obs_transform: str | Callable[[NDArray[Any]], ArrayLike] | None = None,
        reward_scale: float = 1.0,
        input_scale: float = 1.0,
        premise_ratio: float = 1e-3,
        noise_scale: ArrayLike | None = None,
        act_low: ArrayLike | None = None,
        act_high: ArrayLike | None = None,
        seed: int = 0,
    ) -> None:
        if algo not in ALGORITHMS:
            raise ValueError(f"algo must be one of {', '.join(ALGORITHMS)}, got {algo!r}")
        self.env = env
        self.algo = algo
        self._transform_name: str | None = None
        if isinstance(obs_transform, str):
            if obs_transform not in TRANSFORMS:
                raise ValueError(
                    f"obs_transform {obs_transform!r} is unknown; named ones: {', '.join(TRANSFORMS)}"
                )
            self._transform_name = obs_transform
            obs_transform = TRANSFORMS[obs_transform]
        elif obs_transform is not None:
            if not callable(obs_transform):
                raise ValueError("obs_transform must be None, a callable or a name")
            for name, fn in TRANSFORMS.items():
                if fn is obs_transform:
                    self._transform_name = name
        self.obs_transform = obs_transform
        a_low, a_high = self._act_range(env, act_low, act_high)
        o_low, o_high = self._obs_range(env, obs_low, obs_high)
        cfg = _config_json(config, n_mfs, input_scale, reward_scale, premise_ratio, noise_scale)
        self._core = Agent(algo, o_low, o_high, a_low, a_high, config=cfg, seed=seed)
        self.history: dict[str, Any] = {}

    # -- spaces ---------------------------------------------------------------------------
    def _obs_range(
        self, env: Any, low: ArrayLike | None, high: ArrayLike | None
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        if (low is None) != (high is None):
            raise ValueError("give both obs_low and obs_high, or neither")
        if env is not None:
            space_low, space_high = _box(env.observation_space, "observation_space")
        if low is None or high is None:
            if env is None:
                raise ValueError("obs_low and obs_high are needed without an env")
            if self.obs_transform is not None:
                raise ValueError(
                    "with obs_transform, give obs_low and obs_high for the transformed observation"
                )
            bad = [i for i in range(space_low.size) if not (np.isfinite(space_low[i]) and np.isfinite(space_high[i]))]
            if bad:
                raise ValueError(
                    f"observation_space has infinite bounds in component(s) {bad}; "
                    "give explicit obs_low and obs_high"
                )
            return space_low, space_high
        lo = np.asarray(low, dtype=np.float64)
        hi = np.asarray(high, dtype=np.float64)
        if lo.shape != hi.shape or lo.ndim != 1:
            raise ValueError(
                f"obs_low and obs_high must be 1-D of one length, got shapes {lo.shape} and {hi.shape}"
            )
        if env is not None and self.obs_transform is None and lo.size != space_low.size:
            raise ValueError(
                f"obs_low has length {lo.size}, the observation space has {space_low.size} components"
            )
        bad = [i for i in range(lo.size) if not (np.isfinite(lo[i]) and np.isfinite(hi[i]) and lo[i] < hi[i])]
        if bad:
            i = bad[0]
            raise ValueError(
                f"obs_low/obs_high component {i}: ({lo[i]}, {hi[i]}) must be finite with low < high"
            )
        return lo, hi

    @staticmethod
    def _act_range(
        env: Any, low: ArrayLike | None, high: ArrayLike | None
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        if low is not None and high is not None:
            return np.asarray(low, dtype=np.float64), np.asarray(high, dtype=np.float64)
        if env is None:
            raise ValueError("act_low and act_high are needed without an env")
        a_low, a_high = _box(env.action_space, "action_space")
        if not (np.all(np.isfinite(a_low)) and np.all(np.isfinite(a_high))):
            raise ValueError("action_space must have finite bounds (or give act_low and act_high)")
        return (
            a_low if low is None else np.asarray(low, dtype=np.float64),
            a_high if high is None else np.asarray(high, dtype=np.float64),
        )

    def _env(self, env: Any) -> Any:
        env = self.env if env is None else env
        if env is None:
            raise ValueError("no environment: pass env= here or to the constructor")
        return env

    # -- SB3-like API -----------------------------------------------------------------------
    def learn(
        self,
        total_episodes: int,
        seed: int | None = None,
        callback: Callable[[dict[str, Any]], bool | None] | None = None,
        eval_every: int = 0,
        eval_episodes: int = _core.DEFAULT_EVAL_EPISODES,
        keep_best: bool = False,
        eval_seed: int = DEFAULT_EVAL_SEED,
        max_steps: int | None = None,
        env: Any = None,
    ) -> FuzzyActorCritic:
        """Train for ``total_episodes`` episodes; returns ``self``.

        ``seed`` reseeds the exploration noise and fixes the training reset seeds (same seed,
        same settings: bit-identical parameters). ``callback(progress)`` gets a dict (``episode``,
        ``return``, ``steps``, ``terminated``, ``eval_mean``) after each episode; returning
        ``False`` stops training. Every ``eval_every`` episodes the noise-free policy is run on
        the validation seeds ``eval_seed, ..., eval_seed + eval_episodes - 1``; with ``keep_best``
        the best evaluated parameters are restored at the end. ``max_steps`` truncates episodes
        of environments without a time limit. Curves land in :attr:`history`.
        """
        for name, v in (("eval_every", eval_every), ("eval_episodes", eval_episodes)):
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 0:
                raise ValueError(f"{name} must be a whole number >= 0, got {v!r}")
        if eval_every and eval_episodes < 1:
            raise ValueError("eval_episodes must be >= 1 when eval_every > 0")
        if callback is not None and not callable(callback):
            raise ValueError("callback must be callable or None")
        _check_max_steps(max_steps)
        seeds = range(int(eval_seed), int(eval_seed) + int(eval_episodes))
        out = self._core.learn(
            self._env(env),
            total_episodes,
            seed=seed,
            callback=callback,
            eval_every=int(eval_every),
            eval_seeds=seeds,
            keep_best=bool(keep_best),
            max_steps=max_steps,
            obs_transform=self.obs_transform,
        )
        self.history = out
        return self

    def predict(
        self,
        observation: ArrayLike,
        state: Any = None,
        episode_start: Any = None,
        deterministic: bool = True,
    ) -> tuple[NDArray[np.float64], None]:
        """The noise-free action for ``observation`` (raw, before ``obs_transform``), clipped to
        the action bounds, as SB3's ``(action, state)`` pair with ``state`` always ``None``. A
        batch of observations (one per row) gives one action per row."""
        if not deterministic:
            raise ValueError("predict is noise-free only: deterministic must be True")
        obs = np.asarray(observation, dtype=np.float64)
        if self.obs_transform is not None:
            if obs.ndim == 2:
                obs = np.array([np.asarray(self.obs_transform(o), dtype=np.float64) for o in obs])
            else:
                obs = np.asarray(self.obs_transform(obs), dtype=np.float64)
        return self._core.predict(obs), None

    def evaluate(
        self, n_episodes: int = 100, seed: int = 0, env: Any = None, max_steps: int | None = None
    ) -> NDArray[np.float64]:
        """Noise-free returns from the reset seeds ``seed, ..., seed + n_episodes - 1``."""
        if isinstance(n_episodes, bool) or not isinstance(n_episodes, (int, np.integer)) or n_episodes < 1:
            raise ValueError(f"n_episodes must be a whole number >= 1, got {n_episodes!r}")
        _check_max_steps(max_steps)
        return self._core.evaluate(
            self._env(env),
            range(int(seed), int(seed) + int(n_episodes)),
            max_steps=max_steps,
            obs_transform=self.obs_transform,
        )

    # -- trained systems ------------------------------------------------------------------
    @property
    def actors(self) -> list[Fis]:
        """One actor :class:`~rgfacl.Fis` per action component, over (transformed) observations
        in their own units (so ``to_fll`` and ``evaluate`` work on them directly; outputs are
        not clipped)."""
        return self._core.actors

    @property
    def actor(self) -> Fis:
        """The first (for a 1-D action, the only) actor."""
        return self._core.actors[0]

    @property
    def critic(self) -> Fis:
        """The critic :class:`~rgfacl.Fis` over (transformed) observations, in scaled-reward units."""
        return self._core.critic

    @property
    def core(self) -> Agent:
        """The native agent (``act`` / ``observe`` for a hand-written loop)."""
        return self._core

    @property
    def num_episodes(self) -> int:
        """Training episodes so far."""
        return self._core.episodes

    def params(self) -> NDArray[np.float64]:
        """All parameters (critic, then actors) as one vector, for exact comparisons."""
        return self._core.params()

    # -- persistence ----------------------------------------------------------------------
    def _state(self) -> dict[str, Any]:
        if self.obs_transform is not None and self._transform_name is None:
            raise ValueError(
                "this agent's obs_transform is an unnamed callable; it cannot be saved "
                "(use a name from rgfacl.agent.TRANSFORMS, or save agent.core.to_json())"
            )
        return {
            "format": "rgfacl.FuzzyActorCritic/1",
            "algo": self.algo,
            "obs_transform": self._transform_name,
            "agent": json.loads(self._core.to_json()),
        }

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the agent (spec, parameters, episode count, noise position) as JSON."""
        text = json.dumps(self._state())
        # Atomically: a temporary file next to `path`, then a rename, so a failed save never
        # leaves a half-written file in place of an earlier one.
        path = os.fspath(path)
        tmp = f"{path}.tmp-{os.getpid()}"
        try:
            with open(tmp, "w", encoding="utf-8") as f:
                f.write(text)
            os.replace(tmp, path)
        finally:
            if os.path.exists(tmp):
                os.remove(tmp)

    @classmethod
    def _from_state(cls, state: Mapping[str, Any], env: Any) -> FuzzyActorCritic:
        if not isinstance(state, Mapping) or state.get("format") != "rgfacl.FuzzyActorCritic/1":
            raise ValueError("not a saved rgfacl.FuzzyActorCritic (missing or unknown format)")
        for key in ("algo", "agent"):
            if key not in state:
                raise ValueError(f"saved agent has no {key!r} entry")
        self = cls.__new__(cls)
        self.env = env
        self.algo = str(state["algo"])
        name = state.get("obs_transform")
        if name is not None and name not in TRANSFORMS:
            raise ValueError(f"saved obs_transform {name!r} is unknown")
        self._transform_name = name
        self.obs_transform = None if name is None else TRANSFORMS[name]
        self._core = Agent.from_json(json.dumps(state["agent"]))
        self.history = {}
        return self

    @classmethod
    def load(cls, path: str | os.PathLike[str], env: Any = None) -> FuzzyActorCritic:
        """Read an agent written by :meth:`save`; ``env`` is attached for further training."""
        with open(path, encoding="utf-8") as f:
            try:
                state = json.load(f)
            except json.JSONDecodeError as e:
                raise ValueError(f"{path}: not JSON ({e})") from None
        return cls._from_state(state, env)

    def __getstate__(self) -> dict[str, Any]:
        # The environment is not pickled (like SB3's save); reattach it with `agent.env = env`.
        return self._state()

    def __setstate__(self, state: dict[str, Any]) -> None:
        other = type(self)._from_state(state, None)
        self.__dict__.update(other.__dict__)

    def __repr__(self) -> str:
        return f"FuzzyActorCritic({self._core!r})"

