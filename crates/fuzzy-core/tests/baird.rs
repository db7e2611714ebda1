//! Baird's counterexample through the learners' own critic (`fuzzy_core::baird`): the direct
//! update diverges, the residual gradient update converges, and the checks that say so are
//! specific to each update (they flip when the updates are exchanged).

use fuzzy_core::approx::{Linear, ValueApproximator};
use std::sync::OnceLock;

use fuzzy_core::baird::{
    features, run, run_gradient, BairdRun, BairdSettings, BairdTrace, Synchronous, INITIAL_WEIGHTS,
    LOWER, N_STATES, N_WEIGHTS,
};
use fuzzy_core::{CriticGradient, LearnerError, Tuned};

/// Grew without bound: past 1e6 (from about 10) or overflowed f64.
fn diverges(t: &BairdTrace) -> bool {
    t.overflowed_at.is_some() || t.weight_norm.iter().any(|&n| n > 1e6)
}

/// Converged to the true values (all zero): the last RMS value error below `tol`, the weights
/// never past twice their initial norm, and no overflow.
fn converges(t: &BairdTrace, tol: f64) -> bool {
    let bound = 2.0 * t.weight_norm[0];
    t.overflowed_at.is_none()
        && t.weight_norm.iter().all(|&n| n <= bound)
        && *t.value_rms.last().unwrap() < tol
}

/// alpha = 0.8 is inside the residual update's stability limit (2 / the largest eigenvalue of its
/// iteration matrix, about 0.895 at gamma = 0.99); its slowest mode shrinks by a factor
/// exp(-0.8 * 2.37e-5) per sweep, so 500 000 sweeps take the value error from 1.9 to about 1e-4.
fn long_run() -> BairdSettings {
    BairdSettings {
        sweeps: 500_000,
        alpha: 0.8,
        record_every: 1000,
        ..BairdSettings::default()
    }
}

/// [`long_run`]'s result, computed once for the tests that share it.
fn long() -> &'static BairdRun {
    static RUN: OnceLock<BairdRun> = OnceLock::new();
    RUN.get_or_init(|| run(&long_run()).unwrap())
}

fn value(w: &[f64], s: usize) -> f64 {
    features(s).iter().zip(w).map(|(x, w)| x * w).sum()
}

#[test]
fn one_sweep_is_the_expected_update_of_the_equations() {
    let settings = BairdSettings {
        sweeps: 1,
        alpha: 0.3,
        gamma: 0.9,
        initial_weights: vec![0.5, -1.0, 2.0, 0.0, 1.5, -0.5, 3.0, 0.25],
        record_every: 1,
    };
    let w0 = &settings.initial_weights;
    let (a, g) = (settings.alpha / N_STATES as f64, settings.gamma);
    let mut direct = w0.clone();
    let mut residual = w0.clone();
    let xl = features(LOWER);
    for s in 0..N_STATES {
        let x = features(s);
        let delta = g * value(w0, LOWER) - value(w0, s);
        for j in 0..N_WEIGHTS {
            direct[j] += a * delta * x[j];
            residual[j] -= a * delta * (g * xl[j] - x[j]);
        }
    }
    let r = run(&settings).unwrap();
    for (got, want) in [(&r.direct, &direct), (&r.residual, &residual)] {
        assert_eq!(got.sweep, vec![0, 1]);
        assert_eq!(&got.weights[0][..], &w0[..]);
        for j in 0..N_WEIGHTS {
            assert!(
                (got.weights[1][j] - want[j]).abs() < 1e-12,
                "{j}: {got:?} vs {want:?}"
            );
        }
        let norm = want.iter().map(|w| w * w).sum::<f64>().sqrt();
        assert!((got.weight_norm[1] - norm).abs() < 1e-12);
        let rms = ((0..N_STATES).map(|s| value(want, s).powi(2)).sum::<f64>() / 7.0).sqrt();
        assert!((got.value_rms[1] - rms).abs() < 1e-12);
        let be = ((0..N_STATES)
            .map(|s| (g * value(want, LOWER) - value(want, s)).powi(2))
            .sum::<f64>()
            / 7.0)
            .sqrt();
        assert!((got.bellman_rms[1] - be).abs() < 1e-12);
    }
    assert_ne!(r.direct.weights[1], r.residual.weights[1]);
}

