"""The suite's native vector environments (rgfacl.envs.HomicidalChauffeurVectorEnv,
rgfacl.envs.GuardingTerritoryVectorEnv) against Gymnasium's SyncVectorEnv over the single
environments: same seeds and actions, same everything."""

from __future__ import annotations

import warnings
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode, SyncVectorEnv

import rgfacl  # noqa: F401  (registers the ids)
from rgfacl import _core
from rgfacl.envs import GuardingTerritoryVectorEnv, HomicidalChauffeurVectorEnv

CHAUFFEUR = "rgfacl/HomicidalChauffeur-v0"
TERRITORY = "rgfacl/GuardingTerritory-v0"
NATIVE = {CHAUFFEUR: HomicidalChauffeurVectorEnv, TERRITORY: GuardingTerritoryVectorEnv}


def make_pair(env_id: str, n: int, **kwargs: Any) -> tuple[gym.vector.VectorEnv, SyncVectorEnv]:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        native = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point", **kwargs)
        sync = gym.make_vec(env_id, num_envs=n, vectorization_mode="sync", **kwargs)
    assert isinstance(native, NATIVE[env_id])
    assert isinstance(sync, SyncVectorEnv)
    return native, sync


def assert_infos_equal(a: dict[str, Any], b: dict[str, Any], where: str) -> None:
    assert a.keys() == b.keys(), f"{where}: keys {sorted(a)} vs {sorted(b)}"
    for key, va in a.items():
        vb = b[key]
        assert va.dtype == vb.dtype, f"{where}: {key} dtype {va.dtype} vs {vb.dtype}"
        np.testing.assert_array_equal(va, vb, err_msg=f"{where}: {key}")


def run_both(env_id: str, n: int, steps: int, seed: int, flat: bool = False,
             dtype: Any = np.float64, **kwargs: Any) -> dict[str, int]:
    """Steps both with the same random actions, asserting equal results at every step."""
    native, sync = make_pair(env_id, n, **kwargs)
    obs_n, info_n = native.reset(seed=seed)
    obs_s, info_s = sync.reset(seed=seed)
    np.testing.assert_array_equal(obs_n, obs_s)
    assert obs_n.dtype == obs_s.dtype == np.float64
    assert_infos_equal(info_n, info_s, "reset")
    sync.action_space.seed(seed + 1000)
    counts = {"terminated": 0, "truncated": 0}
    for t in range(steps):
        a = sync.action_space.sample().astype(dtype)
        out_s = sync.step(a)
        out_n = native.step(a.reshape(n) if flat else a)
        for name, x, y in zip(("obs", "reward", "terminated", "truncated"), out_n, out_s):
            assert x.dtype == y.dtype, f"step {t}: {name} dtype {x.dtype} vs {y.dtype}"
            assert x.shape == y.shape, f"step {t}: {name}"
            np.testing.assert_array_equal(x, y, err_msg=f"step {t}: {name}")
        assert_infos_equal(out_n[4], out_s[4], f"step {t}")
        counts["terminated"] += int(out_s[2].sum())
        counts["truncated"] += int(out_s[3].sum())
    return counts


@pytest.mark.parametrize("role,opponent", [("pursuer", "radial"), ("pursuer", "swerve"),
                                           ("evader", "pure_pursuit")])
def test_the_chauffeur_matches_sync_vector_env(role: str, opponent: str) -> None:
    counts = run_both(CHAUFFEUR, 6, 300, seed=3, role=role, opponent=opponent,
                      config={"max_steps": 40}, start_distance=(0.8, 2.0))
    assert counts["truncated"] > 0
    if role == "pursuer":
        assert counts["terminated"] > 0


def test_the_chauffeur_against_the_optimal_player_matches_too() -> None:
    counts = run_both(CHAUFFEUR, 3, 120, seed=11, role="evader", opponent="optimal",
                      config={"max_steps": 30})
    assert counts["terminated"] + counts["truncated"] > 0


@pytest.mark.parametrize("role,opponent", [("defender", None), ("defender", "straight"),
                                           ("defender", "flank"), ("invader", None),
                                           ("invader", "pure_pursuit"), ("invader", "guard")])
def test_the_territory_matches_sync_vector_env(role: str, opponent: str | None) -> None:
    counts = run_both(TERRITORY, 6, 300, seed=5, role=role, opponent=opponent,
                      config={"max_steps": 50})
    assert counts["terminated"] + counts["truncated"] > 6


def test_flat_and_float32_actions_give_the_same_results() -> None:
    run_both(TERRITORY, 4, 100, seed=1, flat=True, dtype=np.float32, config={"max_steps": 30})
    run_both(CHAUFFEUR, 4, 100, seed=1, flat=True, dtype=np.float32, config={"max_steps": 30})


