"""rgfacl.FuzzyActorCritic on Gymnasium environments: learning, custom envs, determinism, bad
input, persistence."""

from __future__ import annotations

import json
import pickle
from typing import Any

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")
from gymnasium import spaces  # noqa: E402

import rgfacl  # noqa: E402
from rgfacl import FuzzyActorCritic  # noqa: E402
from rgfacl.agent import pendulum_angle  # noqa: E402

PENDULUM_RANGE = {"obs_low": [-np.pi, -8.0], "obs_high": [np.pi, 8.0]}


def pendulum_agent(algo: str = "qlfis", **kw: Any) -> FuzzyActorCritic:
    env = gym.make("Pendulum-v1")
    settings: dict[str, Any] = dict(
        n_mfs=7,
        obs_transform="pendulum_angle",
        reward_scale=1 / 16,
        premise_ratio=0.0003,
        config={"gamma": 0.9, "alpha": 0.5, "beta": 0.1, "sigma_n": 0.3},
    )
    settings.update(PENDULUM_RANGE)
    settings.update(kw)
    return FuzzyActorCritic(env, algo=algo, **settings)


class PointEnv(gym.Env):  # type: ignore[misc]
    """A point in the plane pushed by a 2-D action; unbounded observations; reward -|p|^2;
    terminated inside radius 0.1, truncated after 40 steps. `bad` makes step return a wrong
    observation."""

    def __init__(self, bad: str | None = None) -> None:
        self.observation_space = spaces.Box(-np.inf, np.inf, shape=(2,), dtype=np.float64)
        self.action_space = spaces.Box(-0.1, 0.1, shape=(2,), dtype=np.float64)
        self.bad = bad
        self.p = np.zeros(2)
        self.t = 0
        self.actions: list[np.ndarray] = []

    def reset(self, *, seed: int | None = None, options: Any = None) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        self.p = self.np_random.uniform(-1.0, 1.0, size=2)
        self.t = 0
        return self.p.copy(), {}

    def step(self, action: np.ndarray) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        a = np.asarray(action)
        assert a.shape == (2,)
        self.actions.append(a.copy())
        self.p = self.p + a
        self.t += 1
        d2 = float(self.p @ self.p)
        obs: Any = self.p.copy()
        if self.bad == "nan":
            obs = np.array([np.nan, 0.0])
        elif self.bad == "shape":
            obs = np.zeros(3)
        return obs, -d2, d2 < 0.01, self.t >= 40, {}


def test_fuzzy_actor_critic_is_exported() -> None:
    assert rgfacl.FuzzyActorCritic is FuzzyActorCritic


def test_pendulum_quick_learn_beats_random() -> None:
    env = gym.make("Pendulum-v1")
    rng = np.random.default_rng(0)
    random_returns = []
    for s in range(5):
        env.reset(seed=50_000 + s)
        total, done = 0.0, False
        while not done:
            _, r, term, trunc, _ = env.step(rng.uniform(-2, 2, size=1))
            total += float(r)
            done = term or trunc
        random_returns.append(total)
    agent = pendulum_agent().learn(total_episodes=150, seed=1)
    assert agent.num_episodes == 150
    assert agent.history["returns"].shape == (150,)
    learned = agent.evaluate(5, seed=50_000)
    assert learned.shape == (5,)
    assert np.mean(learned) > np.mean(random_returns) + 100, (learned, random_returns)


def test_custom_env_with_2d_action_and_explicit_ranges() -> None:
    env = PointEnv()
    agent = FuzzyActorCritic(
        env,
        algo="rgfacl",
        n_mfs=5,
        obs_low=[-1.5, -1.5],
        obs_high=[1.5, 1.5],
        config={"gamma": 0.9, "alpha": 0.1, "beta": 0.05, "sigma_n": 0.5},
    )
    before = agent.evaluate(10, seed=700)
    agent.learn(total_episodes=200, seed=3)
    after = agent.evaluate(10, seed=700)
    assert np.mean(after) > 0.5 * np.mean(before), (before, after)
    action, state = agent.predict(np.array([0.5, -0.5]))
    assert action.shape == (2,) and state is None
    assert np.all(np.abs(action) <= 0.1)
    batch, _ = agent.predict(np.array([[0.5, -0.5], [0.0, 0.2], [-3.0, 9.0]]))
    assert batch.shape == (3, 2)
    np.testing.assert_array_equal(batch[0], action)
    # actions sent to the env were clipped to the space
    assert all(np.all(np.abs(a) <= 0.1) for a in env.actions)
    assert len(agent.actors) == 2
    # the actors are FIS over raw observations: same (unclipped) output as predict
    x = np.array([0.3, 0.4])
    z = np.clip([f.evaluate(x) for f in agent.actors], -0.1, 0.1)
    np.testing.assert_allclose(z, agent.predict(x)[0], atol=1e-9)
    assert "[System]" in agent.actor.to_fll() or "Engine:" in agent.actor.to_fll()