#[test]
fn direct_diverges_at_sutton_and_barto_settings() {
    // alpha = 0.01: the norm grows by about 0.24 % a sweep, past 1e6 well within 10 000 sweeps.
    let settings = BairdSettings {
        sweeps: 10_000,
        ..BairdSettings::default()
    };
    let d = run_gradient(&settings, CriticGradient::Direct).unwrap();
    assert_eq!(d.weights[0], INITIAL_WEIGHTS);
    assert!(
        diverges(&d),
        "direct |w| only reached {:?}",
        d.weight_norm.last()
    );
    let k = d.weight_norm.iter().position(|&n| n > 1e6).unwrap();
    assert!(k < 10_000);
    // Growth, not a transient: each 1000 sweeps multiplies the norm by more than 3.
    for i in (2000..10_000).step_by(1000) {
        assert!(d.weight_norm[i] > 3.0 * d.weight_norm[i - 1000]);
    }
    // The residual update at the same settings stays bounded and shrinks its Bellman error.
    let r = run_gradient(&settings, CriticGradient::Residual).unwrap();
    assert!(!diverges(&r));
    assert!(r.weight_norm.iter().all(|&n| n <= r.weight_norm[0]));
    assert!(*r.bellman_rms.last().unwrap() < 1e-2 * r.bellman_rms[0]);
}

#[test]
fn residual_converges_and_direct_overflows_at_a_large_step() {
    let r = long();
    let res = &r.residual;
    assert_eq!(res.sweeps(), 500_000);
    assert_eq!(res.sweep.len(), 501);
    assert!(
        converges(res, 1e-3),
        "residual rms(v) {:?}",
        res.value_rms.last()
    );
    assert!(*res.bellman_rms.last().unwrap() < 1e-5);
    // Its value error falls monotonically once the fast modes are gone.
    assert!(res.value_rms[1..].windows(2).all(|p| p[1] <= p[0]));
    // The direct update at the same step overflows f64 within a few thousand sweeps.
    let k = r.direct.overflowed_at.expect("direct should overflow");
    assert!(k < 5000, "overflowed at {k}");
    assert_eq!(*r.direct.sweep.last().unwrap(), k - 1);
    assert!(r.direct.weight_norm.last().unwrap() > &1e100);
}

#[test]
fn the_checks_are_specific_to_each_update() {
    // Exchange the updates: each property must flip, so neither check passes vacuously.
    let (direct, residual) = (&long().direct, &long().residual);
    assert_eq!(
        (direct.gradient, residual.gradient),
        (CriticGradient::Direct, CriticGradient::Residual)
    );
    assert!(converges(residual, 1e-3) && !converges(direct, 1e-3));
    assert!(diverges(direct) && !diverges(residual));
    let short = BairdSettings {
        sweeps: 10_000,
        ..BairdSettings::default()
    };
    let direct = run_gradient(&short, CriticGradient::Direct).unwrap();
    let residual = run_gradient(&short, CriticGradient::Residual).unwrap();
    assert!(diverges(&direct) && !diverges(&residual));
}

#[test]
fn record_every_keeps_the_first_and_last_sweeps() {
    let every = |record_every, sweeps| {
        run_gradient(
            &BairdSettings {
                sweeps,
                record_every,
                ..BairdSettings::default()
            },
            CriticGradient::Residual,
        )
        .unwrap()
    };
    let all = every(1, 25);
    let some = every(10, 25);
    assert_eq!(all.sweep, (0..=25).collect::<Vec<_>>());
    assert_eq!(some.sweep, vec![0, 10, 20, 25]);
    for (k, &s) in some.sweep.iter().enumerate() {
        assert_eq!(some.weights[k], all.weights[s]);
        assert_eq!(some.value_rms[k], all.value_rms[s]);
    }
    // A run cut short by overflow still ends with its last finite sweep.
    let d = run_gradient(
        &BairdSettings {
            sweeps: 100_000,
            alpha: 0.8,
            record_every: 1000,
            ..BairdSettings::default()
        },
        CriticGradient::Direct,
    )
    .unwrap();
    let k = d.overflowed_at.unwrap();
    assert_eq!(*d.sweep.last().unwrap(), k - 1);
    assert!(d.weight_norm.iter().all(|n| n.is_finite()));
}

#[test]
fn bad_settings_are_errors_naming_the_setting() {
    let bad = |s: BairdSettings| run(&s).unwrap_err().to_string();
    let d = BairdSettings::default;
    assert!(bad(BairdSettings { sweeps: 0, ..d() }).contains("sweeps"));
    assert!(bad(BairdSettings {
        sweeps: 2_000_000,
        ..d()
    })
    .contains("sweeps"));
    assert!(bad(BairdSettings {
        record_every: 0,
        ..d()
    })
    .contains("record_every"));
    for alpha in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(bad(BairdSettings { alpha, ..d() }).contains("alpha"));
    }
    for gamma in [1.0, -0.1, f64::NAN] {
        assert!(bad(BairdSettings { gamma, ..d() }).contains("gamma"));
    }
    assert!(bad(BairdSettings {
        initial_weights: vec![1.0; 7],
        ..d()
    })
    .contains("8 weights"));
    let mut w = INITIAL_WEIGHTS.to_vec();
    w[3] = f64::NAN;
    assert!(bad(BairdSettings {
        initial_weights: w,
        ..d()
    })
    .contains("initial_weights"));
}

