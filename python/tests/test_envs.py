"""The Gymnasium environment (rgfacl/PursuitEvasion-v0) and the PettingZoo parallel env of game 3:
the libraries' own checkers, determinism bit for bit, agreement with rgfacl.play, arguments."""

from __future__ import annotations

import math
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import rgfacl
from rgfacl.envs import PursuitEvasionEnv


def classical(obs: np.ndarray) -> np.ndarray:
    """Eqs. 28-29 from the observation: steer by delta, saturated."""
    return np.clip(obs[:1], -0.5, 0.5)


def test_registered_on_import() -> None:
    assert rgfacl.ENV_ID == "rgfacl/PursuitEvasion-v0"
    assert rgfacl.ENV_ID in gym.registry


@pytest.mark.parametrize("game", [1, 2, 3])
def test_gymnasium_check_env_unwrapped_and_wrapped(game: int) -> None:
    env = gym.make(rgfacl.ENV_ID, game=game, render_mode="rgb_array")
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the checker's warnings are failures here
        check_env(env.unwrapped, skip_render_check=False)
    with pytest.warns(UserWarning, match="different from the unwrapped version"):
        check_env(env, skip_render_check=False)
    env.close()


def test_spaces_follow_the_config() -> None:
    env = PursuitEvasionEnv(game=2, config={"dt": 0.1, "pursuer": {"max_steer": 0.4}})
    assert env.action_space.shape == (1,) and env.action_space.high[0] == 0.4
    assert env.observation_space.dtype == np.float64
    assert np.array_equal(env.observation_space.high, [np.pi, np.pi / 0.1])
    assert env.max_steps == 3000 and PursuitEvasionEnv(game=1).max_steps == 600


def rollout(env: gym.Env, seed: int, steps: int) -> dict[str, np.ndarray]:
    obs, info = env.reset(seed=seed)
    out = {"obs": [obs], "reward": [], "start": np.array(info["evader_start"])}
    for _ in range(steps):
        obs, reward, term, trunc, _ = env.step(env.action_space.sample())
        out["obs"].append(obs)
        out["reward"].append(reward)
        if term or trunc:
            break
    return {k: np.array(v) for k, v in out.items()}


def test_same_seed_same_arrays_bit_for_bit() -> None:
    runs = []
    for _ in range(2):
        env = gym.make(rgfacl.ENV_ID, game=2)
        env.action_space.seed(123)
        runs.append(rollout(env, seed=42, steps=300))
    for k in runs[0]:
        assert runs[0][k].tobytes() == runs[1][k].tobytes(), k
    env = gym.make(rgfacl.ENV_ID, game=2)
    env.action_space.seed(123)
    other = rollout(env, seed=43, steps=300)
    assert other["start"].tobytes() != runs[0]["start"].tobytes()


def test_random_starts_respect_range_and_distance() -> None:
    env = PursuitEvasionEnv(start_range=5.0, min_start_distance=3.0)
    env.reset(seed=0)
    for _ in range(200):
        _, info = env.reset()
        x, y = info["evader_start"]
        assert abs(x) <= 5.0 and abs(y) <= 5.0 and np.hypot(x, y) >= 3.0


def test_env_with_classical_actions_reproduces_play() -> None:
    for game, start in [(1, (-10.0, -6.0)), (2, (6.0, 9.0))]:
        expected = rgfacl.play(game, evader_start=start)
        env = gym.make(rgfacl.ENV_ID, game=game)
        obs, _ = env.reset(options={"evader_start": start})
        steps, total = 0, 0.0
        while True:
            obs, reward, terminated, truncated, info = env.step(classical(obs))
            steps += 1
            total += reward
            if terminated or truncated:
                break
        assert steps == expected["steps"]
        assert terminated == expected["captured"] and truncated == (not expected["captured"])
        assert info["distance"] == expected["final_distance"]
        # rewards telescope: sum = (D_0 - D_T) / ((V_p + V_e) T)
        d = expected["path"]["d"]
        assert total == pytest.approx((d[0] - d[-1]) / (3.0 * 0.05), rel=1e-9)


def test_render_rgb_array() -> None:
    env = gym.make(rgfacl.ENV_ID, game=1, render_mode="rgb_array")
    obs, _ = env.reset(seed=3)
    frames = [env.render()]
    for _ in range(50):
        obs, *_ = env.step(classical(obs))
    frames.append(env.render())
    for f in frames:
        assert f.shape == (400, 400, 3) and f.dtype == np.uint8
    assert not np.array_equal(frames[0], frames[1])
    # both robots' colours are drawn
    for rgb in [(214, 39, 40), (31, 119, 180)]:
        assert np.all(frames[1] == rgb, axis=-1).any()
    with pytest.warns(UserWarning, match="without a render_mode"):
        assert PursuitEvasionEnv().render() is None


