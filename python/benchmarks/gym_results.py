"""Regenerate docs/gymnasium.md and docs/gymnasium/*.png: RGFACL, QLFIS and FACL
(rgfacl.FuzzyActorCritic) on Gymnasium's Pendulum-v1 and MountainCarContinuous-v0.

    .venv/bin/python python/benchmarks/gym_results.py            # full run, writes docs/
    .venv/bin/python python/benchmarks/gym_results.py --seeds 2 --out /tmp/gym   # smoke run

For every (environment, learner) pair: train once per training seed (100, 101, ...), time the
training, then run the noise-free policy from the 100 evaluation reset seeds 0..99. The settings
below were chosen before this script ran, on validation reset seeds with Rust ports of the two
environments (crates/fuzzy-core/examples/pendulum_port.rs for MountainCar, seeds 20000..20019;
crates/fuzzy-core/examples/pendulum_scan.rs for Pendulum, seeds 20000..20199, log in
docs/gymnasium/pendulum_scan.txt); the evaluation seeds played no part in choosing them.
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path
from typing import Any

import numpy as np

import gymnasium as gym
from rgfacl import FuzzyActorCritic

ROOT = Path(__file__).resolve().parents[2]
ALGOS = ("rgfacl", "qlfis", "facl")
EVAL_SEEDS = 100  # reset seeds 0..99
TRAIN_SEED0 = 100

# One setting per environment, shared by the three learners.
SETTINGS: dict[str, dict[str, Any]] = {
    "Pendulum-v1": {
        "episodes": 1200,
        "agent": dict(
            n_mfs=9,
            obs_transform="pendulum_angle",
            obs_low=[-np.pi, -8.0],
            obs_high=[np.pi, 8.0],
            reward_scale=1 / 16,
            premise_ratio=0.0003,
            config={"gamma": 0.94, "alpha": 1.0, "beta": 0.1, "sigma_n": 0.45},
        ),
        # Every 100 episodes, the noise-free policy runs from the validation reset seeds
        # 10000..10009 (apart from the evaluation seeds 0..99); the best parameters are kept.
        # These evaluations are part of the timed training.
        "learn": dict(eval_every=100, eval_episodes=10, eval_seed=10_000, keep_best=True),
    },
    "MountainCarContinuous-v0": {
        "episodes": 100,
        "agent": dict(
            n_mfs=9,
            reward_scale=0.1,
            premise_ratio=0.0003,
            config={"gamma": 0.99, "alpha": 0.5, "beta": 0.1, "sigma_n": 1.0},
        ),
    },
}

# Published RL-Zoo (Stable-Baselines3) scores, from the benchmark table of DLR-RM/rl-baselines3-zoo
# (benchmark.md): one trained agent per row, mean +- std over its evaluation episodes,
# training budget in environment steps.
ZOO = {
    "Pendulum-v1": "SAC -157.0 +- 88.7 and TD3 -151.9 +- 90.2 after 20k steps, PPO -172.2 +- 104.2 after 100k, "
    "A2C -163.0 +- 103.2 after 1M",
    "MountainCarContinuous-v0": "SAC 94.7 +- 1.1 after 50k steps, TD3 93.5 +- 0.1 after 300k, "
    "PPO 88.3 +- 2.6 after 20k, A2C 91.2 +- 0.3 after 100k",
}


# How the Pendulum-v1 settings were chosen (measured before the runs of this script; the whole
# log, in the order run, is docs/gymnasium/pendulum_scan.txt).
PENDULUM_SCAN = [
    "## Choosing the Pendulum-v1 settings",
    "",
    "Scored on the Rust port (`cargo run --release -p fuzzy-core --example pendulum_scan -- <learner>",
    "<episodes> <training seeds> '<AgentConfig JSON>' [eval_every] [keep_best starts]`): the mean noise-free",
    "return over the port's validation reset seeds 20000..20199, averaged over training seeds (worst training",
    "seed in brackets). Each step keeps the best of the one before. The whole log is",
    "[`gymnasium/pendulum_scan.txt`](gymnasium/pendulum_scan.txt).",
    "",
    "| step | tried | training seeds | QLFIS | FACL | RGFACL |",
    "| --- | --- | --- | --- | --- | --- |",
    "| 0 | previous settings: gamma 0.9, alpha 0.5, beta 0.1, sigma_n 0.3, 1000 episodes | 0..3 | -167.4 | -172.8 | -194.5 |",
    "| 1 | gamma 0.95 / 0.97 / 0.98 / 0.99 | 0..3 | -153.6 / -177.6 / -208.3 / -818.7 | | |",
    "| 2 | at gamma 0.93: alpha 0.25 / 0.8 (0..3); alpha 1.0, the largest allowed (0..7) | 0..3, 0..7 | -188.5 / -143.0; -142.7 | | |",
    "| 3 | 1500 episodes (gamma 0.93, alpha 1.0) | 0..7 | -140.9 (-144.0) | -144.2 (-162.4) | -150.7 (-173.6) |",
    "| 4 | gamma 0.93 / 0.94 / 0.95 x reward_scale 1/16, 1/24, 1/32 (9 cells); gamma 0.94, 1/16 shown | 0..7 | -138.7 (-141.7) | -140.9 (-144.2) | -147.7 (-187.0) |",
    "| 5 | the three best cells of step 4 on 16 training seeds: gamma 0.94, 1/24 | 0..15 | -139.3 (-142.2) | -144.0 (-183.2) | -146.1 (-162.8) |",
    "| | gamma 0.95, 1/24 | 0..15 | -138.2 (-143.9) | -141.4 (-165.6) | -143.7 (-155.4) |",
    "| | gamma 0.94, 1/16 (kept: best worst seed for QLFIS and FACL) | 0..15 | -138.6 (-141.7) | -139.9 (-144.2) | -145.5 (-187.0) |",
    "| 6 | + keep_best, every 100 episodes on 20 other starts | 0..15 | -139.0 (-142.5) | -139.7 (-144.3) | -143.3 (-148.2) |",
    "| 7 | sigma_n 0.2 / 0.45 / 0.6 (was 0.3) | 0..15 | -141.3 / -139.1 / -139.5 | - / -139.2 / -139.7 | -154.0 / -142.2 / -142.0 |",
    "| 8 | keep_best on 10 starts; 1000 / 1200 / 1500 episodes | 0..15 | -140.0 / -139.5 / -139.3 | -139.1 / -138.7 / -138.5 | -148.6 (-180.4) / -144.4 (-154.7) / -142.2 (-145.8) |",
    "",
    "No gain (QLFIS at step 3 unless said): 7 or 11 MFs per input (-148.0, -140.3; 11 MFs with step 6:",
    "-139.6), eligibility traces `trace_lambda` 0.3 / 0.6 (-142.3 / -142.0), `premise_ratio` 0 or 1e-3",
    "(-144.2 / -152.8), linear decays of beta, sigma_n or alpha over the second half of training",
    "(QLFIS -141.6 .. -142.3, RGFACL -151.5 .. -157.0), beta 0.07 / 0.14 or alpha 0.7 with step 6 (all worse).",
    "Chosen: step 8 at 1200 episodes (gamma 0.94, alpha 1.0, beta 0.1, sigma_n 0.45, reward_scale 1/16,",
    "keep_best every 100 episodes on 10 starts), the budget set by time: 1500 episodes with keep_best on",
    "20 starts took 6.6 to 7.8 s of CPU per training seed in Gymnasium on the loaded machine.",
    "",
    "On Gymnasium's own Pendulum-v1 (training seeds 0..3, Gymnasium's validation reset seeds 20000..20199)",
    "the chosen settings scored QLFIS -148.7, FACL -150.9, RGFACL -151.4, and the previous ones QLFIS",
    "-166.8. The port scored the chosen settings about 9 higher (QLFIS -139.5) and the previous ones about",
    "the same (-167.4): its starts come from another random stream, so its figures rank settings but are",
    "not Gymnasium's. The previous scan's 20 validation starts (20000..20019) were too few: with the",
    "previous settings 4 to 10 % of the port's starts ended far from upright (return below -400; QLFIS 29,",
    "FACL 44, RGFACL 80 of 800 at step 0), which 200 starts show and 20 often miss.",
    "",
]


def run_one(env_id: str, algo: str, seed: int) -> dict[str, Any]:
    s = SETTINGS[env_id]
    env = gym.make(env_id)
    agent = FuzzyActorCritic(env, algo=algo, seed=seed, **s["agent"])
    t0, c0 = time.perf_counter(), time.process_time()
    agent.learn(total_episodes=s["episodes"], seed=seed, **s.get("learn", {}))
    wall = time.perf_counter() - t0
    cpu = time.process_time() - c0
    returns = np.asarray(agent.history["returns"])
    best = agent.history.get("best") if agent.history.get("restored_best") else None
    evals = agent.evaluate(EVAL_SEEDS, seed=0)
    return {
        "env": env_id,
        "algo": algo,
        "seed": seed,
        "wall": wall,
        "cpu": cpu,
        "steps": int(agent.history["steps"]),
        "train_returns": returns.tolist(),
        "eval_mean": float(np.mean(evals)),
        "eval_std": float(np.std(evals)),
        "eval_below_400": int(np.sum(evals < -400)),
        "kept_episode": None if best is None else int(best[0]),
        "kept_validation_mean": None if best is None else float(best[1]),
        "agent": agent,
    }


def smooth(x: np.ndarray, k: int) -> np.ndarray:
    if k <= 1 or x.size < k:
        return x
    c = np.cumsum(np.insert(x, 0, 0.0))
    return (c[k:] - c[:-k]) / k


def plot_curves(env_id: str, runs: list[dict[str, Any]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 3.8))
    k = 20 if SETTINGS[env_id]["episodes"] >= 500 else 5
    for algo in ALGOS:
        curves = np.array([smooth(np.asarray(r["train_returns"]), k) for r in runs if r["algo"] == algo])
        x = np.arange(curves.shape[1]) + k
        m = curves.mean(axis=0)
        lo, hi = np.percentile(curves, [10, 90], axis=0)
        ax.plot(x, m, label=algo.upper())
        ax.fill_between(x, lo, hi, alpha=0.2)
    ax.set_xlabel("training episode")
    ax.set_ylabel(f"training return (explored, {k}-episode mean)")
    ax.set_title(f"{env_id}: mean over training seeds, 10-90% band")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_pendulum_surface(agent: FuzzyActorCritic, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    th = np.linspace(-np.pi, np.pi, 121)
    thdot = np.linspace(-8, 8, 121)
    T, W = np.meshgrid(th, thdot)
    obs = np.stack([np.cos(T).ravel(), np.sin(T).ravel(), W.ravel()], axis=1)
    u, _ = agent.predict(obs)
    fig, ax = plt.subplots(figsize=(5.6, 4.2))
    im = ax.pcolormesh(T, W, u.reshape(T.shape), cmap="coolwarm", vmin=-2, vmax=2, shading="auto")
    fig.colorbar(im, ax=ax, label="torque")
    ax.set_xlabel("angle (rad, 0 = upright)")
    ax.set_ylabel("angular velocity (rad/s)")
    ax.set_title(f"learned {agent.algo.upper()} controller, Pendulum-v1")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def fmt_settings(env_id: str) -> str:
    s = SETTINGS[env_id]
    a = dict(s["agent"])
    cfg = a.pop("config")
    for k in ("obs_low", "obs_high"):
        if k in a:
            a[k] = [round(float(v), 4) for v in a[k]]
    if "reward_scale" in a:
        a["reward_scale"] = round(a["reward_scale"], 6)
    out = f"`episodes={s['episodes']}`, `{json.dumps(a)}`, `config={json.dumps(cfg)}`"
    if "learn" in s:
        out += f", `learn(..., {', '.join(f'{k}={v!r}' for k, v in s['learn'].items())})`"
    return out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--seeds", type=int, default=10, help="training seeds per learner (default 10)")
    p.add_argument("--out", type=Path, default=ROOT / "docs", help="folder for gymnasium.md and gymnasium/")
    p.add_argument("--envs", nargs="*", default=list(SETTINGS), help="environment ids")
    args = p.parse_args()
    if args.seeds < 1:
        raise SystemExit("--seeds must be >= 1")
    fig_dir = args.out / "gymnasium"
    fig_dir.mkdir(parents=True, exist_ok=True)
    t_all = time.perf_counter()
    results: dict[str, list[dict[str, Any]]] = {}
    for env_id in args.envs:
        runs = []
        for algo in ALGOS:
            for k in range(args.seeds):
                r = run_one(env_id, algo, TRAIN_SEED0 + k)
                print(
                    f"{env_id} {algo} seed {r['seed']}: eval mean {r['eval_mean']:.1f}, "
                    f"train {r['wall']:.2f} s wall, {r['cpu']:.2f} s CPU",
                    flush=True,
                )
                runs.append(r)
        results[env_id] = runs
    total = time.perf_counter() - t_all

    lines = [
        "# Fuzzy actor-critic on Gymnasium environments",
        "",
        "`rgfacl.FuzzyActorCritic` (Python) runs the Rust agent `fuzzy_core::agent::Agent` through the",
        "Rust episode loop `fuzzy_core::episode`, calling the Gymnasium environment's `step` from Rust.",
        "This page is written by",
        "",
        "    .venv/bin/python python/benchmarks/gym_results.py",
        "",
        f"which took {total:.0f} s in all on this machine ({platform.machine()}, Python {platform.python_version()}, "
        f"gymnasium {gym.__version__}; the machine was shared, so timings vary by up to 2x).",
        "",
        "## Usage",
        "",
        "```python",
        "import gymnasium as gym",
        "from rgfacl import FuzzyActorCritic",
        "",
        'env = gym.make("Pendulum-v1")',
        'agent = FuzzyActorCritic(env, algo="qlfis", n_mfs=9, obs_transform="pendulum_angle",',
        "                         obs_low=[-3.1416, -8.0], obs_high=[3.1416, 8.0], reward_scale=1 / 16,",
        "                         premise_ratio=0.0003,",
        '                         config={"gamma": 0.94, "alpha": 1.0, "beta": 0.1, "sigma_n": 0.45})',
        "agent.learn(total_episodes=1200, seed=0,          # returns self; curves in agent.history",
        "            eval_every=100, eval_episodes=10, keep_best=True)  # best on seeds 10000..10009",
        "action, _ = agent.predict(obs)                     # noise-free, SB3's (action, state) pair",
        "returns = agent.evaluate(100, seed=0)              # noise-free returns from reset seeds 0..99",
        'agent.save("pendulum.json")                        # FuzzyActorCritic.load(path, env=env)',
        "print(agent.actor.to_fll())                        # the trained controller, an rgfacl.Fis",
        "```",
        "",
        "Observations are mapped to `[-input_scale, input_scale]` per component from `obs_low..obs_high`",
        "(default: the observation space's bounds, which must then be finite); one actor FIS per action",
        "component, with its own noise and bounds; the action sent to the environment is clipped to the",
        "action space while the update sees the unclipped explored action; a terminated step bootstraps",
        "nothing, a truncated one bootstraps from the next state's value. `examples/pendulum.ipynb` is a",
        "short walk-through.",
        "",
        "## Protocol",
        "",
        f"- For each learner, {args.seeds} training seeds ({TRAIN_SEED0}..{TRAIN_SEED0 + args.seeds - 1}); each seeds the",
        "  exploration noise and the training reset seeds.",
        f"- After training, the noise-free policy (`predict`) runs one episode from each of the {EVAL_SEEDS} evaluation",
        f"  reset seeds 0..{EVAL_SEEDS - 1}; the score of a training seed is the mean return over them.",
        "- Reported: the mean over training seeds of that score, its spread (standard deviation, minimum and",
        "  maximum over training seeds), the training episodes and the training wall time (median and range).",
        "- Settings were chosen before these runs by manual scans on Rust ports of the two environments, never",
        "  on the evaluation seeds: MountainCar's with `crates/fuzzy-core/examples/pendulum_port.rs` (validation",
        "  reset seeds 20000..20019, training seeds 0..3), Pendulum's with",
        "  `crates/fuzzy-core/examples/pendulum_scan.rs` (validation reset seeds 20000..20199, training seeds",
        "  0..15; see the next section), then checked on Gymnasium's own Pendulum-v1 with training seeds 0..3 and",
        "  its validation reset seeds 20000..20199. One setting per environment serves all three learners.",
        "- On Pendulum-v1 training keeps the best parameters of 12 noise-free evaluations on the validation",
        "  reset seeds 10000..10009 (every 100 episodes); those evaluations count in the training time.",
        "- What mattered most: premise (mean and width) steps must be much smaller than consequent steps",
        "  (`premise_ratio` 3e-4; at 0.05 every learner drove the pendulum to bang-bang torque and never learned),",
        "  and MountainCar needs exploration as wide as the action range (`sigma_n = 1`, noise std 1) to find",
        "  the goal at all (with `sigma_n = 0.3` no episode reached it in 100).",
        "",
    ] + PENDULUM_SCAN
    for env_id, runs in results.items():
        lines += [f"## {env_id}", "", f"Settings: {fmt_settings(env_id)}.", ""]
        lines += [
            "| learner | mean return (100 eval seeds), mean over training seeds | std over training seeds | min .. max | episodes (steps, mean) | training wall time, median (range) | training CPU time, median (range) |",
            "| --- | --- | --- | --- | --- | --- | --- |",
        ]
        for algo in ALGOS:
            rs = [r for r in runs if r["algo"] == algo]
            m = np.array([r["eval_mean"] for r in rs])
            w = np.array([r["wall"] for r in rs])
            c = np.array([r["cpu"] for r in rs])
            st = np.mean([r["steps"] for r in rs])
            lines.append(
                f"| {algo.upper()} | {m.mean():.1f} | {m.std():.1f} | {m.min():.1f} .. {m.max():.1f} | "
                f"{SETTINGS[env_id]['episodes']} ({st:.0f}) | {np.median(w):.2f} s ({w.min():.2f} .. {w.max():.2f} s) | "
                f"{np.median(c):.2f} s ({c.min():.2f} .. {c.max():.2f} s) |"
            )
        slug = "pendulum" if env_id.startswith("Pendulum") else "mountaincar"
        plot_curves(env_id, runs, fig_dir / f"{slug}_curves.png")
        lines += [
            "",
            f"Published Stable-Baselines3 RL-Zoo figures for comparison: {ZOO[env_id]}.",
            "",
            f"![learning curves](gymnasium/{slug}_curves.png)",
            "",
        ]
        if slug == "pendulum":
            best = max((r for r in runs if r["algo"] == "qlfis"), key=lambda r: r["eval_mean"])
            plot_pendulum_surface(best["agent"], fig_dir / "pendulum_surface.png")
            lines += [
                f"The control surface of the QLFIS controller of training seed {best['seed']} (noise-free torque over",
                "angle and angular velocity):",
                "",
                "![control surface](gymnasium/pendulum_surface.png)",
                "",
            ]
    lines += [
        "## Reading the numbers",
        "",
        "- The goals set for this agent: Pendulum-v1 at -200 or better (aim -160) for at least one learner in",
        "  under 10 s of training; MountainCarContinuous-v0 above 90.",
    ]
    for env_id, runs in results.items():
        best_algo = max(ALGOS, key=lambda a: np.mean([r["eval_mean"] for r in runs if r["algo"] == a]))
        bm = np.mean([r["eval_mean"] for r in runs if r["algo"] == best_algo])
        bw = np.median([r["wall"] for r in runs if r["algo"] == best_algo])
        bc = np.median([r["cpu"] for r in runs if r["algo"] == best_algo])
        lines.append(
            f"  {env_id}: best learner {best_algo.upper()}, {bm:.1f} mean return, median training time "
            f"{bw:.2f} s wall ({bc:.2f} s CPU)."
        )
    if "Pendulum-v1" in results:
        runs = results["Pendulum-v1"]
        means = {a: np.mean([r["eval_mean"] for r in runs if r["algo"] == a]) for a in ALGOS}
        met = [a.upper() for a in ALGOS if means[a] >= -160.0]
        lines.append(
            "  The Pendulum-v1 goal of -160 is "
            + (f"met by {', '.join(met)}." if met else f"not met (best {max(means.values()):.1f}).")
        )
    for env_id, runs in results.items():
        bars = (-160.0, -200.0) if env_id.startswith("Pendulum") else (90.0,)
        for bar in bars:
            worse = {a: sum(r["eval_mean"] < bar for r in runs if r["algo"] == a) for a in ALGOS}
            lines.append(
                f"- {env_id}: training seeds scoring below {bar:g}: "
                + ", ".join(f"{a.upper()} {worse[a]} of {args.seeds}" for a in ALGOS)
                + "."
            )
    if "Pendulum-v1" in results:
        runs = results["Pendulum-v1"]
        n_eval = EVAL_SEEDS
        fails = {a: sum(r["eval_below_400"] for r in runs if r["algo"] == a) for a in ALGOS}
        kept = {a: [r["kept_episode"] for r in runs if r["algo"] == a and r["kept_episode"] is not None] for a in ALGOS}
        lines += [
            "- Pendulum-v1: evaluation episodes with a return below -400 (the pendulum not brought up and held),",
            "  of " + f"{args.seeds * n_eval} per learner: "
            + ", ".join(f"{a.upper()} {fails[a]}" for a in ALGOS)
            + ".",
            "- Pendulum-v1: the training seeds below -160: "
            + (
                "; ".join(
                    f"{r['algo'].upper()} seed {r['seed']} ({r['eval_mean']:.1f}; {r['eval_below_400']} of its {n_eval} "
                    "evaluation episodes below -400"
                    + (
                        f"; the mean of the validation evaluation it kept was {r['kept_validation_mean']:.1f}"
                        if r["kept_validation_mean"] is not None
                        else ""
                    )
                    + ")"
                    for r in runs
                    if r["eval_mean"] < -160.0
                )
                or "none"
            )
            + ".",
            "- Pendulum-v1: `keep_best` restored the parameters after episode (median and range over training seeds) "
            + ", ".join(f"{a.upper()} {np.median(kept[a]):.0f} ({min(kept[a])} .. {max(kept[a])})" for a in ALGOS if kept[a])
            + ".",
        ]
    lines += [
        "- Wall times include the Gymnasium environment's own `step` (most of each step's cost) and",
        "  depend on the load of the (shared, 2-core) machine; CPU time, the process's own, is the steadier figure.",
        "  `python/benchmarks/bench_agent.py` measures the agent's share.",
        "- The comparison with RL-Zoo is loose: each of their rows is one trained agent and its spread is over",
        "  evaluation episodes, while the spread here is over training seeds; and their budgets are counted in",
        f"  environment steps (on Pendulum the fuzzy learners use {SETTINGS['Pendulum-v1']['episodes'] * 200 // 1000}k training steps, "
        f"{SETTINGS['Pendulum-v1']['episodes'] * 200 // 20000} times SAC's and TD3's 20k,",
        "  plus the validation episodes of `keep_best`, but each step costs microseconds of CPU instead of a",
        "  neural-network update).",
        "- With `premise_ratio` this small the premises barely move, so QLFIS and FACL differ only by small",
        "  premise steps, and RGFACL differs from QLFIS only by its residual-gradient critic.",
        "",
    ]
    (args.out / "gymnasium.md").write_text("\n".join(lines))
    dump = {
        env_id: [{k: v for k, v in r.items() if k not in ("agent", "train_returns")} for r in runs] for env_id, runs in results.items()
    }
    (fig_dir / "results.json").write_text(json.dumps({"total_seconds": total, "runs": dump}))
    print(f"wrote {args.out / 'gymnasium.md'} ({total:.0f} s)")


if __name__ == "__main__":
    main()
