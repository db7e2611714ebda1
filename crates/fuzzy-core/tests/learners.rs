//! Each learner's update against a step computed by hand on a tiny FIS, the residual/direct
#![allow(clippy::needless_range_loop)]
//! relation, and Baird's counterexample through the same critic code.

use fuzzy_core::approx::{Linear, ValueApproximator};
use fuzzy_core::{
    ActorCritic, ActorRule, Algorithm, Critic, CriticGradient, Fis, LearnerConfig, Schedule, Tuned,
};

/// One input, two MFs: m = (-1, 1), sigma = (1, 2), consequents (k0, k1).
fn tiny(k0: f64, k1: f64) -> Fis {
    Fis::new(1, 2, vec![-1.0, 1.0], vec![1.0, 2.0], vec![k0, k1]).unwrap()
}

/// V and its gradient [dm0, dm1, ds0, ds1, dk0, dk1] written out from Eqs. 12-16, 39, 61, 77
/// without the library.
fn by_hand(p: &[f64; 6], x: f64) -> (f64, [f64; 6]) {
    let [m0, m1, s0, s1, k0, k1] = *p;
    let w0 = (-((x - m0) / s0).powi(2)).exp();
    let w1 = (-((x - m1) / s1).powi(2)).exp();
    let sw = w0 + w1;
    let v = (w0 * k0 + w1 * k1) / sw;
    let c0 = (k0 - v) / sw * w0;
    let c1 = (k1 - v) / sw * w1;
    let g = [
        2.0 * (x - m0) / (s0 * s0) * c0,
        2.0 * (x - m1) / (s1 * s1) * c1,
        2.0 * (x - m0).powi(2) / s0.powi(3) * c0,
        2.0 * (x - m1).powi(2) / s1.powi(3) * c1,
        w0 / sw,
        w1 / sw,
    ];
    (v, g)
}

fn params6(f: &Fis) -> [f64; 6] {
    f.params().try_into().unwrap()
}

fn close(a: &[f64], b: &[f64], tol: f64) {
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            (x - y).abs() <= tol * (1.0 + y.abs()),
            "param {i}: {x} vs {y}"
        );
    }
}

const GAMMA: f64 = 0.9;
const ALPHA: f64 = 0.2;
const BETA: f64 = 0.1;
const SIGMA_N: f64 = 0.3;

fn config() -> LearnerConfig {
    LearnerConfig {
        gamma: GAMMA,
        alpha: Schedule::constant(ALPHA),
        beta: Schedule::constant(BETA),
        sigma_n: Schedule::constant(SIGMA_N),
        ..LearnerConfig::default()
    }
}

/// Run one learner step and compare critic and actor with the hand-computed update.
fn check_algorithm(algorithm: Algorithm) {
    let (s, s_next, r) = (0.4, -0.2, 0.7);
    let critic0 = tiny(0.5, -0.3);
    let actor0 = tiny(-0.2, 0.6);
    let mut ac =
        ActorCritic::new(algorithm, config(), actor0.clone(), critic0.clone(), 11).unwrap();
    ac.begin_episode();
    let u_c = ac.act(&[s]).unwrap()[0];
    let u_t = ac.actor_outputs()[0];
    ac.learn(r, &[s_next], false).unwrap();

    let pc = params6(&critic0);
    let (v, g) = by_hand(&pc, s);
    let (v1, g1) = by_hand(&pc, s_next);
    let td = r + GAMMA * v1 - v; // Eq. 34
    let mut want_c = pc;
    for p in 0..6 {
        let tuned = p >= 4 || algorithm != Algorithm::Facl;
        if !tuned {
            continue;
        }
        want_c[p] = match algorithm {
            // Eqs. 79-81: psi - alpha * td * (gamma dV(s')/dpsi - dV(s)/dpsi)
            Algorithm::Rgfacl => pc[p] - ALPHA * td * (GAMMA * g1[p] - g[p]),
            // Eq. 18 / Eq. 7: psi + alpha * td * dV(s)/dpsi
            Algorithm::Qlfis | Algorithm::Facl => pc[p] + ALPHA * td * g[p],
        };
    }
    close(ac.critic.approx.params(), &want_c, 1e-14);

    let pa = params6(&actor0);
    let (u, gu) = by_hand(&pa, s);
    assert!((u_t - u).abs() < 1e-15);
    let mut want_a = pa;
    for p in 0..6 {
        if p >= 4 || algorithm != Algorithm::Facl {
            // Eqs. 86-88
            want_a[p] = pa[p] + BETA * td * gu[p] * (u_c - u_t) / SIGMA_N;
        }
    }
    close(ac.actor().params(), &want_a, 1e-14);
}

