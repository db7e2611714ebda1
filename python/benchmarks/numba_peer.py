"""The RGFACL training step as a numba peer would write it, checked against rgfacl and timed
side by side with the Rust ``train_steps`` example (issue 18, item 4; not part of the tests
or CI).

What it runs is what ``cargo run --release -p rgfacl-experiment --example train_steps -- N rgfacl``
times: game 2 (the pursuer learns, the intelligent evader steers by Eqs. 30-32), evader
starting at (-9, 7) (Table 3's first start), episodes of at most 3000 steps restarting on
capture, the library's defaults (``RunConfig::default()``): actor and critic are 2-input,
3-MF grid FIS (delta in [-pi/2, pi/2], delta-dot in [-6, 6], consequents 0, width floor 0.2),
gamma = 0.8, alpha = 0.02 * 0.997^e, beta = 0.005 * 0.997^e,
sigma_n = max(1, 1.5 * 0.998^e), the default game model (``integrator = "exact_arc"``: each
car's steering is held over the sample and Eq. 27 is solved exactly over it, the chord of the
arc, as ``pe_sim::dynamics::step_car_exact_arc``; ``configs/euler.toml`` keeps the earlier
one-Euler-step model, which this peer no longer runs), capture when d < 0.1 tested after both moves (the capture
time's ``steps_plus_one`` count only changes the reported time, not the run), closing-distance
reward. One step: the actor's output and gradient at s_t, the explored action
u_c = u + sigma_n * N(0, 1), the evader's steering, one game step, the critic's value and
gradient at s_t and s_{t+1}, the TD error (Eq. 34), the residual-gradient critic step (Eq. 38)
and the actor step (Eq. 82), every width floored.

The numba version is ordinary numpy-array code: one ``@njit(fastmath=False, cache=False)``
function runs the whole training run (all episodes) in one compiled call; the FIS is
evaluated with its exact gradient (Eqs. 14, 39, 61, 77) with each input's exponents shifted
by their maximum, as the library does, so far-away inputs do not give 0/0.

**The check.** No entry point of the Python module runs the Rust ``ActorCritic`` on the game
with noise chosen by the caller (``rgfacl.train`` draws its own starts and noise from ChaCha8
streams, and its ``sigma_n`` must be > 0). So the reference trajectory is driven from
Python with the module's Rust pieces: ``rgfacl.Fis.gradient`` and ``Fis.apply_step`` (the
FIS, its gradient, the step and the width floor), ``rgfacl.Game.step`` / ``observe`` (both
cars, capture, reward, observation) and ``rgfacl.Strategy("intelligent").steer``; the
learner's own arithmetic between them (the TD error, the residual direction
``g_now - gamma * g_next``, the two scales) is written in Python in the order of
``fuzzy_core::learner`` (the same IEEE operations, so it adds no rounding of its own). Both
sides get the same noise: all zeros ("noise off": u_c = u, so the actor's step is zero and
only the critic learns), then a fixed N(0, 1) sequence (so the actor's update is checked
too), each from the far start (-9, 7) (no capture in 500 steps) and from the near start
(0.2, 0) (captures, resets and the per-episode schedules: 251 episodes in 500 steps with the
noise off). The per-step TD errors, actions and poses and the final parameters must agree to
``--rtol`` (relative, against max(|rust|, 1e-3)); they are not bit-identical (the FIS divides
by the widths where the library multiplies by cached reciprocals, and sums in another order;
the Rust side's exp, sin, cos, tan and atan2 are the crate's own ``rgfacl_math`` (fdlibm
algorithms) where numba calls the platform's libm, so single results may differ in the last
bit).
"Noise off" is zero draws at the schedule's sigma_n: the library refuses sigma_n = 0 (Eq. 82
divides by it).

**The timing.** After a warm-up call (compilation), the numba run of ``--steps`` steps
(noise from numba's own ``np.random``) and the Rust example with the same step count are run
alternately ``--rounds`` times; each prints ns/step. The machine may be shared and noisy, so
the script reports min and median of each and the range of the per-round ratios.

Usage, from the repository root, in a venv of its own
(pyproject.toml's extra ``numba`` and maturin, its [build-system] requires)::

    python3 -m venv .venv-numba
    .venv-numba/bin/pip install $(python3 scripts/extras.py numba build-system)
    VIRTUAL_ENV=$PWD/.venv-numba .venv-numba/bin/maturin develop --release
    cargo build --release -p rgfacl-experiment --example train_steps
    .venv-numba/bin/python python/benchmarks/numba_peer.py [--steps N] [--rounds R]

Exits non-zero, saying why, when numba or the module is missing or the check fails.

Measured on 2026-12-16 on 3212935 plus the exact-arc step here (numba 0.68.1, numpy 2.4.6,
CPython 3.11.7; a shared, noisy 2-core AMD EPYC at a load average of 5-7 from other work, so
absolute times are inflated and move from round to round; the issue quotes 265-330 ns/step
for the Rust step): largest check difference 5.4e-12 relative (a TD error of the
fixed-noise far-start case; largest absolute 7.1e-14) over 500 steps per case.
Over 3000 steps per case the differences grow to 1.4e-9 relative (1.7e-12 absolute, a pose
coordinate near 0 in the fixed-noise near-start case), above the default ``--rtol`` of 1e-9,
so ``--check-steps 3000`` needs a looser ``--rtol``. With the old Euler step this script's
check fails against the new default (relative differences 0.1 to 47 and a different episode
count). Four runs of 7-11 alternating rounds (32 rounds of 2,000,000 steps): numba
595-751 ns/step (per-run minima 595-642, medians 634-684), the Rust example 370-500 ns/step
(minima 370-393, medians 394-447), numba/Rust 1.29-1.81 per round (median/median 1.52-1.69,
min/min 1.56-1.68): the goal of rgfacl >= 5x numba is not met.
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

try:
    import numpy as np
except ImportError:  # pragma: no cover
    sys.exit("numba_peer: numpy is not installed "
             "(pip install $(python3 scripts/extras.py numba build-system))")
try:
    import numba
    from numba import njit
except ImportError:
    sys.exit(
        "numba_peer: numba is not installed; this benchmark needs it "
        "(pip install $(python3 scripts/extras.py numba build-system), in a venv of its own)"
    )

ROOT = Path(__file__).resolve().parents[2]

# --- The library's defaults (RunConfig::default(), LearnerConfig::default()) ---------------
PI = math.pi
TAU = 2.0 * math.pi
V_P, L_P, UMAX_P = 2.0, 0.3, 0.5
V_E, L_E, UMAX_E = 1.0, 0.3, 1.0
DT = 0.05
CAPTURE_RADIUS = 0.1
D_BAR = L_P / math.tan(UMAX_P)  # Eq. 32
REWARD_SCALE = 1.0 / ((V_P + V_E) * DT)
EPISODE_STEPS = 3000  # game 2
START = (-9.0, 7.0)  # TABLE3_STARTS[0]
GAMMA = 0.8
# (start, decay, min) of alpha, beta, sigma_n: max(min, start * decay^episode).
ALPHA = (0.02, 0.997, 0.0)
BETA = (0.005, 0.997, 0.0)
SIGMA_N = (1.5, 0.998, 1.0)
SIGMA_FLOOR = 0.2
DELTA_RANGE = (-PI / 2, PI / 2)
DELTA_DOT_RANGE = (-6.0, 6.0)
N_MFS = 3
N_PARAMS = 2 * 2 * N_MFS + N_MFS**2  # 6 means, 6 widths, 9 consequents


def grid_params(consequent: float = 0.0) -> np.ndarray:
    """``Fis::grid``: means spread evenly over each range, neighbours crossing at 1/2."""
    k = 2.0 * math.sqrt(math.log(2.0))
    means, sigmas = [], []
    for lo, hi in (DELTA_RANGE, DELTA_DOT_RANGE):
        step = (hi - lo) / (N_MFS - 1)
        means += [lo + step * a for a in range(N_MFS)]
        sigmas += [step / k] * N_MFS
    return np.array(means + sigmas + [consequent] * N_MFS**2, dtype=np.float64)


def hyper() -> np.ndarray:
    """The settings the compiled run takes, as one array."""
    return np.array(
        [V_P, L_P, UMAX_P, V_E, L_E, UMAX_E, DT, CAPTURE_RADIUS, D_BAR, REWARD_SCALE, GAMMA,
         *ALPHA, *BETA, *SIGMA_N, SIGMA_FLOOR],
        dtype=np.float64,
    )


# --- The numba peer --------------------------------------------------------------------------

NOISE_ZERO, NOISE_GIVEN, NOISE_RNG = 0, 1, 2


@njit(fastmath=False, cache=False)
def wrap(a):
    """Angle into (-pi, pi]."""
    if -np.pi < a <= np.pi:
        return a
    r = (a + np.pi) % (2.0 * np.pi) - np.pi
    return r + 2.0 * np.pi if r <= -np.pi else r


@njit(fastmath=False, cache=False)
def fis_value_grad(p, x, g, mu, w, acc):
    """Output Z(x) of the 2x3 FIS with parameters p = [means(6), sigmas(6), k(9)] and its
    gradient in g (same layout): Eqs. 14, 39, 77, 61. mu, w, acc are scratch arrays."""
    m = p[0:6]
    sig = p[6:12]
    k = p[12:21]
    for i in range(2):
        emax = -np.inf
        for a in range(3):
            j = 3 * i + a
            d = (x[i] - m[j]) / sig[j]
            mu[j] = -(d * d)
            emax = max(emax, mu[j])
        for a in range(3):
            j = 3 * i + a
            mu[j] = np.exp(mu[j] - emax)
    s = 0.0
    for a in range(3):
        for b in range(3):
            w[3 * a + b] = mu[a] * mu[3 + b]
            s += w[3 * a + b]
    z = 0.0
    for r in range(9):
        phi = w[r] / s
        g[12 + r] = phi  # Eq. 39
        z += phi * k[r]
    acc[:] = 0.0
    for a in range(3):
        for b in range(3):
            c = (k[3 * a + b] - z) * w[3 * a + b] / s
            acc[a] += c
            acc[3 + b] += c
    for j in range(6):
        dx = x[j // 3] - m[j]
        t = 2.0 * dx / (sig[j] * sig[j]) * acc[j]
        g[j] = t  # Eq. 77
        g[6 + j] = t * dx / sig[j]  # Eq. 61
    return z


@njit(fastmath=False, cache=False)
def floor_widths(p, floor):
    for j in range(6, 12):
        if p[j] < floor:
            p[j] = floor


@njit(fastmath=False, cache=False)
def train_run(actor, critic, hp, n_steps, start_x, start_y, episode_steps, noise_mode, noise,
              seed, td_out, u_out, pose_out):
    """RGFACL on game 2 for n_steps steps (all episodes in this one call), updating actor and
    critic in place. noise_mode 0: no exploration noise; 1: N(0,1) draws from `noise`;
    2: from np.random seeded with `seed`. If td_out has room, step t's TD error goes to
    td_out[t], the executed action to u_out[t] and the poses after the step to pose_out[t].
    Returns the sum of the TD errors and the number of episodes started."""
    v_p, l_p, umax_p = hp[0], hp[1], hp[2]
    v_e, l_e, umax_e = hp[3], hp[4], hp[5]
    dt, d_c, d_bar, r_scale, gamma = hp[6], hp[7], hp[8], hp[9], hp[10]
    a0, ad, amin, b0, bd, bmin, s0, sd, smin, floor = (
        hp[11], hp[12], hp[13], hp[14], hp[15], hp[16], hp[17], hp[18], hp[19], hp[20])
    if noise_mode == 2:
        np.random.seed(seed)
    record = td_out.shape[0] >= n_steps
    g_a = np.empty(21)
    g_now = np.empty(21)
    g_next = np.empty(21)
    mu = np.empty(6)
    w = np.empty(9)
    acc = np.empty(6)
    s = np.empty(2)
    s_next = np.empty(2)

    episode = 0
    alpha = max(amin, a0 * ad**episode)
    beta = max(bmin, b0 * bd**episode)
    sigma_n = max(smin, s0 * sd**episode)
    # reset: pursuer at the origin heading 0, evader at the start heading 0
    xp, yp, thp = 0.0, 0.0, 0.0
    xe, ye, the = start_x, start_y, 0.0
    steps = 0
    dx, dy = xe - xp, ye - yp
    dist = math.sqrt(dx * dx + dy * dy)
    los = math.atan2(dy, dx)
    delta_p, delta_e = wrap(los - thp), wrap(los - the)
    s[0], s[1] = delta_p, 0.0
    checksum = 0.0
    n_noise = noise.shape[0]
    travel_p, turn_p = dt * v_p, (dt * v_p) / l_p
    travel_e, turn_e = dt * v_e, (dt * v_e) / l_e
    for t in range(n_steps):
        # Algorithm 1, step 6: actor output and explored action
        u = fis_value_grad(actor, s, g_a, mu, w, acc)
        if noise_mode == 0:
            xi = 0.0
        elif noise_mode == 1:
            xi = noise[t % n_noise]
        else:
            xi = np.random.standard_normal()
        u_c = u + sigma_n * xi
        # the intelligent evader (Eqs. 30-32), from the state before the step
        if dist <= d_bar:
            u_e = wrap(thp + np.pi - the)
        else:
            u_e = delta_e
        u_e = min(max(u_e, -umax_e), umax_e)
        # Eq. 27 solved exactly over the sample for each car's held steering
        # (step_car_exact_arc): turn by omega * T along the chord of the arc
        up = min(max(u_c, -umax_p), umax_p)
        turn = turn_p * math.tan(up)
        half = 0.5 * turn
        sinc = 1.0 if half == 0.0 else math.sin(half) / half
        chord = travel_p * sinc
        xp += chord * math.cos(thp + half)
        yp += chord * math.sin(thp + half)
        thp = wrap(thp + turn)
        turn = turn_e * math.tan(u_e)
        half = 0.5 * turn
        sinc = 1.0 if half == 0.0 else math.sin(half) / half
        chord = travel_e * sinc
        xe += chord * math.cos(the + half)
        ye += chord * math.sin(the + half)
        the = wrap(the + turn)
        steps += 1
        before = dist
        dx, dy = xe - xp, ye - yp
        dist = math.sqrt(dx * dx + dy * dy)
        los = math.atan2(dy, dx)
        old_p = delta_p
        delta_p, delta_e = wrap(los - thp), wrap(los - the)
        captured = dist < d_c
        r = (before - dist) * r_scale
        s_next[0] = delta_p
        s_next[1] = wrap(delta_p - old_p) / dt
        # steps 7, 9-12: critic at s and s', TD error, residual-gradient critic, actor
        v = fis_value_grad(critic, s, g_now, mu, w, acc)
        if captured:
            v_next = 0.0
            g_next[:] = 0.0
        else:
            v_next = fis_value_grad(critic, s_next, g_next, mu, w, acc)
        td = r + gamma * v_next - v
        if not np.isfinite(td):
            raise FloatingPointError("the TD error is not finite")
        c_scale = alpha * td
        a_scale = beta * td * (u_c - u) / sigma_n
        for j in range(21):
            critic[j] += c_scale * (g_now[j] - gamma * g_next[j])  # Eq. 38
            actor[j] += a_scale * g_a[j]  # Eq. 82
        floor_widths(critic, floor)
        floor_widths(actor, floor)
        checksum += td
        if record:
            td_out[t] = td
            u_out[t] = u_c
            pose_out[t, 0], pose_out[t, 1], pose_out[t, 2] = xp, yp, thp
            pose_out[t, 3], pose_out[t, 4], pose_out[t, 5] = xe, ye, the
        s[0], s[1] = s_next[0], s_next[1]
        if captured or steps == episode_steps:
            episode += 1
            alpha = max(amin, a0 * ad**episode)
            beta = max(bmin, b0 * bd**episode)
            sigma_n = max(smin, s0 * sd**episode)
            xp, yp, thp = 0.0, 0.0, 0.0
            xe, ye, the = start_x, start_y, 0.0
            steps = 0
            dx, dy = xe - xp, ye - yp
            dist = math.sqrt(dx * dx + dy * dy)
            los = math.atan2(dy, dx)
            delta_p, delta_e = wrap(los - thp), wrap(los - the)
            s[0], s[1] = delta_p, 0.0
    return checksum, episode + 1


# --- The reference: the same run through the Rust pieces of the Python module ------------------


def rust_reference(n_steps: int, start: tuple[float, float], noise: np.ndarray):
    """The run of ``train_run`` (noise_mode 0 if ``noise`` is all zero, else 1) with the FIS,
    game and evader of the Rust module, and the learner's update lines of
    ``fuzzy_core::learner`` between them."""
    import rgfacl

    def fis() -> "rgfacl.Fis":
        f = rgfacl.Fis.grid([list(DELTA_RANGE), list(DELTA_DOT_RANGE)], N_MFS, 0.0)
        f.sigma_floor = SIGMA_FLOOR
        return f

    def value_grad(f, x):
        z, dk, dm, ds = f.gradient(x)
        return float(z), np.concatenate([np.ravel(dm), np.ravel(ds), dk])

    def rate(sched, e):
        start_, decay, lo = sched
        return max(lo, start_ * decay**e)

    actor, critic = fis(), fis()
    game = rgfacl.Game(rgfacl.GameConfig(), start)
    evader = rgfacl.Strategy("intelligent")
    episode = 0
    alpha, beta, sigma_n = rate(ALPHA, 0), rate(BETA, 0), rate(SIGMA_N, 0)
    s = game.observe("pursuer")
    td_out = np.empty(n_steps)
    u_out = np.empty(n_steps)
    pose_out = np.empty((n_steps, 6))
    for t in range(n_steps):
        u, g_a = value_grad(actor, s)  # ActorCritic::act
        u_c = u + sigma_n * float(noise[t % len(noise)])
        u_e = evader.steer(game, "evader")
        captured, _, r = game.step(u_c, u_e)
        s_next = game.observe("pursuer")
        # Critic::update, residual gradient
        v, g_now = value_grad(critic, s)
        if captured:
            v_next, direction = 0.0, g_now.copy()
        else:
            v_next, g_next = value_grad(critic, s_next)
            direction = g_now - GAMMA * g_next
        td = r + GAMMA * v_next - v
        critic.apply_step(alpha * td, direction, "all")
        # learner::actor_scale, ActorRule::Gradient
        actor.apply_step(beta * td * (u_c - u) / sigma_n, g_a, "all")
        td_out[t], u_out[t] = td, u_c
        pose_out[t, :3], pose_out[t, 3:] = game.pursuer, game.evader
        s = s_next
        if captured or game.steps == EPISODE_STEPS:
            episode += 1
            alpha, beta = rate(ALPHA, episode), rate(BETA, episode)
            sigma_n = rate(SIGMA_N, episode)
            game.reset(start)
            s = game.observe("pursuer")
    return td_out, u_out, pose_out, actor.params, critic.params, episode + 1


def numba_run(n_steps: int, start: tuple[float, float], noise: np.ndarray):
    actor, critic = grid_params(), grid_params()
    td, u, pose = np.empty(n_steps), np.empty(n_steps), np.empty((n_steps, 6))
    mode = NOISE_ZERO if not noise.any() else NOISE_GIVEN
    _, episodes = train_run(actor, critic, hyper(), n_steps, start[0], start[1], EPISODE_STEPS,
                            mode, noise, 0, td, u, pose)
    # The module reports parameters as [means, sigmas, consequents] too.
    return td, u, pose, actor, critic, episodes


def check(n_steps: int, rtol: float) -> float:
    """Run every case both ways; print the largest differences; return the largest relative
    one (inf if the episode counts differ)."""
    try:
        import rgfacl  # noqa: F401
    except ImportError:
        sys.exit(
            "numba_peer: the rgfacl module is not importable in this interpreter; build it "
            "into this venv first (VIRTUAL_ENV=$PWD/.venv-numba .venv-numba/bin/maturin "
            "develop --release)"
        )
    rng = np.random.default_rng(18)
    cases = [
        ("noise off, far start (-9, 7)", START, np.zeros(1)),
        ("noise off, near start (0.2, 0)", (0.2, 0.0), np.zeros(1)),
        ("fixed N(0,1) noise, far start (-9, 7)", START, rng.standard_normal(n_steps)),
        ("fixed N(0,1) noise, near start (0.2, 0)", (0.2, 0.0), rng.standard_normal(n_steps)),
    ]
    names = ["TD errors", "actions u_c", "poses", "actor params", "critic params"]
    worst = 0.0
    print(f"check: {n_steps} steps per case, numba vs the Rust module, rtol {rtol:g} "
          "(relative to max(|rust|, 1e-3))")
    for label, start, noise in cases:
        a = numba_run(n_steps, start, noise)
        b = rust_reference(n_steps, start, noise)
        parts = []
        case_worst = 0.0
        for name, x, y in zip(names, a[:5], b[:5]):
            diff = np.abs(np.asarray(x) - np.asarray(y))
            rel = float(np.max(diff / np.maximum(np.abs(y), 1e-3)))
            parts.append(f"{name} abs {float(np.max(diff)):.2e} rel {rel:.2e}")
            case_worst = max(case_worst, rel)
        if a[5] != b[5]:
            case_worst = math.inf
            parts.append(f"episodes differ: numba {a[5]}, rust {b[5]}")
        worst = max(worst, case_worst)
        print(f"  {label}: {a[5]} episode(s); largest relative difference {case_worst:.2e}")
        print("    " + "; ".join(parts))
    return worst


# --- Timing ---------------------------------------------------------------------------------


def time_numba(n_steps: int, seed: int) -> float:
    actor, critic = grid_params(), grid_params()
    empty1, empty2 = np.empty(0), np.empty((0, 6))
    t0 = time.perf_counter()
    train_run(actor, critic, hyper(), n_steps, START[0], START[1], EPISODE_STEPS, NOISE_RNG,
              np.zeros(1), seed, empty1, empty1, empty2)
    return (time.perf_counter() - t0) * 1e9 / n_steps


def find_rust_bin(explicit: str | None) -> Path:
    if explicit:
        return Path(explicit)
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    return target / "release" / "examples" / "train_steps"


def time_rust(binary: Path, n_steps: int) -> float:
    out = subprocess.run([str(binary), str(n_steps), "rgfacl"], check=True,
                         capture_output=True, text=True).stdout
    m = re.search(r"rgfacl\s+([0-9.]+) ns/step", out)
    if not m:
        raise RuntimeError(f"unexpected output of {binary}: {out!r}")
    return float(m.group(1))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--steps", type=int, default=2_000_000, help="steps per timed run")
    ap.add_argument("--rounds", type=int, default=7, help="alternating numba/Rust rounds")
    ap.add_argument("--check-steps", type=int, default=500, help="steps per check case")
    ap.add_argument("--rtol", type=float, default=1e-9, help="check tolerance (relative)")
    ap.add_argument("--rust-bin", help="the train_steps example binary "
                    "(default: target/release/examples/train_steps)")
    ap.add_argument("--no-timing", action="store_true", help="run the check only")
    args = ap.parse_args()

    print(f"numba {numba.__version__}, numpy {np.__version__}, Python {sys.version.split()[0]}")
    t0 = time.perf_counter()
    worst = check(args.check_steps, args.rtol)  # compiles train_run too
    print(f"  (compile + check {time.perf_counter() - t0:.1f} s)")
    if not worst <= args.rtol:
        print(f"CHECK FAILED: largest relative difference {worst:.3e} > rtol {args.rtol:g}",
              file=sys.stderr)
        return 1
    print(f"check passed: largest relative difference {worst:.3e} <= {args.rtol:g}")
    if args.no_timing:
        return 0

    binary = find_rust_bin(args.rust_bin)
    if not binary.exists():
        print(f"numba_peer: {binary} not found; build it with "
              "`cargo build --release -p rgfacl-experiment --example train_steps` (or pass --rust-bin)",
              file=sys.stderr)
        return 2
    time_numba(10_000, 1)  # warm-up (already compiled by the check)
    nb, rs = [], []
    print(f"timing: {args.rounds} rounds of {args.steps} steps, numba then Rust each round")
    for i in range(args.rounds):
        nb.append(time_numba(args.steps, 1 + i))
        rs.append(time_rust(binary, args.steps))
        print(f"  round {i + 1}: numba {nb[-1]:8.1f} ns/step   rust {rs[-1]:8.1f} ns/step   "
              f"ratio {nb[-1] / rs[-1]:5.2f}")
    ratios = [n / r for n, r in zip(nb, rs)]
    print(f"numba ns/step: min {min(nb):.1f}, median {statistics.median(nb):.1f}, "
          f"max {max(nb):.1f}")
    print(f"rust  ns/step: min {min(rs):.1f}, median {statistics.median(rs):.1f}, "
          f"max {max(rs):.1f}")
    print(f"ratio numba/rust: per round {min(ratios):.2f}-{max(ratios):.2f}, "
          f"min/min {min(nb) / min(rs):.2f}, median/median "
          f"{statistics.median(nb) / statistics.median(rs):.2f} (goal: >= 5)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
