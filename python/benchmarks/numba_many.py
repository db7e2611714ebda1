"""Many training trials at once in numba, timed side by side with the Rust scalar and lockstep
trainers (issue 29, item 3; not part of the tests or CI).

The numba side is ``numba_peer.py``'s RGFACL step (game 2, the intelligent evader, the exact
arc model, the residual-gradient critic, Eq. 82's actor; its ``train_run``, reused as it is)
written for many trials the way a numba user would: one ``@njit(parallel=True,
fastmath=False)`` function runs ``prange`` over the trials, each trial's whole run (all its
episodes, restarting on capture or after 3000 steps) in its own compiled call with its own
parameter rows and its own ``np.random`` seed. A second form, ``lockstep``, keeps the trials'
states in arrays over trials (structure of arrays, trials innermost) and advances all trials
one step at a time inside one ``@njit`` function, as a user chasing SIMD would; it runs on one
thread. Both are timed per core: ``numba.set_num_threads(1)`` for the ``prange`` form (and, for
reference, the pool's full width).

The Rust side is ``cargo run --release -p rgfacl-experiment --example lockstep_steps``:
``TRIALS`` whole training trials of game 2 (RGFACL, the library's defaults), one thread, one
trial after another (``scalar``, ``train_trial``) or in lockstep (``k4``, ``k8``), ns per
trial-step over all the trial-steps played; and the ``train_steps`` example (the bare scalar
step loop of issue 18). The figures are ns per trial-step on one core, numba and Rust
alternating round by round (the machine is shared and noisy; the script prints every round and
the range).

Usage, from the repository root::

    python3 -m venv .venv-numba && .venv-numba/bin/pip install numba numpy
    cargo build --release -p rgfacl-experiment --example lockstep_steps --example train_steps
    .venv-numba/bin/python python/benchmarks/numba_many.py [--trials 8] [--steps 200000]
        [--rust-trials 16] [--rust-episodes 4] [--rounds 5]

Measured on 2026-12-18 (numba 0.68.1, numpy 2.4.6, CPython 3.11.7; the shared 2-core AVX-512
machine at a load of 1-4 from other builds), 5 rounds with the defaults, ns per trial-step on
one core: numba ``prange`` (1 thread) 490-523 (median 496), numba arrays over trials 487-572
(497), Rust scalar 302-315 (308), Rust K=4 261-341 (290), Rust K=8 248-306 (266), the bare
``train_steps`` loop 307-317 (313); numba ``prange`` / Rust K=8 1.65-2.00 per round (median
1.94), Rust scalar / K=8 1.03-1.23 (median 1.16). The goals (K=8 >= 5x numba, >= 4x scalar)
are not met.
"""

from __future__ import annotations

import argparse
import math
import os
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import numpy as np  # noqa: E402
import numba  # noqa: E402
from numba import njit, prange  # noqa: E402

from numba_peer import (  # noqa: E402
    EPISODE_STEPS,
    NOISE_RNG,
    START,
    grid_params,
    hyper,
    train_run,
    wrap,
)

ROOT = Path(__file__).resolve().parents[2]


@njit(parallel=True, fastmath=False, cache=False)
def train_many(actors, critics, hp, n_steps, start_x, start_y, episode_steps, seeds, sums):
    """``train_run`` for every trial (row) in parallel: n_steps steps each."""
    empty1 = np.empty(0)
    empty2 = np.empty((0, 6))
    noise = np.zeros(1)
    for i in prange(actors.shape[0]):
        s, _ = train_run(actors[i], critics[i], hp, n_steps, start_x, start_y, episode_steps,
                         NOISE_RNG, noise, seeds[i], empty1, empty1, empty2)
        sums[i] = s