def test_same_seed_gives_bit_identical_parameters() -> None:
    a = pendulum_agent(algo="rgfacl").learn(total_episodes=20, seed=7)
    b = pendulum_agent(algo="rgfacl").learn(total_episodes=20, seed=7)
    c = pendulum_agent(algo="rgfacl").learn(total_episodes=20, seed=8)
    assert a.params().tobytes() == b.params().tobytes()
    assert a.params().tobytes() != c.params().tobytes()
    np.testing.assert_array_equal(a.history["returns"], b.history["returns"])


def test_save_load_and_pickle_round_trip_exactly(tmp_path: Any) -> None:
    agent = pendulum_agent(algo="facl").learn(total_episodes=10, seed=2)
    path = tmp_path / "agent.json"
    agent.save(path)
    loaded = FuzzyActorCritic.load(path, env=gym.make("Pendulum-v1"))
    assert loaded.params().tobytes() == agent.params().tobytes()
    assert loaded.num_episodes == agent.num_episodes == 10
    unpickled = pickle.loads(pickle.dumps(agent))
    assert unpickled.params().tobytes() == agent.params().tobytes()
    core = pickle.loads(pickle.dumps(agent.core))
    assert core.params().tobytes() == agent.params().tobytes()
    # training continues identically (same noise position and schedules)
    unpickled.env = gym.make("Pendulum-v1")
    agent.learn(total_episodes=5)
    loaded.learn(total_episodes=5)
    unpickled.learn(total_episodes=5)
    assert loaded.params().tobytes() == agent.params().tobytes()
    assert unpickled.params().tobytes() == agent.params().tobytes()
    obs = np.array([1.0, 0.0, 0.5])
    np.testing.assert_array_equal(loaded.predict(obs)[0], agent.predict(obs)[0])


def test_save_is_atomic_and_bad_files_are_value_errors(tmp_path: Any) -> None:
    agent = pendulum_agent(algo="facl")
    path = tmp_path / "agent.json"
    path.write_text("earlier\n")
    with pytest.raises(OSError):
        agent.save(tmp_path / "no-such-dir" / "agent.json")
    agent.save(path)
    assert [p.name for p in tmp_path.iterdir()] == ["agent.json"]  # no temporary file left
    state = json.loads(path.read_text())
    for key in ("agent", "algo"):
        broken = tmp_path / f"no-{key}.json"
        broken.write_text(json.dumps({k: v for k, v in state.items() if k != key}))
        with pytest.raises(ValueError, match=f"saved agent has no '{key}' entry"):
            FuzzyActorCritic.load(broken)


def test_unnamed_transform_cannot_be_saved(tmp_path: Any) -> None:
    agent = pendulum_agent(obs_transform=lambda o: pendulum_angle(o))
    with pytest.raises(ValueError, match="unnamed callable"):
        agent.save(tmp_path / "a.json")


def test_callback_can_stop_and_keep_best_restores() -> None:
    seen: list[dict[str, Any]] = []

    def cb(p: dict[str, Any]) -> bool:
        seen.append(p)
        return p["episode"] < 5

    agent = pendulum_agent().learn(total_episodes=50, seed=0, callback=cb)
    assert len(seen) == 6 and agent.history["stopped"]
    agent = pendulum_agent().learn(total_episodes=30, seed=0, eval_every=10, eval_episodes=3, keep_best=True)
    best_episode, best = agent.history["best"]
    assert agent.history["restored_best"]
    assert best == pytest.approx(np.max(agent.history["eval_means"]))
    assert np.mean(agent.evaluate(3, seed=10_000)) == best


def test_hand_written_loop_matches_act_and_observe() -> None:
    env = gym.make("Pendulum-v1")
    agent = pendulum_agent()
    core = agent.core
    core.begin_episode()
    obs, _ = env.reset(seed=0)
    action = core.act(pendulum_angle(obs))
    steps = 0
    while action is not None:
        obs, r, term, trunc, _ = env.step(action)
        action = core.observe(float(r), pendulum_angle(obs), term, trunc)
        steps += 1
    assert steps == 200 and core.episodes == 1