#[test]
fn rgfacl_step_matches_eqs_79_to_88_by_hand() {
    check_algorithm(Algorithm::Rgfacl);
}

#[test]
fn qlfis_step_matches_eqs_18_to_26_by_hand() {
    check_algorithm(Algorithm::Qlfis);
}

#[test]
fn facl_step_tunes_consequents_only_by_hand() {
    check_algorithm(Algorithm::Facl);
}

#[test]
fn residual_and_direct_critics_differ_exactly_by_the_next_state_term() {
    let (s, s_next, r) = ([0.4], [-0.2], 0.7);
    let fis = tiny(0.5, -0.3);
    let mut res = Critic::new(
        fis.clone(),
        CriticGradient::Residual,
        Tuned::All,
        GAMMA,
        0.0,
    )
    .unwrap();
    let mut dir = Critic::new(fis.clone(), CriticGradient::Direct, Tuned::All, GAMMA, 0.0).unwrap();
    let a = res.update(&s, r, &s_next, false, ALPHA).unwrap();
    let b = dir.update(&s, r, &s_next, false, ALPHA).unwrap();
    assert_eq!(a, b, "same TD error and value");
    let mut f = fis.clone();
    let mut g1 = vec![0.0; 6];
    f.eval_grad(&s_next, &mut g1).unwrap();
    for p in 0..6 {
        let diff = res.approx.params()[p] - dir.approx.params()[p];
        let term = -ALPHA * a.td_error * GAMMA * g1[p];
        assert!((diff - term).abs() < 1e-15, "param {p}: {diff} vs {term}");
    }
    // And when s_{t+1} is terminal the term vanishes: both updates coincide.
    let mut res = Critic::new(
        fis.clone(),
        CriticGradient::Residual,
        Tuned::All,
        GAMMA,
        0.0,
    )
    .unwrap();
    let mut dir = Critic::new(fis, CriticGradient::Direct, Tuned::All, GAMMA, 0.0).unwrap();
    let a = res.update(&s, r, &s_next, true, ALPHA).unwrap();
    dir.update(&s, r, &s_next, true, ALPHA).unwrap();
    assert_eq!(res.approx.params(), dir.approx.params());
    assert_eq!(
        a.td_error,
        r - a.value,
        "terminal transitions do not bootstrap"
    );
}