@pytest.mark.parametrize(
    "kwargs,message",
    [
        (dict(game=5), "the paper has no game 5"),
        (dict(evader="sneaky"), 'unknown strategy "sneaky"'),
        (dict(max_steps=0), "max_steps must be a whole number >= 1"),
        (dict(max_steps=2.5), "max_steps must be a whole number >= 1"),
        (dict(config={"dt": 0.0}), "`dt` must be a finite number > 0"),
        (dict(start_range=-1.0), "start_range must be a finite number > 0"),
        (dict(min_start_distance=20.0), "min_start_distance must be >= 0 and below start_range"),
        (dict(render_mode="human"), "render_mode='human' is not supported: a window would need pygame"),
    ],
)
def test_bad_env_arguments_raise_value_error(kwargs, message) -> None:
    with pytest.raises(ValueError) as info:
        PursuitEvasionEnv(**kwargs)
    assert message in str(info.value)


def test_bad_actions_and_options_raise_value_error() -> None:
    env = PursuitEvasionEnv()
    with pytest.raises(ValueError, match="must be two numbers"):
        env.reset(options={"evader_start": (1.0,)})
    with pytest.raises(ValueError, match=r"evader_start must be two finite numbers within \+-10000 m"):
        env.reset(options={"evader_start": (1.0, float("nan"))})
    env.reset(seed=0)
    with pytest.raises(ValueError, match="u_p must be a finite steering angle"):
        env.step(np.array([np.nan]))


# -- PettingZoo -------------------------------------------------------------------------------

pettingzoo = pytest.importorskip("pettingzoo")


def test_pettingzoo_parallel_api_test() -> None:
    from pettingzoo.test import parallel_api_test

    from rgfacl.envs import PursuitEvasionParallelEnv

    parallel_api_test(PursuitEvasionParallelEnv(max_steps=200), num_cycles=1000)
    parallel_api_test(PursuitEvasionParallelEnv(), num_cycles=300)


def test_parallel_env_rewards_and_observations() -> None:
    from rgfacl.envs import PursuitEvasionParallelEnv

    env = PursuitEvasionParallelEnv(render_mode="rgb_array")
    obs, infos = env.reset(seed=5, options={"evader_start": (-10.0, -10.0)})
    assert env.agents == ["pursuer", "evader"]
    assert env.action_space("evader").high[0] == 1.0 and env.action_space("pursuer").high[0] == 0.5
    expected = rgfacl.play(3, evader_start=(-10.0, -10.0))
    steps = 0
    while env.agents:
        actions = {"pursuer": np.clip(obs["pursuer"][:1], -0.5, 0.5), "evader": np.clip(obs["evader"][:1], -1, 1)}
        obs, rewards, terms, truncs, infos = env.step(actions)
        assert rewards["evader"] == -rewards["pursuer"]
        steps += 1
    assert steps == expected["steps"] and terms["pursuer"] == expected["captured"]
    assert infos["pursuer"]["distance"] == expected["final_distance"]
    assert env.render().shape == (400, 400, 3)
    with pytest.raises(ValueError, match="call reset"):
        env.step(actions)


def test_parallel_env_same_seed_same_arrays() -> None:
    from rgfacl.envs import PursuitEvasionParallelEnv

    def run(seed: int) -> np.ndarray:
        env = PursuitEvasionParallelEnv(max_steps=100)
        obs, _ = env.reset(seed=seed)
        rng = np.random.default_rng(seed)
        rows = []
        while env.agents:
            obs, rewards, *_ = env.step({a: rng.uniform(-1, 1, 1) for a in env.agents})
            rows.append(np.concatenate([obs["pursuer"], obs["evader"], [rewards["pursuer"]]]))
        return np.array(rows)

    assert run(9).tobytes() == run(9).tobytes()
    assert run(9).tobytes() != run(10).tobytes()


def test_starts_come_from_rusts_environment_and_numpys_stream() -> None:
    # The Gymnasium and PettingZoo environments wrap Rust's GameEnv (one start sampler, one
    # truncation rule, one check); its stream is numpy's: a seeded reset draws what
    # np.random.default_rng(seed).uniform(-R, R, size=2) draws (redrawn when too close).
    from rgfacl.envs import PursuitEvasionParallelEnv

    for seed in (0, 3, 12345, 2**70 + 1):
        rng = np.random.default_rng(seed)
        while True:
            want = rng.uniform(-10.0, 10.0, size=2)
            if math.hypot(*want) >= 2.0:
                break
        _, info = PursuitEvasionEnv().reset(seed=seed)
        assert info["evader_start"] == (want[0], want[1])
        _, infos = PursuitEvasionParallelEnv().reset(seed=seed)
        assert infos["pursuer"]["evader_start"] == (want[0], want[1])
        raw = rgfacl._core.GameEnv()
        raw.seed(seed)
        assert raw.reset() == (want[0], want[1])
    with pytest.raises(ValueError, match="start_range must be a finite number > 0, got -1"):
        PursuitEvasionParallelEnv(start_range=-1.0)
    with pytest.raises(ValueError, match="seed must be a whole number"):
        rgfacl._core.GameEnv().seed(2**130)
