"""``rgfacl/HomicidalChauffeur-v0`` (docs/suite.md): Gymnasium's checker, determinism, both roles,
bad arguments."""

import math

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")
from gymnasium.utils.env_checker import check_env  # noqa: E402

import rgfacl  # noqa: E402,F401  (registers the environments)
from rgfacl.envs import HomicidalChauffeurEnv  # noqa: E402


@pytest.mark.parametrize("role,opponent", [("pursuer", "radial"), ("pursuer", "swerve"),
                                           ("pursuer", "optimal"), ("evader", "pure_pursuit"),
                                           ("evader", "optimal")])
def test_the_checker_passes(role, opponent):
    env = gym.make("rgfacl/HomicidalChauffeur-v0", role=role, opponent=opponent)
    check_env(env.unwrapped, skip_render_check=True)


def test_same_seed_same_episode_and_pure_pursuit_captures_a_radial_evader():
    def run(seed):
        env = HomicidalChauffeurEnv(role="evader", opponent="pure_pursuit")
        obs, _ = env.reset(seed=seed)
        out = [obs]
        for _ in range(3000):
            # Radial flight in the car's frame: the bearing of the evader.
            a = np.array([math.atan2(obs[1], obs[0])])
            obs, r, term, trunc, _ = env.step(a)
            out.append(obs)
            assert -1.0 - 1e-9 <= r <= 1.0 + 1e-9
            if term or trunc:
                return np.array(out), term
        return np.array(out), False

    a, term_a = run(5)
    b, _ = run(5)
    assert np.array_equal(a, b)
    assert term_a


def test_bad_arguments():
    for kw in [dict(role="referee"), dict(opponent="radial", role="evader"),
               dict(config={"evader_speed": 2.0}), dict(start_distance=(0.1, 1.0)),
               dict(start_distance=(float("nan"), 1.0))]:
        with pytest.raises(ValueError):
            HomicidalChauffeurEnv(**kw)
    env = HomicidalChauffeurEnv()
    env.reset(seed=0)
    with pytest.raises(ValueError):
        env.step(np.array([float("nan")]))


@pytest.mark.parametrize("role,opponent", [("defender", "optimal_invader"),
                                           ("defender", "straight"),
                                           ("invader", "optimal_defender"),
                                           ("invader", "guard")])
def test_the_territory_checker_passes(role, opponent):
    env = gym.make("rgfacl/GuardingTerritory-v0", role=role, opponent=opponent)
    check_env(env.unwrapped, skip_render_check=True)


def test_the_optimal_defender_in_the_agents_seat_earns_the_value():
    from rgfacl.envs import GuardingTerritoryEnv

    env = GuardingTerritoryEnv(role="defender")
    for seed in range(5):
        _, info = env.reset(seed=seed)
        v = info["value"]
        while True:
            a = np.array([env.unwrapped._game.strategy_action("optimal_defender")])
            _, _, term, trunc, step_info = env.step(a)
            if term or trunc:
                break
        assert abs(step_info["payoff"] - v) <= 0.05 + 2 * 0.05 + 1e-9
    with pytest.raises(ValueError):
        GuardingTerritoryEnv(role="defender", opponent="guard")


def test_the_pettingzoo_parallel_api_test_passes():
    pytest.importorskip("pettingzoo")
    from pettingzoo.test import parallel_api_test

    from rgfacl.envs import GuardingTerritoryParallelEnv, HomicidalChauffeurParallelEnv

    parallel_api_test(HomicidalChauffeurParallelEnv(config={"max_steps": 200}), num_cycles=300)
    parallel_api_test(GuardingTerritoryParallelEnv(config={"max_steps": 200}), num_cycles=300)
    env = HomicidalChauffeurParallelEnv()
    env.reset(seed=1)
    with pytest.raises(ValueError):
        env.step({"pursuer": np.array([0.0])})
    with pytest.raises(ValueError):
        HomicidalChauffeurParallelEnv(start_distance=(0.1, 1.0))


def test_the_optimal_car_in_the_agents_seat_captures_within_the_value():
    from rgfacl.envs import HomicidalChauffeurEnv as Env

    env = Env(role="pursuer", opponent="radial")
    obs, _ = env.reset(seed=3)
    v = rgfacl.game_value((0.0, 0.0, 0.0), tuple(obs), game="homicidal_chauffeur", level="ci",
                          details=True)
    for t in range(1, 4000):
        a = np.array([env.unwrapped._game.optimal_action("pursuer", "ci")])
        obs, _, term, trunc, _ = env.step(a)
        if term or trunc:
            break
    assert term
    assert t * 0.05 <= v["value"] + v["error_bound"]
    with pytest.raises(ValueError):
        Env(opponent="optimal", level="7")