#[test]
fn exploration_noise_is_seeded_and_distinct_per_seed() {
    let run = |seed| {
        let mut ac = ActorCritic::new(
            Algorithm::Rgfacl,
            config(),
            tiny(0.0, 0.0),
            tiny(0.0, 0.0),
            seed,
        )
        .unwrap();
        (0..50)
            .map(|i| {
                let s = [0.01 * i as f64];
                let u_c = ac.act(&s).unwrap()[0];
                ac.learn(0.1, &[0.02 * i as f64], false).unwrap();
                u_c.to_bits()
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(run(3), run(3));
    assert_ne!(run(3), run(4));
}

#[test]
fn action_clip_and_sign_rule() {
    let cfg = LearnerConfig {
        sigma_n: Schedule::constant(100.0),
        action_clip: Some([-0.5, 0.5]),
        actor_rule: ActorRule::Sign,
        ..config()
    };
    let mut ac = ActorCritic::new(Algorithm::Facl, cfg, tiny(0.0, 0.0), tiny(0.0, 0.0), 1).unwrap();
    let u_c = ac.act(&[0.0]).unwrap()[0];
    assert!(u_c.abs() == 0.5, "clipped: {u_c}");
    let before = ac.actor().consequents().to_vec();
    let step = ac.learn(1.0, &[0.1], false).unwrap();
    // Phi_0 at x = 0: w0 = exp(-1), w1 = exp(-(1/2)^2).
    let (w0, w1) = ((-1.0f64).exp(), (-0.25f64).exp());
    let phi0 = w0 / (w0 + w1);
    let sign = (step.td_error * u_c).signum();
    assert!((ac.actor().consequents()[0] - (before[0] + BETA * sign * phi0)).abs() < 1e-15);
}

#[test]
fn bad_hyperparameters_are_rejected() {
    let bad = |cfg: LearnerConfig| {
        ActorCritic::new(Algorithm::Rgfacl, cfg, tiny(0.0, 0.0), tiny(0.0, 0.0), 0)
            .unwrap_err()
            .to_string()
    };
    assert!(bad(LearnerConfig {
        gamma: 1.0,
        ..config()
    })
    .contains("gamma"));
    assert!(bad(LearnerConfig {
        gamma: f64::NAN,
        ..config()
    })
    .contains("gamma"));
    assert!(bad(LearnerConfig {
        sigma_n: Schedule::constant(0.0),
        ..config()
    })
    .contains("sigma_n"));
    assert!(bad(LearnerConfig {
        alpha: Schedule::constant(-0.1),
        ..config()
    })
    .contains("alpha"));
    assert!(bad(LearnerConfig {
        action_clip: Some([1.0, -1.0]),
        ..config()
    })
    .contains("action_clip"));
    assert!(bad(LearnerConfig {
        trace_lambda: 2.0,
        ..config()
    })
    .contains("trace_lambda"));
    let mut ac = ActorCritic::new(
        Algorithm::Rgfacl,
        config(),
        tiny(0.0, 0.0),
        tiny(0.0, 0.0),
        0,
    )
    .unwrap();
    assert!(ac.act(&[f64::NAN]).is_err());
    ac.act(&[0.0]).unwrap();
    let before = ac.critic.approx.params().to_vec();
    assert!(ac.learn(0.0, &[f64::INFINITY], false).is_err());
    assert_eq!(ac.critic.approx.params(), &before[..], "nothing changed");
}

/// Baird's "star" counterexample (Baird 1995, ref. [48]): six states with V = 2 w_i + w_7, a
/// seventh with V = w_6 + 2 w_7, every transition into the seventh, reward 0, gamma = 0.99.
/// Updating every state in turn, the direct (TD) algorithm diverges; the residual gradient
/// algorithm converges. Both run through the same `Critic` code with a linear approximator.
fn baird(gradient: CriticGradient) -> (f64, f64) {
    let mut features = vec![vec![0.0; 8]; 7];
    for i in 0..6 {
        features[i][i] = 2.0;
        features[i][7] = 1.0;
    }
    features[6][6] = 1.0;
    features[6][7] = 2.0;
    let w0 = vec![1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 10.0, 1.0];
    let mut critic = Critic::new(Linear::new(w0), gradient, Tuned::All, 0.99, 0.0).unwrap();
    let bellman = |c: &mut Critic<Linear>| {
        let v7 = c.approx.value(&features[6]).unwrap();
        (0..7)
            .map(|i| (0.99 * v7 - c.approx.value(&features[i]).unwrap()).powi(2))
            .sum::<f64>()
    };
    let start = bellman(&mut critic);
    for _ in 0..2000 {
        for i in 0..7 {
            critic
                .update(&features[i], 0.0, &features[6], false, 0.01)
                .unwrap();
        }
    }
    (start, bellman(&mut critic))
}

#[test]
fn baird_counterexample_direct_diverges_residual_converges() {
    let (start, direct) = baird(CriticGradient::Direct);
    assert!(direct > 1e3 * start, "direct: {start} -> {direct}");
    let (start, residual) = baird(CriticGradient::Residual);
    assert!(residual < 1e-3 * start, "residual: {start} -> {residual}");
}