@njit(fastmath=False, cache=False)
def fis_lanes(p, x0, x1, z, g, mu, w, acc):
    """The 2x3 FIS at T inputs at once, parameters p[21, T] (trials innermost); outputs in
    z[T], gradients in g[21, T]."""
    n = p.shape[1]
    for i in range(n):
        for inp in range(2):
            emax = -np.inf
            xi = x0[i] if inp == 0 else x1[i]
            for a in range(3):
                j = 3 * inp + a
                d = (xi - p[j, i]) / p[6 + j, i]
                mu[j, i] = -(d * d)
                emax = max(emax, mu[j, i])
            for a in range(3):
                j = 3 * inp + a
                mu[j, i] = mu[j, i] - emax
    for j in range(6):
        for i in range(n):
            mu[j, i] = np.exp(mu[j, i])
    for i in range(n):
        s = 0.0
        for a in range(3):
            for b in range(3):
                w[3 * a + b, i] = mu[a, i] * mu[3 + b, i]
                s += w[3 * a + b, i]
        zz = 0.0
        for r in range(9):
            phi = w[r, i] / s
            g[12 + r, i] = phi
            zz += phi * p[12 + r, i]
        z[i] = zz
        for j in range(6):
            acc[j, i] = 0.0
        for a in range(3):
            for b in range(3):
                c = (p[12 + 3 * a + b, i] - zz) * w[3 * a + b, i] / s
                acc[a, i] += c
                acc[3 + b, i] += c
        for j in range(6):
            xj = x0[i] if j < 3 else x1[i]
            dx = xj - p[j, i]
            sg = p[6 + j, i]
            t = 2.0 * dx / (sg * sg) * acc[j, i]
            g[j, i] = t
            g[6 + j, i] = t * dx / sg