#[test]
fn text_and_json_reports() {
    let r = run(&BairdSettings {
        sweeps: 5,
        ..BairdSettings::default()
    })
    .unwrap();
    let text = r.render_text();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 1 + 1 + 6 + 2, "{text}");
    assert!(lines[1].contains("direct |w|") && lines[1].contains("residual rms(v)"));
    let row0: Vec<&str> = lines[2].split_whitespace().collect();
    assert_eq!(row0[0], "0");
    let norm0: f64 = row0[1].parse().unwrap();
    assert!((norm0 - r.direct.weight_norm[0]).abs() < 1e-5 * norm0);
    let row5: Vec<&str> = lines[7].split_whitespace().collect();
    assert_eq!(row5[0], "5");
    let res5: f64 = row5[3].parse().unwrap();
    assert!((res5 - r.residual.weight_norm[5]).abs() < 1e-5 * res5);
    assert!(lines[8].starts_with("# direct: after 5 sweeps"));
    assert!(lines[9].starts_with("# residual: after 5 sweeps"));

    // A run cut short: its last sweep gets a row of its own, and later rows show "-" for it.
    let cut = run(&BairdSettings {
        sweeps: 3000,
        alpha: 0.8,
        record_every: 1000,
        ..BairdSettings::default()
    })
    .unwrap();
    let k = cut.direct.overflowed_at.unwrap();
    let text = cut.render_text();
    let rows: Vec<Vec<&str>> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim_start().starts_with("sweep"))
        .map(|l| l.split_whitespace().collect())
        .collect();
    let sweeps: Vec<String> = rows.iter().map(|r| r[0].to_string()).collect();
    let want: Vec<String> = [0, 1000, k - 1, 2000, 3000]
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(sweeps, want, "{text}");
    let last_direct = rows
        .iter()
        .position(|r| r[0] == (k - 1).to_string())
        .unwrap();
    assert_eq!(
        rows[last_direct][3],
        "-",
        "the residual run has no record of sweep {}",
        k - 1
    );
    assert_ne!(rows[last_direct][1], "-");
    assert_eq!(rows[3][1], "-");
    assert_eq!(rows[4][1], "-");
    assert_ne!(rows[4][3], "-");

    let json: serde_json::Value = serde_json::to_value(&r).unwrap();
    assert_eq!(json["settings"]["sweeps"], 5);
    assert_eq!(json["direct"]["gradient"], "direct");
    assert_eq!(json["residual"]["gradient"], "residual");
    assert_eq!(json["direct"]["weight_norm"].as_array().unwrap().len(), 6);
    assert_eq!(json["residual"]["weights"][0].as_array().unwrap().len(), 8);
    assert!(json["direct"]["overflowed_at"].is_null());
}

#[test]
fn synchronous_holds_steps_back_until_commit() {
    let mut a = Synchronous::new(Linear::new(vec![1.0, 2.0]));
    a.step(0.5, &[1.0, 0.0], Tuned::All).unwrap();
    a.step(2.0, &[0.0, 1.0], Tuned::All).unwrap();
    assert_eq!(
        a.value(&[1.0, 1.0]).unwrap(),
        3.0,
        "values still from the old weights"
    );
    assert_eq!(a.pending(), &[0.5, 2.0]);
    a.commit().unwrap();
    assert_eq!(a.inner.weights.as_slice(), &[1.5, 4.0]);
    assert_eq!(a.pending(), &[0.0, 0.0]);
    assert!(matches!(
        a.step(1.0, &[1.0], Tuned::All),
        Err(LearnerError::FeatureLength { .. })
    ));
    a.step(1.0, &[1.0, 1.0], Tuned::All).unwrap();
    let e = a.step(1.0, &[1.0, 1.0], Tuned::Consequents).unwrap_err();
    assert!(matches!(e, LearnerError::MixedTuned { .. }), "{e}");
    assert!(e.to_string().contains("Consequents"), "{e}");
    assert!(a.step(f64::INFINITY, &[1.0, 1.0], Tuned::All).is_err());
    // An overflowing commit is refused and changes nothing.
    let mut b = Synchronous::new(Linear::new(vec![f64::MAX]));
    b.step(1.0, &[f64::MAX], Tuned::All).unwrap();
    assert!(b.commit().is_err());
    assert_eq!(b.inner.weights[0], f64::MAX);
}
