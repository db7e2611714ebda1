//! The optimised FIS kernels against a plain reference written straight from the equations
//! (with every exponential taken, heap buffers and no shape specialisation), compared bit for
//! bit: the speed work on `Fis` must not move a single last bit of an output or a gradient.
#![allow(clippy::needless_range_loop)]

use fuzzy_core::{Fis, Tuned};
use proptest::prelude::*;

/// Output, normalised firing strengths and gradient (`[means, sigmas, consequents]`) of `fis`
/// at `x`, in the operation order the kernels promise (Eqs. 12-17, 39, 61, 77 with the
/// max-shift of the module documentation).
fn reference(fis: &Fis, x: &[f64]) -> (f64, Vec<f64>, Vec<f64>) {
    let (n, h, l) = (fis.n_inputs(), fis.n_mfs(), fis.n_rules());
    let (m, sg, k) = (fis.means(), fis.sigmas(), fis.consequents());
    let inv: Vec<f64> = sg.iter().map(|s| 1.0 / s).collect();
    let mut mu = vec![0.0; n * h];
    for i in 0..n {
        let mut emax = f64::NEG_INFINITY;
        for j in i * h..(i + 1) * h {
            let d = (x[i] - m[j]) * inv[j];
            mu[j] = -(d * d);
            emax = emax.max(mu[j]);
        }
        for j in i * h..(i + 1) * h {
            mu[j] = rgfacl_math::exp(mu[j] - emax);
        }
    }
    let mut w = vec![0.0; l];
    for (rule, wl) in w.iter_mut().enumerate() {
        let mut prod = 1.0;
        for i in 0..n {
            prod *= mu[i * h + fis.rule_mf(rule, i)];
        }
        *wl = prod;
    }
    let s: f64 = w.iter().sum();
    let inv_s = 1.0 / s;
    let phi: Vec<f64> = w.iter().map(|w| w * inv_s).collect();
    let mut z = 0.0;
    for r in 0..l {
        z += phi[r] * k[r];
    }
    let c: Vec<f64> = (0..l).map(|r| (k[r] - z) * w[r] * inv_s).collect();
    let mut g = vec![0.0; 2 * n * h + l];
    // Per-MF sums in the kernels' order: for input i, the rules of MF a come in blocks of
    // h^(n-1-i) consecutive rules; each block is summed, then the blocks are added in turn.
    for i in 0..n {
        let stride = h.pow((n - 1 - i) as u32);
        for a in 0..h {
            let mut acc = 0.0;
            let mut outer = 0;
            while outer < l {
                let start = outer + a * stride;
                acc += c[start..start + stride].iter().sum::<f64>();
                outer += stride * h;
            }
            let j = i * h + a;
            let dx = x[i] - m[j];
            let t = 2.0 * dx * inv[j] * inv[j] * acc;
            g[j] = t;
            g[n * h + j] = t * dx * inv[j];
        }
    }
    g[2 * n * h..].copy_from_slice(&phi);
    let nf: Vec<f64> = w.iter().map(|w| w / s).collect();
    (z, nf, g)
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|v| v.to_bits()).collect()
}

