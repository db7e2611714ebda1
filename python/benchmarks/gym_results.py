"""Regenerate docs/gymnasium.md and docs/gymnasium/*.png: RGFACL, QLFIS and FACL
(rgfacl.FuzzyActorCritic) on Gymnasium's Pendulum-v1 and MountainCarContinuous-v0.

    .venv/bin/python python/benchmarks/gym_results.py            # full run, writes docs/
    .venv/bin/python python/benchmarks/gym_results.py --seeds 2 --out /tmp/gym   # smoke run

For every (environment, learner) pair: train once per training seed (100, 101, ...), time the
training, then run the noise-free policy from the 100 evaluation reset seeds 0..99. The settings
below were chosen before this script ran, on validation reset seeds (20000..20019) with a Rust
port of the two environments (crates/fuzzy-core/examples/pendulum_port.rs); the evaluation seeds
played no part in choosing them.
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
        "episodes": 1000,
        "agent": dict(
            n_mfs=9,
            obs_transform="pendulum_angle",
            obs_low=[-np.pi, -8.0],
            obs_high=[np.pi, 8.0],
            reward_scale=1 / 16,
            premise_ratio=0.0003,
            config={"gamma": 0.9, "alpha": 0.5, "beta": 0.1, "sigma_n": 0.3},
        ),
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


def run_one(env_id: str, algo: str, seed: int) -> dict[str, Any]:
    s = SETTINGS[env_id]
    env = gym.make(env_id)
    agent = FuzzyActorCritic(env, algo=algo, seed=seed, **s["agent"])
    t0, c0 = time.perf_counter(), time.process_time()
    agent.learn(total_episodes=s["episodes"], seed=seed)
    wall = time.perf_counter() - t0
    cpu = time.process_time() - c0
    returns = np.asarray(agent.history["returns"])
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
    return f"`episodes={s['episodes']}`, `{json.dumps(a)}`, `config={json.dumps(cfg)}`"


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
        '                         config={"gamma": 0.9, "alpha": 0.5, "beta": 0.1, "sigma_n": 0.3})',
        "agent.learn(total_episodes=1000, seed=0)          # returns self; curves in agent.history",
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
        "- Settings were chosen before these runs by a small manual scan (discount, critic and actor rates,",
        "  exploration, premise rate ratio) on the Rust port of the two environments",
        "  (`crates/fuzzy-core/examples/pendulum_port.rs`), scored on validation reset seeds 20000..20019 with",
        "  training seeds 0..3, never on the evaluation seeds. One setting per environment serves all three learners.",
        "- What mattered most: premise (mean and width) steps must be much smaller than consequent steps",
        "  (`premise_ratio` 3e-4; at 0.05 every learner drove the pendulum to bang-bang torque and never learned),",
        "  and MountainCar needs exploration as wide as the action range (`sigma_n = 1`, noise std 1) to find",
        "  the goal at all (with `sigma_n = 0.3` no episode reached it in 100).",
        "",
    ]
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
    for env_id, runs in results.items():
        bar = -200.0 if env_id.startswith("Pendulum") else 90.0
        worse = {a: sum(r["eval_mean"] < bar for r in runs if r["algo"] == a) for a in ALGOS}
        lines.append(
            f"- {env_id}: training seeds scoring below {bar:g}: "
            + ", ".join(f"{a.upper()} {worse[a]} of {args.seeds}" for a in ALGOS)
            + "."
        )
    lines += [
        "- On Pendulum-v1 a few training seeds end with a controller that fails from some of the evaluation",
        "  starts (their mean is far below the others'); evaluating on 10 validation starts during training",
        "  and keeping the best parameters (`learn(eval_every=..., keep_best=True)`) did not catch them in a",
        "  spot check, since those validation starts all succeeded.",
        "- Wall times include the Gymnasium environment's own `step` (most of each step's cost) and",
        "  depend on the load of the (shared, 2-core) machine; CPU time, the process's own, is the steadier figure.",
        "  `python/benchmarks/bench_agent.py` measures the agent's share.",
        "- The comparison with RL-Zoo is loose: each of their rows is one trained agent and its spread is over",
        "  evaluation episodes, while the spread here is over training seeds; and their budgets are counted in",
        "  environment steps (on Pendulum the fuzzy learners use 200k steps, ten times SAC's and TD3's 20k, but",
        "  each step costs microseconds of CPU instead of a neural-network update).",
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