@njit(fastmath=False, cache=False)
def train_lockstep(actor, critic, hp, n_steps, start_x, start_y, episode_steps, seed):
    """All trials (columns of actor[21, T], critic[21, T]) advanced one step at a time, state
    in arrays over trials. Returns the sum of the TD errors."""
    np.random.seed(seed)
    v_p, l_p, umax_p = hp[0], hp[1], hp[2]
    v_e, l_e, umax_e = hp[3], hp[4], hp[5]
    dt, d_c, d_bar, r_scale, gamma = hp[6], hp[7], hp[8], hp[9], hp[10]
    a0, ad, amin, b0, bd, bmin, s0, sd, smin, floor = (
        hp[11], hp[12], hp[13], hp[14], hp[15], hp[16], hp[17], hp[18], hp[19], hp[20])
    n = actor.shape[1]
    g_a = np.empty((21, n))
    g_now = np.empty((21, n))
    g_next = np.empty((21, n))
    mu = np.empty((6, n))
    w = np.empty((9, n))
    acc = np.empty((6, n))
    u = np.empty(n)
    v = np.empty(n)
    v_next = np.empty(n)
    s0v = np.empty(n)
    s1v = np.empty(n)
    n0 = np.empty(n)
    n1 = np.empty(n)
    episode = np.zeros(n, np.int64)
    steps = np.zeros(n, np.int64)
    xp = np.zeros(n)
    yp = np.zeros(n)
    thp = np.zeros(n)
    xe = np.full(n, start_x)
    ye = np.full(n, start_y)
    the = np.zeros(n)
    dist = np.empty(n)
    delta_p = np.empty(n)
    delta_e = np.empty(n)
    u_c = np.empty(n)
    captured = np.zeros(n, np.bool_)
    r = np.empty(n)
    for i in range(n):
        dx, dy = xe[i] - xp[i], ye[i] - yp[i]
        dist[i] = math.sqrt(dx * dx + dy * dy)
        los = math.atan2(dy, dx)
        delta_p[i], delta_e[i] = wrap(los - thp[i]), wrap(los - the[i])
        s0v[i], s1v[i] = delta_p[i], 0.0
    travel_p, turn_p = dt * v_p, (dt * v_p) / l_p
    travel_e, turn_e = dt * v_e, (dt * v_e) / l_e
    checksum = 0.0
    for t in range(n_steps):
        fis_lanes(actor, s0v, s1v, u, g_a, mu, w, acc)
        for i in range(n):
            sigma_n = max(smin, s0 * sd ** episode[i])
            u_c[i] = u[i] + sigma_n * np.random.standard_normal()
            if dist[i] <= d_bar:
                ue = wrap(thp[i] + np.pi - the[i])
            else:
                ue = delta_e[i]
            ue = min(max(ue, -umax_e), umax_e)
            up = min(max(u_c[i], -umax_p), umax_p)
            turn = turn_p * math.tan(up)
            half = 0.5 * turn
            sinc = 1.0 if half == 0.0 else math.sin(half) / half
            chord = travel_p * sinc
            xp[i] += chord * math.cos(thp[i] + half)
            yp[i] += chord * math.sin(thp[i] + half)
            thp[i] = wrap(thp[i] + turn)
            turn = turn_e * math.tan(ue)
            half = 0.5 * turn
            sinc = 1.0 if half == 0.0 else math.sin(half) / half
            chord = travel_e * sinc
            xe[i] += chord * math.cos(the[i] + half)
            ye[i] += chord * math.sin(the[i] + half)
            the[i] = wrap(the[i] + turn)
            steps[i] += 1
            before = dist[i]
            dx, dy = xe[i] - xp[i], ye[i] - yp[i]
            dist[i] = math.sqrt(dx * dx + dy * dy)
            los = math.atan2(dy, dx)
            old_p = delta_p[i]
            delta_p[i], delta_e[i] = wrap(los - thp[i]), wrap(los - the[i])
            captured[i] = dist[i] < d_c
            r[i] = (before - dist[i]) * r_scale
            n0[i] = delta_p[i]
            n1[i] = wrap(delta_p[i] - old_p) / dt
        fis_lanes(critic, s0v, s1v, v, g_now, mu, w, acc)
        fis_lanes(critic, n0, n1, v_next, g_next, mu, w, acc)
        for i in range(n):
            e = episode[i]
            alpha = max(amin, a0 * ad ** e)
            beta = max(bmin, b0 * bd ** e)
            sigma_n = max(smin, s0 * sd ** e)
            vn = 0.0 if captured[i] else v_next[i]
            td = r[i] + gamma * vn - v[i]
            c_scale = alpha * td
            a_scale = beta * td * (u_c[i] - u[i]) / sigma_n
            for j in range(21):
                gn = 0.0 if captured[i] else g_next[j, i]
                critic[j, i] += c_scale * (g_now[j, i] - gamma * gn)
                actor[j, i] += a_scale * g_a[j, i]
            for j in range(6, 12):
                if critic[j, i] < floor:
                    critic[j, i] = floor
                if actor[j, i] < floor:
                    actor[j, i] = floor
            checksum += td
            s0v[i], s1v[i] = n0[i], n1[i]
            if captured[i] or steps[i] == episode_steps:
                episode[i] += 1
                xp[i], yp[i], thp[i] = 0.0, 0.0, 0.0
                xe[i], ye[i], the[i] = start_x, start_y, 0.0
                steps[i] = 0
                dx, dy = xe[i] - xp[i], ye[i] - yp[i]
                dist[i] = math.sqrt(dx * dx + dy * dy)
                los = math.atan2(dy, dx)
                delta_p[i], delta_e[i] = wrap(los - thp[i]), wrap(los - the[i])
                s0v[i], s1v[i] = delta_p[i], 0.0
    return checksum


def time_prange(trials: int, n_steps: int, threads: int, seed: int) -> float:
    numba.set_num_threads(threads)
    actors = np.stack([grid_params() for _ in range(trials)])
    critics = np.stack([grid_params() for _ in range(trials)])
    seeds = np.arange(seed, seed + trials)
    sums = np.empty(trials)
    t0 = time.perf_counter()
    train_many(actors, critics, hyper(), n_steps, START[0], START[1], EPISODE_STEPS, seeds, sums)
    # wall time over trial-steps, times the threads used: per core
    return (time.perf_counter() - t0) * 1e9 * threads / (trials * n_steps)


