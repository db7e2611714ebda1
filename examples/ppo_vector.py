"""PPO for the pursuer of game 2 on the native vector environment, in the style of CleanRL's
single-file ``ppo_continuous_action.py`` (Huang et al.), adapted to Gymnasium 1.x's
next-step autoreset.

Not part of the tests and not run by CI: it needs PyTorch (``pip install torch``), which the
project does not depend on. From the repository root, after ``pip install .`` (or
``bash scripts/python_tests.sh``) in an environment that also has torch:

    python examples/ppo_vector.py --num-envs 64 --total-timesteps 2000000

What it does: ``gymnasium.make_vec("rgfacl/PursuitEvasion-v0", num_envs=N, game=2)`` gives
``rgfacl.envs.PursuitEvasionVectorEnv`` (N games stepped in Rust); a Gaussian policy and a value
function, each a 64-64 tanh MLP on the observation $(\\delta_p, \\dot\\delta_p)$, are trained
with clipped PPO and GAE. Every ``--eval-every`` updates the policy (its mean, and sampled) is
evaluated on fixed random starts over full episodes (3000 steps in game 2), beside the
classical pursuer (Eqs. 28-29) once at the start: the share of games captured and the mean
capture time.

Next-step autoreset: after a game's episode ends (terminated or truncated), the next ``step``
resets it, ignores its action and returns reward 0. That step is not a transition of the game,
so it is masked out of the losses, and advantages do not run across it. The observation
returned with ``truncated`` is the true last one, so a truncated episode is bootstrapped from
its value; a terminated (captured) one is not.
"""

from __future__ import annotations

import argparse
import math
import time

import gymnasium as gym
import numpy as np
import torch
import torch.nn as nn
from torch.distributions.normal import Normal

import rgfacl

# Observation scaling: delta in (-pi, pi], delta_dot mostly within a few rad/s.
OBS_SCALE = np.array([1.0 / math.pi, 1.0 / 5.0], dtype=np.float32)


def parse_args() -> argparse.Namespace:
    p = argparse.ArgumentParser(description="PPO pursuer on rgfacl's native vector env (game 2)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--game", type=int, default=2)
    p.add_argument("--num-envs", type=int, default=64)
    p.add_argument("--num-steps", type=int, default=128, help="steps per env per rollout")
    p.add_argument("--max-steps", type=int, default=600, help="episode length in training")
    p.add_argument(
        "--capture-reward", type=float, default=0.0,
        help="bonus on the capturing step in training (the game's capture_reward; 0 = the paper's)",
    )
    p.add_argument("--total-timesteps", type=int, default=2_000_000)
    p.add_argument("--learning-rate", type=float, default=3e-4)
    p.add_argument("--gamma", type=float, default=0.99)
    p.add_argument("--gae-lambda", type=float, default=0.95)
    p.add_argument("--num-minibatches", type=int, default=8)
    p.add_argument("--update-epochs", type=int, default=4)
    p.add_argument("--clip-coef", type=float, default=0.2)
    p.add_argument("--ent-coef", type=float, default=0.0)
    p.add_argument("--vf-coef", type=float, default=0.5)
    p.add_argument("--max-grad-norm", type=float, default=0.5)
    p.add_argument("--eval-every", type=int, default=20, help="updates between evaluations")
    p.add_argument("--eval-games", type=int, default=256)
    p.add_argument("--threads", type=int, default=1, help="torch CPU threads")
    return p.parse_args()


def layer_init(layer: nn.Linear, std: float = math.sqrt(2), bias: float = 0.0) -> nn.Linear:
    nn.init.orthogonal_(layer.weight, std)
    nn.init.constant_(layer.bias, bias)
    return layer


