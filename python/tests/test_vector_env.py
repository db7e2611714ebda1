"""The native vector environment (rgfacl.envs.PursuitEvasionVectorEnv) against Gymnasium's
SyncVectorEnv over single environments: same seeds and actions, same everything."""

from __future__ import annotations

import math
import warnings
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode, SyncVectorEnv

import rgfacl
from rgfacl import _core
from rgfacl.envs import PursuitEvasionVectorEnv


def make_pair(n: int, **kwargs: Any) -> tuple[PursuitEvasionVectorEnv, SyncVectorEnv]:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        native = gym.make_vec(
            rgfacl.ENV_ID, num_envs=n, vectorization_mode="vector_entry_point", **kwargs
        )
        sync = gym.make_vec(rgfacl.ENV_ID, num_envs=n, vectorization_mode="sync", **kwargs)
    assert isinstance(native, PursuitEvasionVectorEnv)
    assert isinstance(sync, SyncVectorEnv)
    return native, sync


def assert_infos_equal(a: dict[str, Any], b: dict[str, Any], where: str) -> None:
    assert a.keys() == b.keys(), f"{where}: keys {sorted(a)} vs {sorted(b)}"
    for key, va in a.items():
        vb = b[key]
        assert va.dtype == vb.dtype, f"{where}: {key} dtype {va.dtype} vs {vb.dtype}"
        if va.dtype == object:
            assert va.tolist() == vb.tolist(), f"{where}: {key}"
        else:
            np.testing.assert_array_equal(va, vb, err_msg=f"{where}: {key}")


def run_both(
    n: int, steps: int, seed: int, action_dtype: Any = np.float64, flat: bool = False, **kwargs: Any
) -> dict[str, int]:
    """Steps both vector envs with the same actions (a noisy classical pursuer computed from
    the observations), asserting equal results at every step; counts what happened."""
    native, sync = make_pair(n, **kwargs)
    obs_n, info_n = native.reset(seed=seed)
    obs_s, info_s = sync.reset(seed=seed)
    np.testing.assert_array_equal(obs_n, obs_s)
    assert_infos_equal(info_n, info_s, "reset")
    rng = np.random.default_rng(seed + 1000)
    counts = {"terminated": 0, "truncated": 0, "autoresets": 0}
    for t in range(steps):
        u = np.clip(obs_s[:, :1] + rng.normal(0.0, 0.3, size=(n, 1)), -0.5, 0.5)
        u = u.astype(action_dtype)
        out_s = sync.step(u)
        out_n = native.step(u.reshape(n) if flat else u)
        for name, a, b in zip(("obs", "reward", "terminated", "truncated"), out_n, out_s):
            assert a.dtype == b.dtype, f"step {t}: {name} dtype"
            assert a.shape == b.shape, f"step {t}: {name} shape"
            np.testing.assert_array_equal(a, b, err_msg=f"step {t}: {name}")
        assert_infos_equal(out_n[4], out_s[4], f"step {t}")
        obs_s = out_s[0]
        counts["terminated"] += int(out_s[2].sum())
        counts["truncated"] += int(out_s[3].sum())
        counts["autoresets"] += int(out_s[4].get("_evader_start", np.zeros(n, bool)).sum())
    native.close()
    sync.close()
    return counts


@pytest.mark.parametrize("game", [1, 2, 3])
def test_trajectories_equal_sync_vector_env_through_autoresets(game: int) -> None:
    # Starts within 1.5 m and 40-step episodes: both captures and truncations happen (the
    # intelligent evader of game 2 is caught least often).
    n = 4
    counts = run_both(
        n, 500, seed=11 * game, game=game, max_steps=40, start_range=1.5, min_start_distance=0.3
    )
    assert counts["terminated"] >= 2, counts
    assert counts["truncated"] >= 3, counts
    ended = counts["terminated"] + counts["truncated"]
    # Every ended episode is reset at the next step, except those ending at the last step.
    assert ended - n <= counts["autoresets"] <= ended, counts


def test_float32_and_flat_actions_give_the_same_trajectories() -> None:
    counts = run_both(
        3, 150, seed=5, action_dtype=np.float32, flat=True, max_steps=30, start_range=2.0,
        min_start_distance=0.5,
    )
    assert counts["autoresets"] > 0


def test_default_settings_equal_sync_vector_env() -> None:
    # The paper's game 2 as registered (3000 steps, starts in [-10, 10]^2): no episode ends in
    # 200 steps, but starts, dynamics and the intelligent evader must agree.
    run_both(6, 200, seed=123)