/// A random FIS (the paper's 2 x 3 shape half of the time), an input near its means and, for
/// the far-input case, inputs well outside them.
fn fis_and_input() -> impl Strategy<Value = (Fis, Vec<f64>)> {
    prop_oneof![Just((2usize, 3usize)), (1usize..=3, 1usize..=4)].prop_flat_map(|(n, h)| {
        let l = h.pow(n as u32);
        (
            prop::collection::vec(-3.0f64..3.0, n * h),
            prop::collection::vec(0.01f64..3.0, n * h),
            prop::collection::vec(-2.0f64..2.0, l),
            prop::collection::vec(-40.0f64..40.0, n),
        )
            .prop_map(move |(m, s, k, x)| (Fis::new(n, h, m, s, k).unwrap(), x))
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn kernels_match_the_reference_bit_for_bit((mut fis, x) in fis_and_input()) {
        let (z, nf, g) = reference(&fis, &x);
        let mut g_fast = vec![0.0; fis.n_params()];
        let z_grad = fis.eval_grad(&x, &mut g_fast).unwrap();
        prop_assert_eq!(z_grad.to_bits(), z.to_bits(), "eval_grad output");
        prop_assert_eq!(bits(&g_fast), bits(&g), "gradient");
        prop_assert_eq!(fis.eval(&x).unwrap().to_bits(), z.to_bits(), "eval output");
        let mut nf_fast = vec![0.0; fis.n_rules()];
        fis.normalized_firing(&x, &mut nf_fast).unwrap();
        prop_assert_eq!(bits(&nf_fast), bits(&nf), "normalised firing");
    }

    #[test]
    fn apply_step_matches_the_reference_bit_for_bit(
        (mut fis, x) in fis_and_input(),
        scale in -5.0f64..5.0,
        all in any::<bool>(),
    ) {
        let mut g = vec![0.0; fis.n_params()];
        fis.eval_grad(&x, &mut g).unwrap();
        let tuned = if all { Tuned::All } else { Tuned::Consequents };
        let ht = fis.n_inputs() * fis.n_mfs();
        let start = if all { 0 } else { 2 * ht };
        let mut want = fis.params().to_vec();
        for i in start..want.len() {
            want[i] += scale * g[i];
        }
        for s in &mut want[ht..2 * ht] {
            if *s < fis.sigma_floor() {
                *s = fis.sigma_floor();
            }
        }
        fis.apply_step(scale, &g, tuned).unwrap();
        prop_assert_eq!(bits(fis.params()), bits(&want));
        // The cached reciprocal widths follow the new widths: evaluating after the step agrees
        // with the reference built from the new parameters.
        let (z, _, g_ref) = reference(&fis, &x);
        let z_fast = fis.eval_grad(&x, &mut g).unwrap();
        prop_assert_eq!(z_fast.to_bits(), z.to_bits());
        prop_assert_eq!(bits(&g), bits(&g_ref));
    }
}

/// Two inputs for one FIS: mostly near the means, sometimes non-finite or absurdly far, so the
/// error paths are compared too.
fn input_pair() -> impl Strategy<Value = (Fis, Vec<f64>, Vec<f64>)> {
    let coord = prop_oneof![
        8 => -40.0f64..40.0,
        1 => Just(f64::NAN),
        1 => Just(1e300),
    ];
    fis_and_input().prop_flat_map(move |(fis, x)| {
        let n = x.len();
        (
            Just(fis),
            prop::collection::vec(coord.clone(), n),
            prop::collection::vec(coord.clone(), n),
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn eval_grad_pair_is_two_eval_grads_bit_for_bit((fis, xa, xb) in input_pair()) {
        let p = fis.n_params();
        let (mut one, mut two) = (fis.clone(), fis);
        let (mut ga, mut gb) = (vec![7.0; p], vec![7.0; p]);
        let seq = one
            .eval_grad(&xa, &mut ga)
            .and_then(|za| Ok((za, one.eval_grad(&xb, &mut gb)?)));
        let (mut ha, mut hb) = (vec![7.0; p], vec![7.0; p]);
        let pair = two.eval_grad_pair(&xa, &xb, &mut ha, &mut hb);
        match (seq, pair) {
            (Ok((za, zb)), Ok((ya, yb))) => {
                prop_assert_eq!((za.to_bits(), zb.to_bits()), (ya.to_bits(), yb.to_bits()));
            }
            (Err(e), Err(f)) => prop_assert_eq!(e.to_string(), f.to_string()),
            (seq, pair) => prop_assert!(false, "sequential {seq:?} vs pair {pair:?}"),
        }
        prop_assert_eq!(bits(&ga), bits(&ha));
        prop_assert_eq!(bits(&gb), bits(&hb));
    }
}

#[test]
fn eval_grad_pair_checks_lengths_like_eval_grad() {
    let mut fis = Fis::grid(&[(-1.0, 1.0), (-2.0, 2.0)], 3, 0.5).unwrap();
    let p = fis.n_params();
    let (mut ga, mut gb, mut short) = (vec![0.0; p], vec![0.0; p], vec![0.0; p - 1]);
    let e = fis
        .eval_grad_pair(&[0.1, 0.2], &[0.3], &mut ga, &mut gb)
        .unwrap_err();
    assert!(e.to_string().contains("input"), "{e}");
    let e = fis
        .eval_grad_pair(&[0.1, 0.2], &[0.3, 0.1], &mut ga, &mut short)
        .unwrap_err();
    assert!(e.to_string().contains("grad"), "{e}");
}

#[test]
fn a_failed_step_changes_nothing() {
    let mut fis = Fis::grid(&[(-1.0, 1.0), (-2.0, 2.0)], 3, 0.5).unwrap();
    let before = fis.clone();
    let mut g = vec![1.0; fis.n_params()];
    g[13] = f64::MAX;
    let err = fis.apply_step(1e10, &g, Tuned::All).unwrap_err();
    assert!(err.to_string().contains("13"), "{err}");
    assert_eq!(bits(fis.params()), bits(before.params()));
    assert!(fis.apply_step(f64::NAN, &g, Tuned::All).is_err());
    assert_eq!(bits(fis.params()), bits(before.params()));
}