class Agent(nn.Module):
    def __init__(self, u_max: float) -> None:
        super().__init__()
        self.critic = nn.Sequential(
            layer_init(nn.Linear(2, 64)), nn.Tanh(),
            layer_init(nn.Linear(64, 64)), nn.Tanh(),
            layer_init(nn.Linear(64, 1), std=1.0),
        )
        self.actor_mean = nn.Sequential(
            layer_init(nn.Linear(2, 64)), nn.Tanh(),
            layer_init(nn.Linear(64, 64)), nn.Tanh(),
            layer_init(nn.Linear(64, 1), std=0.01),
        )
        self.actor_logstd = nn.Parameter(torch.full((1, 1), math.log(0.5 * u_max)))

    def value(self, x: torch.Tensor) -> torch.Tensor:
        return self.critic(x).squeeze(-1)

    def act(
        self, x: torch.Tensor, action: torch.Tensor | None = None
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]:
        mean = self.actor_mean(x)
        dist = Normal(mean, self.actor_logstd.expand_as(mean).exp())
        if action is None:
            action = dist.sample()
        return action, dist.log_prob(action).sum(-1), dist.entropy().sum(-1), self.value(x)


def evaluate(policy, game: int, n: int, seed: int) -> tuple[float, float]:
    """Share captured and mean capture time (s) over `n` games of the full episode length,
    from the starts of `seed`; `policy` maps observations (n, 2) to steering (n, 1)."""
    env = gym.make_vec(rgfacl.ENV_ID, num_envs=n, game=game)
    obs, _ = env.reset(seed=seed)
    done = np.zeros(n, dtype=bool)
    captured = np.zeros(n, dtype=bool)
    time_s = np.full(n, np.nan)
    while not done.all():
        obs, _, term, trunc, info = env.step(policy(obs))
        new = (term | trunc) & ~done
        captured |= term & new
        time_s[term & new] = info["time"][term & new]
        done |= new
    env.close()
    return float(captured.mean()), float(np.nanmean(time_s)) if captured.any() else math.nan