def test_make_vec_default_mode_is_the_native_env_and_spaces_match() -> None:
    native, sync = make_pair(5, game=1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        default = gym.make_vec(rgfacl.ENV_ID, num_envs=2)
    assert isinstance(default, PursuitEvasionVectorEnv)
    assert native.num_envs == 5
    assert native.metadata["autoreset_mode"] is AutoresetMode.NEXT_STEP
    assert native.metadata["autoreset_mode"] == sync.metadata["autoreset_mode"]
    assert native.single_observation_space == sync.single_observation_space
    assert native.single_action_space == sync.single_action_space
    assert native.observation_space == sync.observation_space
    assert native.action_space == sync.action_space
    assert native.max_steps == 600 and native.evader_strategy.name == "simple"
    assert native.spec is not None and native.spec.id == rgfacl.ENV_ID


def test_starts_are_numpy_draws_from_the_seed() -> None:
    # What the single env does: uniform(-R, R, size=2) from default_rng(seed), redrawn while
    # closer than min_start_distance to the pursuer at the origin.
    seeds = [0, 1, 2**32 + 5, 2**64 + 3, 2**127 + 99, 987654321]
    vg = _core.VecGame(len(seeds), start_range=3.0, min_start_distance=2.5)
    _, distance, starts = vg.reset(seeds)
    for i, s in enumerate(seeds):
        rng = np.random.default_rng(s)
        while True:
            x, y = rng.uniform(-3.0, 3.0, size=2)
            if math.hypot(x, y) >= 2.5:
                break
        assert (starts[i, 0], starts[i, 1]) == (x, y), f"seed {s}"
        assert distance[i] == pytest.approx(math.hypot(x, y), rel=1e-15)


def test_reset_mask_and_evader_start_equal_sync_vector_env() -> None:
    n = 4
    native, sync = make_pair(n, max_steps=20)
    for env in (native, sync):
        env.reset(seed=3)
    u = np.full((n, 1), 0.2)
    for _ in range(7):
        on, os_ = native.step(u), sync.step(u)
    mask = np.array([True, False, True, False])
    obs_n, info_n = native.reset(seed=[None, None, 40, None], options={"reset_mask": mask.copy()})
    obs_s, info_s = sync.reset(seed=[None, None, 40, None], options={"reset_mask": mask.copy()})
    np.testing.assert_array_equal(obs_n, obs_s)
    assert_infos_equal(info_n, info_s, "masked reset")
    for t in range(30):
        on, os_ = native.step(u), sync.step(u)
        for a, b in zip(on[:4], os_[:4]):
            np.testing.assert_array_equal(a, b, err_msg=f"step {t}")
        assert_infos_equal(on[4], os_[4], f"step {t}")
    obs_n, info_n = native.reset(options={"evader_start": (-5.0, 9.0)})
    obs_s, info_s = sync.reset(options={"evader_start": (-5.0, 9.0)})
    np.testing.assert_array_equal(obs_n, obs_s)
    assert_infos_equal(info_n, info_s, "evader_start reset")
    assert info_n["evader_start"].tolist() == [(-5.0, 9.0)] * n


def test_seeding_is_deterministic() -> None:
    def trajectory(seed: Any) -> list[np.ndarray]:
        env = PursuitEvasionVectorEnv(num_envs=3, max_steps=10, start_range=2.0, min_start_distance=0.5)
        obs, _ = env.reset(seed=seed)
        out = [obs]
        for _ in range(40):
            o, r, term, trunc, _ = env.step(np.full((3, 1), 0.1))
            out += [o, r, term, trunc]
        return out

    a, b = trajectory(9), trajectory(9)
    assert all(np.array_equal(x, y) for x, y in zip(a, b))
    assert all(np.array_equal(x, y) for x, y in zip(a, trajectory([9, 10, 11])))
    c = trajectory(10)
    assert not np.array_equal(a[0], c[0])
    assert np.array_equal(a[0][1:], c[0][:2]), "seed s + i for env i"
    unseeded = trajectory(None)
    assert not np.array_equal(a[0], unseeded[0])


def test_arrays_are_fresh_typed_and_inside_the_spaces() -> None:
    n = 8
    env = PursuitEvasionVectorEnv(num_envs=n, max_steps=5)
    env.action_space.seed(0)
    obs, info = env.reset(seed=0)
    assert obs.shape == (n, 2) and obs.dtype == np.float64
    assert env.observation_space.contains(obs)
    previous = [obs]
    for _ in range(12):
        obs, rew, term, trunc, info = env.step(env.action_space.sample())
        assert obs.dtype == np.float64 and rew.dtype == np.float64
        assert term.dtype == np.bool_ and trunc.dtype == np.bool_
        assert rew.shape == term.shape == trunc.shape == (n,)
        assert env.observation_space.contains(obs)
        for row in obs:
            assert env.single_observation_space.contains(row)
        for arr in (rew, term, trunc, *info.values()):
            assert not np.shares_memory(obs, arr)
        assert not any(np.shares_memory(obs, p) for p in previous)
        previous.append(obs)
        for key in [k for k in info if not k.startswith("_")]:
            assert info[f"_{key}"].shape == (n,) and info[f"_{key}"].dtype == np.bool_
    # Changing what was returned changes nothing inside.
    kept = env.vec_game.observe()
    obs[:] = 99.0
    np.testing.assert_array_equal(env.vec_game.observe(), kept)


@pytest.mark.parametrize(
    "actions, match",
    [
        (np.zeros(3), r"shape \(4,\) or \(4, 1\), got shape \(3,\)"),
        (np.zeros((4, 2)), r"actions must have shape .* got shape \(4, 2\)"),
        (np.zeros((1, 4)), r"actions must have shape"),
        (np.zeros(()), r"actions must have shape"),
        (np.array([0.0, np.nan, 0.0, 0.0]), r"actions\[1\] = NaN"),
        (np.array([[0.0], [0.0], [0.0], [np.inf]], dtype=np.float32), r"actions\[3\] = inf"),
    ],
)
def test_bad_actions_are_value_errors(actions: np.ndarray, match: str) -> None:
    env = PursuitEvasionVectorEnv(num_envs=4)
    env.reset(seed=1)
    with pytest.raises(ValueError, match=match):
        env.step(actions)


def test_step_before_reset_is_an_error_as_for_sync_vector_env() -> None:
    native, sync = make_pair(2)
    for env in (native, sync):
        with pytest.raises(gym.error.ResetNeeded):
            env.step(np.zeros((2, 1)))


def test_bad_actions_change_nothing() -> None:
    env = PursuitEvasionVectorEnv(num_envs=2)
    obs, _ = env.reset(seed=1)
    with pytest.raises(ValueError):
        env.step(np.array([0.1, np.nan]))
    np.testing.assert_array_equal(env.vec_game.observe(), obs)
    assert env.vec_game.steps().tolist() == [0, 0]


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"num_envs": 0}, "num_envs must be a whole number >= 1"),
        ({"num_envs": True}, "num_envs"),
        ({"num_envs": 2.5}, "num_envs"),
        ({"max_steps": 0}, "max_steps must be a whole number >= 1"),
        ({"game": 4}, "the paper has no game 4"),
        ({"evader": "fast"}, "unknown strategy"),
        ({"start_range": -1.0}, "start_range"),
        ({"min_start_distance": 20.0}, "min_start_distance"),
        ({"render_mode": "rgb_array"}, "render_mode"),
        ({"config": {"dt": -0.1}}, "dt"),
    ],
)
def test_bad_settings_are_value_errors(kwargs: dict[str, Any], match: str) -> None:
    with pytest.raises(ValueError, match=match):
        PursuitEvasionVectorEnv(**{"num_envs": 2, **kwargs})


