"""Time one game step three ways, in one run (not part of the tests):

1. ``env.step`` of ``gymnasium.make("rgfacl/PursuitEvasion-v0")`` (wrappers, the Rust evader
   strategy, a fresh observation array, the info dict);
2. the raw binding ``rgfacl._core.Game.step(u_p, u_e)``;
3. a pure-Python implementation of the same step (Eq. 27 for both cars, wrap, distance, deltas,
   rates, reward), checked against the binding first.

Run from the repository root after ``bash scripts/python_tests.sh`` (which builds the wheel):

    .venv/bin/python python/benchmarks/bench_step.py [--steps N] [--repeats R]

Prints the best of R repeats of N steps, per step.
"""

from __future__ import annotations

import argparse
import math
import time

import gymnasium as gym
import numpy as np

import rgfacl
from rgfacl import _core

PI, TAU = math.pi, 2 * math.pi


def wrap(a: float) -> float:
    if -PI < a <= PI:
        return a
    r = math.fmod(a + PI, TAU)
    if r < 0:
        r += TAU
    r -= PI
    return r + TAU if r <= -PI else r


class PyGame:
    """The pe-sim game step, written in plain Python for comparison (paper defaults)."""

    def __init__(self, evader_start: tuple[float, float]) -> None:
        self.vp, self.lp, self.up = 2.0, 0.3, 0.5
        self.ve, self.le, self.ue = 1.0, 0.3, 1.0
        self.dt, self.dc = 0.05, 0.1
        self.scale = 1.0 / ((self.vp + self.ve) * self.dt)
        self.p = [0.0, 0.0, 0.0]
        self.e = [evader_start[0], evader_start[1], 0.0]
        self.steps = 0
        self.delta_dot = [0.0, 0.0]
        self._geometry()

    def _geometry(self) -> None:
        dx, dy = self.e[0] - self.p[0], self.e[1] - self.p[1]
        self.distance = math.sqrt(dx * dx + dy * dy)
        los = math.atan2(dy, dx)
        self.delta = [wrap(los - self.p[2]), wrap(los - self.e[2])]

    @staticmethod
    def _car(s: list[float], steer: float, v: float, length: float, umax: float, dt: float) -> list[float]:
        u = min(max(steer, -umax), umax)
        return [s[0] + dt * v * math.cos(s[2]), s[1] + dt * v * math.sin(s[2]),
                wrap(s[2] + dt * v / length * math.tan(u))]

    def step(self, u_p: float, u_e: float) -> tuple[bool, float, float]:
        before = self.distance
        self.p = self._car(self.p, u_p, self.vp, self.lp, self.up, self.dt)
        self.e = self._car(self.e, u_e, self.ve, self.le, self.ue, self.dt)
        self.steps += 1
        old = self.delta
        self._geometry()
        self.delta_dot = [wrap(self.delta[0] - old[0]) / self.dt, wrap(self.delta[1] - old[1]) / self.dt]
        captured = self.distance < self.dc
        return captured, self.distance, (before - self.distance) * self.scale


def check_same(steps: int = 2000) -> float:
    """Largest difference between the Python and the Rust game over `steps` random steps."""
    rng = np.random.default_rng(0)
    rust, py = _core.Game(None, (-9.0, 7.0)), PyGame((-9.0, 7.0))
    worst = 0.0
    for u_p, u_e in rng.uniform(-1.2, 1.2, (steps, 2)):
        a, b = rust.step(float(u_p), float(u_e)), py.step(float(u_p), float(u_e))
        worst = max(worst, abs(a[1] - b[1]), abs(a[2] - b[2]))
        worst = max(worst, *(abs(r - q) for r, q in zip(rust.pursuer + rust.evader, py.p + py.e)))
        assert a[0] == b[0]
    return worst


def best_ns(fn, steps: int, repeats: int) -> float:
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter_ns()
        fn(steps)
        best = min(best, (time.perf_counter_ns() - t0) / steps)
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=200_000)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    start = (50.0, 50.0)  # far enough that circling cars never meet

    env = gym.make(rgfacl.ENV_ID, game=2, max_steps=10**9)
    env.reset(seed=0, options={"evader_start": start})
    action = np.array([0.3])

    def run_env(n: int) -> None:
        step = env.step
        for _ in range(n):
            step(action)

    game = _core.Game(None, start)

    def run_raw(n: int) -> None:
        step = game.step
        for _ in range(n):
            step(0.3, -0.7)

    def run_raw_observe(n: int) -> None:
        step, observe = game.step, game.observe
        for _ in range(n):
            step(0.3, -0.7)
            observe("pursuer")

    pygame = PyGame(start)

    def run_py(n: int) -> None:
        step = pygame.step
        for _ in range(n):
            step(0.3, -0.7)

    worst = check_same()
    print(f"pure-Python step vs Rust step over 2000 random steps: largest difference {worst:.3g}")
    print(f"best of {args.repeats} x {args.steps} steps, per step:")
    results = [
        ("gymnasium.make(...).step(action)", best_ns(run_env, args.steps // 4, args.repeats)),
        ("_core.Game.step(u_p, u_e)", best_ns(run_raw, args.steps, args.repeats)),
        ("_core.Game.step + observe('pursuer')", best_ns(run_raw_observe, args.steps, args.repeats)),
        ("pure-Python step", best_ns(run_py, args.steps, args.repeats)),
    ]
    for name, ns in results:
        print(f"  {name:40s} {ns:9.0f} ns  ({ns / 1000:.3f} us)")


if __name__ == "__main__":
    main()