def main() -> None:
    args = parse_args()
    torch.manual_seed(args.seed)
    torch.set_num_threads(args.threads)
    envs = gym.make_vec(
        rgfacl.ENV_ID,
        num_envs=args.num_envs,
        game=args.game,
        max_steps=args.max_steps,
        config={"capture_reward": args.capture_reward},
    )
    u_max = float(envs.single_action_space.high[0])
    agent = Agent(u_max)
    optimizer = torch.optim.Adam(agent.parameters(), lr=args.learning_rate, eps=1e-5)

    n, t_len = args.num_envs, args.num_steps
    batch_size = n * t_len
    minibatch = batch_size // args.num_minibatches
    updates = args.total_timesteps // batch_size
    scale = torch.as_tensor(OBS_SCALE)

    obs_buf = torch.zeros((t_len, n, 2))
    act_buf = torch.zeros((t_len, n, 1))
    logp_buf = torch.zeros((t_len, n))
    rew_buf = torch.zeros((t_len, n))
    term_buf = torch.zeros((t_len, n))
    done_buf = torch.zeros((t_len, n))
    valid_buf = torch.zeros((t_len, n))
    val_buf = torch.zeros((t_len, n))

    obs_np, _ = envs.reset(seed=args.seed)
    next_obs = torch.as_tensor(obs_np, dtype=torch.float32) * scale
    pending = np.zeros(n, dtype=bool)  # the next step resets these games
    ep_return, ep_len = np.zeros(n), np.zeros(n, dtype=int)
    finished: list[tuple[float, int, bool]] = []

    def mean_policy(o: np.ndarray) -> np.ndarray:
        with torch.no_grad():
            x = torch.as_tensor(o, dtype=torch.float32) * scale
            return agent.actor_mean(x).clamp(-u_max, u_max).numpy().astype(np.float64)

    def sampled_policy(o: np.ndarray) -> np.ndarray:
        with torch.no_grad():
            x = torch.as_tensor(o, dtype=torch.float32) * scale
            return agent.act(x)[0].clamp(-u_max, u_max).numpy().astype(np.float64)

    def classical(o: np.ndarray) -> np.ndarray:
        return np.clip(o[:, :1], -u_max, u_max)

    share, t_cap = evaluate(classical, args.game, args.eval_games, seed=10_000)
    print(f"classical pursuer: captured {share:.0%}, mean capture time {t_cap:.2f} s")
    start = time.perf_counter()
    env_time = 0.0
    for update in range(1, updates + 1):
        for g in optimizer.param_groups:
            g["lr"] = (1.0 - (update - 1.0) / updates) * args.learning_rate
        for t in range(t_len):
            obs_buf[t] = next_obs
            valid_buf[t] = torch.as_tensor(~pending, dtype=torch.float32)
            with torch.no_grad():
                action, logp, _, value = agent.act(next_obs)
            act_buf[t], logp_buf[t], val_buf[t] = action, logp, value
            u = action.clamp(-u_max, u_max).numpy().astype(np.float64)
            t0 = time.perf_counter()
            obs_np, reward, term, trunc, _ = envs.step(u)
            env_time += time.perf_counter() - t0
            rew_buf[t] = torch.as_tensor(reward, dtype=torch.float32)
            term_buf[t] = torch.as_tensor(term, dtype=torch.float32)
            done_buf[t] = torch.as_tensor(term | trunc, dtype=torch.float32)
            next_obs = torch.as_tensor(obs_np, dtype=torch.float32) * scale
            stepped = ~pending
            ep_return[stepped] += reward[stepped]
            ep_len[stepped] += 1
            pending = term | trunc
            for i in np.flatnonzero(pending):
                finished.append((float(ep_return[i]), int(ep_len[i]), bool(term[i])))
                ep_return[i], ep_len[i] = 0.0, 0

        with torch.no_grad():
            next_value = agent.value(next_obs)
            adv = torch.zeros((t_len, n))
            last = torch.zeros(n)
            for t in reversed(range(t_len)):
                v_next = next_value if t == t_len - 1 else val_buf[t + 1]
                delta = rew_buf[t] + args.gamma * v_next * (1.0 - term_buf[t]) - val_buf[t]
                last = delta + args.gamma * args.gae_lambda * (1.0 - done_buf[t]) * last
                last = last * valid_buf[t]  # a reset step is no transition
                adv[t] = last
            returns = adv + val_buf

        b_obs, b_act = obs_buf.reshape(-1, 2), act_buf.reshape(-1, 1)
        b_logp, b_adv = logp_buf.reshape(-1), adv.reshape(-1)
        b_ret, b_val, b_valid = returns.reshape(-1), val_buf.reshape(-1), valid_buf.reshape(-1)
        idx = np.arange(batch_size)
        for _ in range(args.update_epochs):
            np.random.shuffle(idx)
            for s in range(0, batch_size, minibatch):
                mb = torch.as_tensor(idx[s : s + minibatch])
                w = b_valid[mb]
                count = w.sum().clamp(min=1.0)
                _, logp, entropy, value = agent.act(b_obs[mb], b_act[mb])
                ratio = (logp - b_logp[mb]).exp()
                a = b_adv[mb]
                mean = (a * w).sum() / count
                std = (((a - mean) ** 2 * w).sum() / count).sqrt()
                a = (a - mean) / (std + 1e-8)
                pg = torch.max(-a * ratio, -a * ratio.clamp(1 - args.clip_coef, 1 + args.clip_coef))
                v_loss = 0.5 * (value - b_ret[mb]) ** 2
                loss = ((pg - args.ent_coef * entropy + args.vf_coef * v_loss) * w).sum() / count
                optimizer.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(agent.parameters(), args.max_grad_norm)
                optimizer.step()

        if update % args.eval_every == 0 or update == updates:
            steps = update * batch_size
            recent = finished[-200:]
            cap = np.mean([c for _, _, c in recent]) if recent else math.nan
            ret = np.mean([r for r, _, _ in recent]) if recent else math.nan
            share, t_cap = evaluate(mean_policy, args.game, args.eval_games, seed=10_000)
            s_share, s_cap = evaluate(sampled_policy, args.game, args.eval_games, seed=10_000)
            wall = time.perf_counter() - start
            print(
                f"update {update}/{updates} steps {steps:,} | train: return {ret:.1f}, "
                f"captured {cap:.0%} | eval mean policy: captured {share:.0%}, {t_cap:.2f} s; "
                f"sampled: {s_share:.0%}, {s_cap:.2f} s | "
                f"{steps / wall:,.0f} steps/s ({env_time / wall:.0%} in env.step)",
                flush=True,
            )
    envs.close()


if __name__ == "__main__":
    main()