@pytest.mark.parametrize(
    "seed, options, match",
    [
        (-1, None, r"seed\[0\] must be None or a whole number >= 0"),
        ([1, 2], None, "list of num_envs = 3 seeds, got 2"),
        ([1, 2, 1.5], None, r"seed\[2\]"),
        (1.5, None, "seed must be None"),
        (None, {"evader_start": (np.nan, 1.0)}, "evader start must be two finite numbers"),
        (None, {"evader_start": "far"}, "evader_start"),
        (None, {"reset_mask": [True, False, True]}, "reset_mask"),
        (None, {"reset_mask": np.zeros(3, dtype=bool)}, "at least one"),
        (None, {"reset_mask": np.ones(2, dtype=bool)}, r"shape \(3,\)"),
    ],
)
def test_bad_reset_arguments_are_value_errors(seed: Any, options: Any, match: str) -> None:
    env = PursuitEvasionVectorEnv(num_envs=3)
    with pytest.raises(ValueError, match=match):
        env.reset(seed=seed, options=options)


def test_core_seed_out_of_range_is_a_value_error() -> None:
    vg = _core.VecGame(2)
    with pytest.raises(ValueError, match=r"seeds\[1\] must be a whole number in 0 ..= 2\*\*128 - 1"):
        vg.reset([0, 2**128])
    with pytest.raises(ValueError, match=r"seeds\[0\]"):
        vg.reset([-3, 0])
