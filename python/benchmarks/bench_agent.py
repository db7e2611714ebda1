"""Per-step overhead of rgfacl.FuzzyActorCritic's loop, without the environment's own cost.

    .venv/bin/python python/benchmarks/bench_agent.py [--steps 100000] [--n-mfs 9]

Prints microseconds per step (best of 3 repeats; the machine is shared, expect up to 2x noise):

1. `act` + `observe` called from a Python loop on precomputed observations (two Rust calls a
   step; `observe` learns and returns the next action): the cost of a hand-written loop.
2. The Rust episode loop (`learn`) on a do-nothing Python environment, minus that environment's
   own cost measured alone: what the library adds to each `env.step`.
3. For scale: Gymnasium's Pendulum-v1 `step` alone, and `learn` on it (with the angle transform).
"""

from __future__ import annotations

import argparse
import time
from typing import Any, Callable

import numpy as np

from rgfacl import FuzzyActorCritic


class NullEnv:
    """Two observations, one action, fixed 200-step episodes; does no work."""

    def __init__(self) -> None:
        import gymnasium as gym

        self.observation_space = gym.spaces.Box(-1.0, 1.0, shape=(2,))
        self.action_space = gym.spaces.Box(-1.0, 1.0, shape=(1,))
        self.obs = np.array([0.1, -0.2])
        self.t = 0

    def reset(self, *, seed: int | None = None, options: Any = None) -> tuple[np.ndarray, dict[str, Any]]:
        self.t = 0
        return self.obs, {}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        self.t += 1
        return self.obs, -0.5, False, self.t >= 200, {}


def best_of(f: Callable[[], float], repeats: int = 3) -> float:
    return min(f() for _ in range(repeats))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--steps", type=int, default=100_000)
    p.add_argument("--n-mfs", type=int, default=9)
    args = p.parse_args()
    n, h = args.steps, args.n_mfs
    episodes = max(1, n // 200)
    env = NullEnv()
    agent = FuzzyActorCritic(env, algo="rgfacl", n_mfs=h, premise_ratio=0.0003)
    core = agent.core
    obs = np.random.default_rng(0).uniform(-1, 1, size=(n + 1, 2))

    def python_loop() -> float:
        core.begin_episode()
        t = time.perf_counter()
        a: Any = core.act(obs[0])
        for i in range(1, n + 1):
            a = core.observe(-0.5, obs[i], False, False)
        t = time.perf_counter() - t
        del a
        return t / n * 1e6

    def null_env_alone() -> float:
        a = np.zeros(1)
        t = time.perf_counter()
        for _ in range(episodes):
            env.reset(seed=0)
            for _ in range(200):
                env.step(a)
        return (time.perf_counter() - t) / (episodes * 200) * 1e6

    def driver_null() -> float:
        t = time.perf_counter()
        agent.learn(total_episodes=episodes)
        return (time.perf_counter() - t) / (episodes * 200) * 1e6

    print(f"FIS: 2 inputs x {h} MFs = {h * h} rules (critic and one actor), RGFACL, {n} steps per measurement")
    py = best_of(python_loop)
    print(f"1. act + observe from a Python loop:            {py:6.2f} us/step")
    null = best_of(null_env_alone)
    drv = best_of(driver_null)
    print(f"2. Rust loop on a do-nothing Python env:        {drv:6.2f} us/step")
    print(f"   the do-nothing env alone:                    {null:6.2f} us/step")
    print(f"   overhead of the loop (2 minus env):          {drv - null:6.2f} us/step")
    try:
        import gymnasium as gym
    except ImportError:
        return
    genv = gym.make("Pendulum-v1")

    def pendulum_alone() -> float:
        a = np.zeros(1)
        genv.reset(seed=0)
        t = time.perf_counter()
        for _ in range(episodes):
            genv.reset(seed=0)
            for _ in range(200):
                genv.step(a)
        return (time.perf_counter() - t) / (episodes * 200) * 1e6

    pend = FuzzyActorCritic(
        genv, algo="rgfacl", n_mfs=h, obs_transform="pendulum_angle",
        obs_low=[-np.pi, -8.0], obs_high=[np.pi, 8.0], premise_ratio=0.0003,
    )

    def driver_pendulum() -> float:
        t = time.perf_counter()
        pend.learn(total_episodes=episodes)
        return (time.perf_counter() - t) / (episodes * 200) * 1e6

    pa = best_of(pendulum_alone)
    pd = best_of(driver_pendulum)
    print(f"3. Pendulum-v1 env.step alone:                  {pa:6.2f} us/step")
    print(f"   learn on Pendulum-v1 (angle transform):      {pd:6.2f} us/step")


if __name__ == "__main__":
    main()
