//! The box-space `Agent` is the paper's learner: configured like an `ActorCritic` (one action,
//! inputs already in [-1, 1], premises at the consequent rates, noise scale 1, no reward
//! scale), it takes the same steps bit for bit, for all three algorithms. Both run the one
//! Algorithm 1 of `fuzzy_core::learner`; this is a regression test of the agent's wrapping
//! (observation map, action bounds, reward scale, premise ratio), not what keeps two copies
//! equal.

use fuzzy_core::agent::{Agent, AgentConfig, AgentSpec};
use fuzzy_core::learner::ActorCritic;
use fuzzy_core::{Algorithm, Fis, LearnerConfig, Schedule};

fn config() -> LearnerConfig {
    LearnerConfig {
        gamma: 0.9,
        alpha: Schedule::constant(0.2),
        beta: Schedule::constant(0.05),
        sigma_n: Schedule::constant(0.5),
        ..LearnerConfig::default()
    }
}

#[test]
fn agent_takes_the_actor_critic_steps_bit_for_bit() {
    for algorithm in Algorithm::ALL {
        let grid = [(-1.0, 1.0), (-1.0, 1.0)];
        let actor = Fis::grid(&grid, 5, 0.0).unwrap();
        let critic = Fis::grid(&grid, 5, 0.0).unwrap();
        let mut ac = ActorCritic::new(algorithm, config(), actor, critic, 42).unwrap();
        let spec = AgentSpec {
            algorithm,
            obs_low: vec![-1.0; 2],
            obs_high: vec![1.0; 2],
            act_low: vec![-100.0],
            act_high: vec![100.0],
            config: AgentConfig {
                learner: config(),
                n_mfs: 5,
                input_scale: 1.0,
                reward_scale: 1.0,
                premise_ratio: 1.0,
                noise_scale: Some(vec![1.0]),
            },
        };
        let mut agent = Agent::new(spec, 42).unwrap();
        ac.begin_episode();
        agent.begin_episode();
        // Dyadic observations, so that the agent's input map (o + 1) * 1 - 1 is exact.
        let mut s = [0.5, -0.25];
        for k in 0..200 {
            let u_c = ac.act(&s).unwrap()[0];
            let u = agent.act(&s).unwrap()[0];
            assert_eq!(u_c, u, "{algorithm} step {k}");
            let next = [
                ((s[0] * 8.0 + 3.0) % 15.0 - 7.0) / 8.0,
                ((s[1] * 4.0 - 1.0) % 7.0 + 3.0) / 4.0,
            ];
            let r = -(s[0] * s[0]) - 0.125 * u_c.min(1.0);
            let done = k % 37 == 36;
            let x = ac.learn(r, &next, done).unwrap();
            let y = agent.learn(r, &next, done).unwrap();
            assert_eq!(x, y, "{algorithm} step {k}");
            s = next;
        }
        assert_eq!(
            ac.actor().params(),
            agent.actors()[0].params(),
            "{algorithm}"
        );
        assert_eq!(
            ac.critic.approx.params(),
            agent.critic().params(),
            "{algorithm}"
        );
    }
}
