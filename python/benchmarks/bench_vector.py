"""Env-steps per second of the native vector environment against Gymnasium's SyncVectorEnv over
single environments, in one run (not part of the tests):

1. ``gymnasium.make_vec("rgfacl/PursuitEvasion-v0", num_envs=N,
   vectorization_mode="vector_entry_point")`` -- rgfacl.envs.PursuitEvasionVectorEnv, all N games
   stepped by one call into Rust;
2. ``gymnasium.make_vec(..., vectorization_mode="sync")`` -- N copies of the single environment
   in Gymnasium's SyncVectorEnv.

Both run the paper's game 2 (intelligent evader, 3000-step episodes, random starts, autoreset)
from the same seed with the same uniformly random actions, generated before timing. One
env-step is one game advanced by one sample, so a vector step of N games counts N.

Run from the repository root after ``bash scripts/python_tests.sh`` (which builds the wheel):

    .venv/bin/python python/benchmarks/bench_vector.py [--sizes 64 1024] [--steps S] [--repeats R]

Prints, for each N, the best of R repeats of S vector steps (the native env gets ``--native-steps``
per repeat, default 10 x S, as it is much faster), and the ratio. The repeats of the two
alternate, so that both see the same load.
"""

from __future__ import annotations

import argparse
import math
import time
import warnings
from typing import Any

import gymnasium as gym
import numpy as np

import rgfacl


def make(n: int, mode: str) -> Any:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return gym.make_vec(rgfacl.ENV_ID, num_envs=n, vectorization_mode=mode, game=2)


def run_seconds(env: Any, actions: np.ndarray, seed: int) -> float:
    """Wall time of ``len(actions)`` vector steps after ``reset(seed=seed)``."""
    env.reset(seed=seed)
    step = env.step
    t0 = time.perf_counter()
    for a in actions:
        step(a)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[64, 1024])
    ap.add_argument("--steps", type=int, default=200, help="vector steps per SyncVectorEnv repeat")
    ap.add_argument("--native-steps", type=int, default=None, help="per native repeat (10 x steps)")
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    native_steps = args.native_steps or 10 * args.steps
    print(f"rgfacl {rgfacl.__version__}, gymnasium {gym.__version__}, numpy {np.__version__}")
    print(f"game 2, random actions; best of {args.repeats} repeats; env-steps/s")
    print(f"{'N':>6} {'native vector env':>18} {'SyncVectorEnv':>14} {'ratio':>7}")
    for n in args.sizes:
        rng = np.random.default_rng(n)
        native, sync = make(n, "vector_entry_point"), make(n, "sync")
        u = native.single_action_space.high[0]
        a_native = rng.uniform(-u, u, size=(native_steps, n, 1))
        a_sync = a_native[: args.steps]
        # Repeats alternate between the two so that both see the same load on a shared machine.
        t_native = t_sync = math.inf
        for r in range(args.repeats):
            t_native = min(t_native, run_seconds(native, a_native, r))
            t_sync = min(t_sync, run_seconds(sync, a_sync, r))
        fast, slow = native_steps * n / t_native, args.steps * n / t_sync
        print(f"{n:>6} {fast:>18,.0f} {slow:>14,.0f} {fast / slow:>6.0f}x")
        native.close()
        sync.close()


if __name__ == "__main__":
    main()