@pytest.mark.parametrize(
    "make, match",
    [
        (lambda: FuzzyActorCritic(gym.make("CartPole-v1")), "action_space must be a gymnasium.spaces.Box"),
        (lambda: FuzzyActorCritic(PointEnv()), "infinite bounds.*obs_low and obs_high"),
        (lambda: FuzzyActorCritic(PointEnv(), obs_low=[-1, -1, -1], obs_high=[1, 1, 1]), "obs_low has length 3"),
        (lambda: FuzzyActorCritic(PointEnv(), obs_low=[-1, 1], obs_high=[1, 1]), "component 1.*low < high"),
        (lambda: FuzzyActorCritic(PointEnv(), obs_low=[-1, -1], obs_high=[1, 1, 2]), "obs_low and obs_high"),
        (lambda: FuzzyActorCritic(PointEnv(), obs_low=[-1, -1], obs_high=[1]), "obs_low and obs_high"),
        (lambda: pendulum_agent(algo="ddpg"), "algo must be one of"),
        (lambda: pendulum_agent(n_mfs=0), "n_mfs"),
        (lambda: pendulum_agent(config={"gama": 0.9}), "unknown key 'gama'"),
        (lambda: pendulum_agent(config={"gamma": 1.5}), "gamma"),
        (lambda: pendulum_agent(reward_scale=0.0), "reward_scale"),
        (lambda: pendulum_agent(obs_transform="nope"), "obs_transform"),
        (lambda: pendulum_agent(obs_low=None, obs_high=None), "obs_transform"),
        (lambda: pendulum_agent(config={"gamma": float("nan")}), r"config\['gamma'\] = nan is not finite"),
        (lambda: pendulum_agent(config={"alpha": float("inf")}), r"config\['alpha'\].* = inf is not finite"),
        (lambda: pendulum_agent(noise_scale=[float("nan")]), r"noise_scale\[0\] = nan is not finite"),
    ],
)
def test_bad_construction_is_a_value_error(make: Any, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        make()


def test_too_many_rules_names_n_h_and_count() -> None:
    with pytest.raises(ValueError, match=r"3\^40 = 12157665459056928801 rules"):
        FuzzyActorCritic(None, n_mfs=3, obs_low=[-1] * 40, obs_high=[1] * 40, act_low=[-1], act_high=[1])


def test_bad_actions_and_observations_at_run_time() -> None:
    class MatrixAction(PointEnv):
        def __init__(self) -> None:
            super().__init__()
            self.action_space = spaces.Box(-1.0, 1.0, shape=(2, 2))

    with pytest.raises(ValueError, match="action_space must be a 1-D Box"):
        FuzzyActorCritic(MatrixAction(), obs_low=[-1, -1], obs_high=[1, 1])
    ranges = {"obs_low": [-1, -1], "obs_high": [1, 1]}
    with pytest.raises(ValueError, match=r"observation\[0\] = NaN|next observation\[0\] = NaN"):
        FuzzyActorCritic(PointEnv(bad="nan"), **ranges).learn(total_episodes=1, seed=0)
    with pytest.raises(ValueError, match="has 3 values, the agent expects 2"):
        FuzzyActorCritic(PointEnv(bad="shape"), **ranges).learn(total_episodes=1, seed=0)
    agent = FuzzyActorCritic(PointEnv(), **ranges)
    with pytest.raises(ValueError, match=r"obs must have shape \(2,\)"):
        agent.predict(np.zeros(3))
    with pytest.raises(ValueError, match=r"observation\[1\] = NaN"):
        agent.predict(np.array([0.0, np.nan]))
    with pytest.raises(ValueError, match="learn\\(\\) needs a preceding act"):
        agent.core.begin_episode()
        agent.core.learn_step(0.0, np.zeros(2), False)
    with pytest.raises(ValueError, match="total_episodes"):
        agent.learn(total_episodes=0)
    with pytest.raises(ValueError, match="eval_episodes"):
        agent.learn(total_episodes=2, eval_every=1, eval_episodes=0)
    with pytest.raises(ValueError, match="deterministic"):
        agent.predict(np.zeros(2), deterministic=False)
    with pytest.raises(ValueError, match="max_steps"):
        agent.learn(total_episodes=1, max_steps=-3)

    class NanReward(PointEnv):
        def step(self, action: np.ndarray) -> tuple[Any, float, bool, bool, dict[str, Any]]:
            obs, _, term, trunc, info = super().step(action)
            return obs, float("nan"), term, trunc, info

    with pytest.raises(ValueError, match="reward"):
        FuzzyActorCritic(NanReward(), **ranges).learn(total_episodes=1, seed=0)


def test_max_steps_truncates_an_env_without_time_limit() -> None:
    class Endless(PointEnv):
        def step(self, action: np.ndarray) -> tuple[Any, float, bool, bool, dict[str, Any]]:
            obs, r, _, _, info = super().step(action)
            return obs, r, False, False, info

    agent = FuzzyActorCritic(Endless(), obs_low=[-1, -1], obs_high=[1, 1], n_mfs=3)
    agent.learn(total_episodes=3, seed=0, max_steps=25)
    assert agent.history["steps"] == 75


def test_pendulum_notebook_executes(monkeypatch: pytest.MonkeyPatch) -> None:
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    from pathlib import Path

    monkeypatch.setenv("MPLBACKEND", "Agg")
    examples = Path(__file__).resolve().parents[2] / "examples"
    nb = nbformat.read(examples / "pendulum.ipynb", as_version=4)
    client = nbclient.NotebookClient(
        nb, timeout=120, kernel_name="python3", resources={"metadata": {"path": str(examples)}}
    )
    client.execute()
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
    assert not [o for o in outputs if o.output_type == "error"]
    text = "".join(o.get("text", "") for o in outputs)
    assert "trained 300 episodes" in text
    assert "identical parameters after load: True" in text
    before = float(text.split("before training: mean return over 10 seeds")[1].split()[0])
    after = float(text.split("after training: mean return over 10 seeds")[1].split()[0])
    assert after > before