def time_lockstep(trials: int, n_steps: int, seed: int) -> float:
    actor = np.ascontiguousarray(np.stack([grid_params() for _ in range(trials)]).T)
    critic = actor.copy()
    t0 = time.perf_counter()
    train_lockstep(actor, critic, hyper(), n_steps, START[0], START[1], EPISODE_STEPS, seed)
    return (time.perf_counter() - t0) * 1e9 / (trials * n_steps)


def rust_bin(name: str) -> Path:
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    return target / "release" / "examples" / name


def time_rust(trials: int, episodes: int) -> dict[str, float]:
    out = subprocess.run([str(rust_bin("lockstep_steps")), str(trials), str(episodes),
                          "scalar", "k4", "k8"], check=True, capture_output=True,
                         text=True).stdout
    got = {}
    for line in out.splitlines():
        m = re.match(r"(\w+)\s+([0-9.]+) ns/trial-step", line)
        if m:
            got[m.group(1)] = float(m.group(2))
    digests = set(re.findall(r"digest ([0-9a-f]+)", out))
    if len(digests) != 1:
        raise RuntimeError(f"the Rust modes disagree: {out}")
    return got


def time_rust_bare(n_steps: int) -> float:
    out = subprocess.run([str(rust_bin("train_steps")), str(n_steps), "rgfacl"], check=True,
                         capture_output=True, text=True).stdout
    return float(re.search(r"rgfacl\s+([0-9.]+) ns/step", out).group(1))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--trials", type=int, default=8, help="numba trials")
    ap.add_argument("--steps", type=int, default=200_000, help="numba steps per trial")
    ap.add_argument("--rust-trials", type=int, default=16)
    ap.add_argument("--rust-episodes", type=int, default=4)
    ap.add_argument("--rounds", type=int, default=5)
    args = ap.parse_args()
    for name in ("lockstep_steps", "train_steps"):
        if not rust_bin(name).exists():
            print(f"numba_many: {rust_bin(name)} not found; build it with `cargo build --release "
                  f"-p rgfacl-experiment --example {name}`", file=sys.stderr)
            return 2
    print(f"numba {numba.__version__}, numpy {np.__version__}, Python {sys.version.split()[0]}, "
          f"{numba.config.NUMBA_NUM_THREADS} numba threads available")
    # Compile (and warm up) both forms.
    time_prange(2, 1000, 1, 1)
    time_lockstep(2, 1000, 1)
    rows = []
    for i in range(args.rounds):
        row = {
            "numba prange (1 thread)": time_prange(args.trials, args.steps, 1, 1 + i),
            "numba lockstep arrays": time_lockstep(args.trials, args.steps, 1 + i),
        }
        row.update({f"rust {k}": v for k, v in time_rust(args.rust_trials,
                                                           args.rust_episodes).items()})
        row["rust train_steps (bare scalar loop)"] = time_rust_bare(args.trials * args.steps // 4)
        rows.append(row)
        print(f"round {i + 1}: " + ", ".join(f"{k} {v:.1f}" for k, v in row.items())
              + "  (ns per trial-step, one core)")
    keys = list(rows[0])
    print("ns per trial-step on one core over the rounds: min / median / max")
    for k in keys:
        vals = [r[k] for r in rows]
        print(f"  {k:<38} {min(vals):8.1f} {statistics.median(vals):8.1f} {max(vals):8.1f}")
    for ref in ("numba prange (1 thread)", "numba lockstep arrays", "rust scalar"):
        for k in ("rust k4", "rust k8"):
            rat = [r[ref] / r[k] for r in rows]
            print(f"  {ref} / {k}: per round {min(rat):.2f}-{max(rat):.2f}, median "
                  f"{statistics.median(rat):.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