@pytest.mark.parametrize("env_id", [CHAUFFEUR, TERRITORY])
def test_seed_lists_none_and_reset_masks_match_sync(env_id: str) -> None:
    native, sync = make_pair(env_id, 4, config={"max_steps": 20})
    for kwargs in ({"seed": [7, None, 9, 10]}, {}, {"seed": 2}):
        on, i_n = native.reset(**kwargs)  # type: ignore[arg-type]
        os_, i_s = sync.reset(**kwargs)  # type: ignore[arg-type]
        if kwargs:
            np.testing.assert_array_equal(on[[0, 2, 3]], os_[[0, 2, 3]])
    native.reset(seed=20)
    sync.reset(seed=20)
    a = np.zeros((4, 1))
    for _ in range(5):
        native.step(a)
        sync.step(a)
    mask = np.array([True, False, True, False])
    on, i_n = native.reset(seed=40, options={"reset_mask": mask})
    os_, i_s = sync.reset(seed=40, options={"reset_mask": mask})
    np.testing.assert_array_equal(on, os_)
    assert_infos_equal(i_n, i_s, "masked reset")
    for t in range(40):
        out_n, out_s = native.step(a), sync.step(a)
        for x, y in zip(out_n[:4], out_s[:4]):
            np.testing.assert_array_equal(x, y, err_msg=f"step {t}")
        assert_infos_equal(out_n[4], out_s[4], f"step {t}")


@pytest.mark.parametrize("env_id,obs_dim", [(CHAUFFEUR, 2), (TERRITORY, 4)])
def test_spaces_shapes_dtypes_and_autoreset(env_id: str, obs_dim: int) -> None:
    n = 3
    env = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point",
                       config={"max_steps": 5})
    assert env.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
    assert isinstance(gym.make_vec(env_id, num_envs=2), NATIVE[env_id])  # the default mode
    assert env.num_envs == n
    assert env.single_observation_space.shape == (obs_dim,)
    assert env.observation_space.shape == (n, obs_dim)
    assert env.action_space.shape == (n, 1)
    assert env.single_action_space.dtype == np.float64
    with pytest.raises(gym.error.ResetNeeded):
        env.step(np.zeros((n, 1)))
    obs, info = env.reset(seed=0)
    assert obs.shape == (n, obs_dim) and obs.dtype == np.float64
    assert obs in env.observation_space
    ended = np.zeros(n, dtype=bool)
    for t in range(7):
        obs, rew, term, trunc, info = env.step(env.action_space.sample())
        assert obs.shape == (n, obs_dim) and obs.dtype == np.float64
        assert rew.shape == (n,) and rew.dtype == np.float64
        assert term.dtype == np.bool_ and trunc.dtype == np.bool_
        assert obs in env.observation_space
        if t == 5:  # the step after every episode ended (5 steps at most) resets all
            assert ended.all()
            assert not term.any() and not trunc.any() and (rew == 0.0).all()
            if env_id == TERRITORY:
                assert info["_value"].all()
        ended |= term | trunc
        if t == 5:
            break
    env.close()


@pytest.mark.parametrize("env_id", [CHAUFFEUR, TERRITORY])
def test_bad_arguments_are_clear_errors(env_id: str) -> None:
    cls = NATIVE[env_id]
    for bad in (0, -1, 2.5, True, "3"):
        with pytest.raises(ValueError, match="num_envs"):
            cls(num_envs=bad)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="role"):
        cls(num_envs=2, role="referee")
    with pytest.raises(ValueError, match="opponent for role"):
        cls(num_envs=2, opponent="nobody")
    with pytest.raises(ValueError, match="render_mode"):
        cls(num_envs=2, render_mode="human")
    with pytest.raises(ValueError):
        cls(num_envs=2, config={"dt": -1.0})
    env = cls(num_envs=2)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros(3))
    with pytest.raises(ValueError, match=r"actions\[1\]"):
        env.step(np.array([0.0, np.nan]))
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed=[1])
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed=-1)
    with pytest.raises(ValueError, match="reset_mask"):
        env.reset(options={"reset_mask": np.array([False, False])})
    with pytest.raises(ValueError, match="reset_mask"):
        env.reset(options={"reset_mask": [True, True]})


def test_chauffeur_specific_errors() -> None:
    with pytest.raises(ValueError, match="start_distance"):
        HomicidalChauffeurVectorEnv(num_envs=2, start_distance=(3.0, 1.0))
    with pytest.raises(ValueError, match="capture radius"):
        HomicidalChauffeurVectorEnv(num_envs=2, start_distance=(0.2, 1.0))
    with pytest.raises(ValueError):
        HomicidalChauffeurVectorEnv(num_envs=2, opponent="optimal", level="7")
    with pytest.raises(ValueError, match="1e6"):
        env = GuardingTerritoryVectorEnv(num_envs=2)
        env.reset(seed=0)
        env.step(np.array([0.0, 2e6]))


def test_the_core_classes() -> None:
    c = _core.ChauffeurVecGame(2, "evader")
    assert (c.num_envs, c.role, c.opponent) == (2, "evader", "pure_pursuit")
    assert c.config["max_steps"] == 2000
    t = _core.TerritoryVecGame(3)
    assert (t.num_envs, t.role, t.opponent) == (3, "defender", "optimal_invader")
    obs, payoff, value = t.reset([1, 2, 3], [True, False, True])
    assert obs.shape == (3, 4) and np.isnan(value[1]) and not np.isnan(value[0])
    assert "TerritoryVecGame(num_envs=3" in repr(t)
