//! Property tests of the FIS (issue: TSK inference with exact gradients).
#![allow(clippy::needless_range_loop)]

use fuzzy_core::{Fis, FisError, Tuned};
use proptest::prelude::*;

/// A random FIS with 1-3 inputs, 1-4 MFs per input, and an input vector near its means.
fn fis_and_input() -> impl Strategy<Value = (Fis, Vec<f64>)> {
    (1usize..=3, 1usize..=4).prop_flat_map(|(n, h)| {
        let l = h.pow(n as u32);
        (
            prop::collection::vec(-3.0f64..3.0, n * h),
            prop::collection::vec(0.3f64..3.0, n * h),
            prop::collection::vec(-2.0f64..2.0, l),
            prop::collection::vec(-4.0f64..4.0, n),
        )
            .prop_map(move |(m, s, k, x)| (Fis::new(n, h, m, s, k).unwrap(), x))
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn normalized_firing_is_a_distribution((mut fis, x) in fis_and_input()) {
        let mut phi = vec![0.0; fis.n_rules()];
        fis.normalized_firing(&x, &mut phi).unwrap();
        for &p in &phi {
            prop_assert!((0.0..=1.0).contains(&p), "phi = {p}");
        }
        let sum: f64 = phi.iter().sum();
        prop_assert!((sum - 1.0).abs() < 1e-12, "sum = {sum}");
    }

    #[test]
    fn output_lies_between_smallest_and_largest_consequent((mut fis, x) in fis_and_input()) {
        let z = fis.eval(&x).unwrap();
        let lo = fis.consequents().iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = fis.consequents().iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        prop_assert!(z >= lo - 1e-12 && z <= hi + 1e-12, "{lo} <= {z} <= {hi}");
    }

    #[test]
    fn eval_grad_value_equals_eval_bit_for_bit((mut fis, x) in fis_and_input()) {
        let mut g = vec![0.0; fis.n_params()];
        let z1 = fis.eval_grad(&x, &mut g).unwrap();
        let z2 = fis.eval(&x).unwrap();
        prop_assert_eq!(z1.to_bits(), z2.to_bits(), "eval and eval_grad agree to the bit");
    }

    #[test]
    fn analytic_gradient_matches_central_differences((mut fis, x) in fis_and_input()) {
        let mut g = vec![0.0; fis.n_params()];
        fis.eval_grad(&x, &mut g).unwrap();
        let p0 = fis.params().to_vec();
        for p in 0..p0.len() {
            let eps = 1e-6 * (1.0 + p0[p].abs());
            let mut plus = p0.clone();
            plus[p] += eps;
            let mut minus = p0.clone();
            minus[p] -= eps;
            fis.set_params(&plus).unwrap();
            let zp = fis.eval(&x).unwrap();
            fis.set_params(&minus).unwrap();
            let zm = fis.eval(&x).unwrap();
            fis.set_params(&p0).unwrap();
            let fd = (zp - zm) / (2.0 * eps);
            prop_assert!(
                (fd - g[p]).abs() <= 1e-5 * (1.0 + g[p].abs()),
                "param {p}: analytic {} vs finite difference {fd}", g[p]
            );
        }
    }

    #[test]
    fn serde_round_trip_is_bit_exact((fis, _x) in fis_and_input()) {
        let text = serde_json::to_string(&fis).unwrap();
        let back: Fis = serde_json::from_str(&text).unwrap();
        let a: Vec<u64> = fis.params().iter().map(|v| v.to_bits()).collect();
        let b: Vec<u64> = back.params().iter().map(|v| v.to_bits()).collect();
        prop_assert_eq!(a, b);
        prop_assert_eq!(fis.n_inputs(), back.n_inputs());
        prop_assert_eq!(fis.n_mfs(), back.n_mfs());
        prop_assert_eq!(fis.sigma_floor().to_bits(), back.sigma_floor().to_bits());
    }

    #[test]
    fn input_far_from_every_mean_stays_finite(
        (mut fis, x) in fis_and_input(),
        sign in prop::sample::select(vec![-1.0, 1.0]),
    ) {
        let far: Vec<f64> = x.iter().map(|v| v + sign * 1e6).collect();
        let mut g = vec![0.0; fis.n_params()];
        let z = fis.eval_grad(&far, &mut g).unwrap();
        prop_assert!(z.is_finite());
        for (p, v) in g.iter().enumerate() {
            prop_assert!(v.is_finite(), "grad[{p}] = {v}");
        }
        let mut phi = vec![0.0; fis.n_rules()];
        fis.normalized_firing(&far, &mut phi).unwrap();
        prop_assert!((phi.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn apply_step_keeps_sigmas_above_floor((mut fis, x) in fis_and_input(), scale in -50.0f64..50.0) {
        let mut g = vec![0.0; fis.n_params()];
        fis.eval_grad(&x, &mut g).unwrap();
        fis.apply_step(scale, &g, Tuned::All).unwrap();
        for &s in fis.sigmas() {
            prop_assert!(s >= fis.sigma_floor());
        }
    }
}

#[test]
fn incidence_for_two_inputs_three_mfs_is_eq_93() {
    let fis = Fis::grid(&[(-1.0, 1.0), (-1.0, 1.0)], 3, 0.0).unwrap();
    #[rustfmt::skip]
    let eq93: [[f64; 9]; 6] = [
        [1., 1., 1., 0., 0., 0., 0., 0., 0.],
        [0., 0., 0., 1., 1., 1., 0., 0., 0.],
        [0., 0., 0., 0., 0., 0., 1., 1., 1.],
        [1., 0., 0., 1., 0., 0., 1., 0., 0.],
        [0., 1., 0., 0., 1., 0., 0., 1., 0.],
        [0., 0., 1., 0., 0., 1., 0., 0., 1.],
    ];
    let xi = fis.incidence();
    assert_eq!(xi.shape(), (6, 9));
    for j in 0..6 {
        for l in 0..9 {
            assert_eq!(xi[(j, l)], eq93[j][l], "xi[{j},{l}]");
        }
    }
}

#[test]
fn rule_firing_is_product_of_its_incident_mfs() {
    // Rule 5 (0-based) of n=2, h=3 uses MF 1 of input 0 and MF 2 of input 1 (Eq. 92: omega_6 =
    // {(sigma_2, m_2), (sigma_6, m_6)}).
    let mut fis = Fis::new(
        2,
        3,
        vec![-1.0, 0.0, 1.0, -2.0, 0.0, 2.0],
        vec![0.7, 0.8, 0.9, 1.1, 1.2, 1.3],
        (0..9).map(|l| l as f64).collect(),
    )
    .unwrap();
    let x = [0.3, -0.4];
    let mu = |m: f64, s: f64, v: f64| (-((v - m) / s).powi(2)).exp();
    let mut w = [0.0; 9];
    for a in 0..3 {
        for b in 0..3 {
            w[a * 3 + b] = mu(fis.means()[a], fis.sigmas()[a], x[0])
                * mu(fis.means()[3 + b], fis.sigmas()[3 + b], x[1]);
        }
    }
    let s: f64 = w.iter().sum();
    let mut phi = [0.0; 9];
    fis.normalized_firing(&x, &mut phi).unwrap();
    for l in 0..9 {
        assert!((phi[l] - w[l] / s).abs() < 1e-15, "rule {l}");
    }
    let z: f64 = (0..9).map(|l| w[l] / s * l as f64).sum();
    assert!((fis.eval(&x).unwrap() - z).abs() < 1e-14);
}

#[test]
fn construction_rejects_what_cannot_be_a_fis() {
    let ok = || (vec![0.0, 1.0], vec![1.0, 1.0], vec![0.0, 0.0]);
    let (m, s, k) = ok();
    assert_eq!(Fis::new(0, 2, m, s, k).unwrap_err(), FisError::NoInputs);
    let (m, s, k) = ok();
    assert_eq!(Fis::new(1, 0, m, s, k).unwrap_err(), FisError::NoMfs);
    let (m, _, k) = ok();
    let e = Fis::new(1, 2, m, vec![1.0, 0.0], k).unwrap_err();
    assert_eq!(
        e,
        FisError::NonPositiveSigma {
            index: 1,
            value: 0.0
        }
    );
    assert!(e.to_string().contains("sigmas[1] = 0"), "{e}");
    let (m, _, k) = ok();
    assert!(matches!(
        Fis::new(1, 2, m, vec![1.0, -2.0], k),
        Err(FisError::NonPositiveSigma { index: 1, .. })
    ));
    let (_, s, k) = ok();
    assert!(matches!(
        Fis::new(1, 2, vec![0.0, f64::NAN], s, k),
        Err(FisError::NonFinite {
            field: "means",
            index: 1,
            ..
        })
    ));
    let (m, s, _) = ok();
    assert_eq!(
        Fis::new(1, 2, m, s, vec![0.0]).unwrap_err(),
        FisError::Length {
            field: "consequents",
            expected: 2,
            found: 1
        }
    );
    assert!(matches!(
        Fis::new(40, 3, vec![], vec![], vec![]),
        Err(FisError::TooManyRules { .. })
    ));
    let (m, s, k) = ok();
    let mut fis = Fis::new(1, 2, m, s, k).unwrap();
    assert!(matches!(
        fis.eval(&[f64::NAN]),
        Err(FisError::NonFiniteInput { index: 0, .. })
    ));
    assert!(matches!(
        fis.eval(&[1.0, 2.0]),
        Err(FisError::InputLength {
            expected: 1,
            found: 2
        })
    ));
    assert!(matches!(
        fis.eval(&[1e200]),
        Err(FisError::InputOutOfRange { .. })
    ));
    let before = fis.params().to_vec();
    assert!(fis.apply_step(f64::NAN, &[0.0; 6], Tuned::All).is_err());
    assert!(fis
        .apply_step(1.0, &[0.0, 0.0, 0.0, 0.0, f64::INFINITY, 0.0], Tuned::All)
        .is_err());
    assert!(fis.set_params(&[0.0, 0.0, 1.0, -1.0, 0.0, 0.0]).is_err());
    assert_eq!(
        fis.params(),
        &before[..],
        "a rejected update changes nothing"
    );
    assert!(fis.set_sigma_floor(0.0).is_err());
    let bad = r#"{"n_inputs":1,"n_mfs":2,"means":[0,1],"sigmas":[1,-1],"consequents":[0,0]}"#;
    let e = serde_json::from_str::<Fis>(bad).unwrap_err().to_string();
    assert!(e.contains("sigmas[1]"), "{e}");
    let unknown =
        r#"{"n_inputs":1,"n_mfs":2,"means":[0,1],"sigmas":[1,1],"consequents":[0,0],"x":1}"#;
    assert!(serde_json::from_str::<Fis>(unknown).is_err());
}

#[test]
fn consequents_only_step_leaves_premises_fixed() {
    let mut fis = Fis::grid(&[(-1.0, 1.0), (-2.0, 2.0)], 3, 0.5).unwrap();
    let mut g = vec![0.0; fis.n_params()];
    fis.eval_grad(&[0.2, -0.3], &mut g).unwrap();
    let before = fis.params().to_vec();
    fis.apply_step(0.1, &g, Tuned::Consequents).unwrap();
    assert_eq!(&fis.params()[..12], &before[..12]);
    for l in 0..9 {
        assert_eq!(fis.consequents()[l], before[12 + l] + 0.1 * g[12 + l]);
    }
}

#[test]
fn grid_neighbours_cross_at_one_half() {
    let mut fis = Fis::grid(&[(-1.0, 1.0)], 3, 0.0).unwrap();
    assert_eq!(fis.means(), &[-1.0, 0.0, 1.0]);
    let s = fis.sigmas()[0];
    let mu = (-(0.5f64 / s).powi(2)).exp();
    assert!((mu - 0.5).abs() < 1e-15);
    fis.set_consequents(&[0.0, 1.0, 2.0]).unwrap();
    assert!((fis.eval(&[0.0]).unwrap() - 1.0).abs() < 1e-15);
}
