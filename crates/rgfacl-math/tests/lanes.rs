//! The lane-wise functions of `rgfacl_math::lanes` give, in every lane, exactly the bits of the
//! scalar function: on any bit pattern, on the ranges the game reaches (headings and arcs
//! within 4 pi, steering within 1 rad, coordinates within 1e4), next to the multiples of pi/2
//! where the reductions change branch, and on the special values; with lanes of different
//! kinds side by side, so a lane's fallback never disturbs its neighbours.
#![allow(clippy::needless_range_loop)]

use std::f64::consts::{FRAC_PI_2, PI};

use proptest::prelude::*;
use rgfacl_math::lanes::{atan2_fast, atan2_lanes, sin_cos_lanes, sin_lanes, tan_lanes, trig_fast};
use rgfacl_math::{atan2, sin, sin_cos, tan};

const SPECIAL: [f64; 24] = [
    0.0,
    -0.0,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::NAN,
    f64::MIN_POSITIVE,
    -f64::MIN_POSITIVE,
    5e-324,
    -5e-324,
    1e-300,
    1.0,
    -1.0,
    1e-9,
    2e-8,
    PI,
    -PI,
    FRAC_PI_2,
    -FRAC_PI_2,
    std::f64::consts::FRAC_PI_4,
    0.6744,
    1.0e10,
    1.7e308,
    f64::MAX,
    -f64::MAX,
];

/// A float of one of the kinds that matter: any bits, the game's ranges, next to k pi/2,
/// a special value, near a high-word branch boundary.
fn float(range: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<u64>().prop_map(f64::from_bits),
        -range..range,
        -1.0..1.0f64,
        (-8i32..=8, -2000i64..2000).prop_map(|(k, d)| {
            let c = k as f64 * FRAC_PI_2;
            f64::from_bits((c.to_bits() as i64 + d) as u64)
        }),
        (0usize..SPECIAL.len()).prop_map(|i| SPECIAL[i]),
        (
            prop_oneof![
                Just(0x3e40_0000u32),
                Just(0x3e46_a09e),
                Just(0x3e50_0000),
                Just(0x3fe5_9428),
                Just(0x3fe9_21fb),
                Just(0x3ff9_21fb),
                Just(0x4002_d97c),
                Just(0x4009_21fb),
                Just(0x400f_6a7a),
                Just(0x4012_d97c),
                Just(0x4015_fdbc),
                Just(0x4019_21fb),
                Just(0x401c_463b),
                Just(0x4139_21fb),
                Just(0x2000_0000),
                Just(0x5fe0_0000),
                Just(0x3fdc_0000),
                Just(0x3fe6_0000),
                Just(0x3ff3_0000),
                Just(0x4003_8000),
            ],
            -1i32..=1,
            any::<u32>(),
            any::<bool>()
        )
            .prop_map(|(h, dh, lo, neg)| {
                let h = (h as i64 + dh as i64) as u64;
                let v = f64::from_bits(h << 32 | lo as u64);
                if neg {
                    -v
                } else {
                    v
                }
            }),
    ]
}

fn lanes<const N: usize>(range: f64) -> impl Strategy<Value = [f64; N]> {
    proptest::collection::vec(float(range), N).prop_map(|v| v.try_into().unwrap())
}

fn check_trig<const N: usize>(x: [f64; N]) -> Result<(), TestCaseError> {
    let (s, c) = sin_cos_lanes(&x);
    let s1 = sin_lanes(&x);
    let t = tan_lanes(&x);
    for i in 0..N {
        let (ws, wc) = sin_cos(x[i]);
        prop_assert_eq!(s[i].to_bits(), ws.to_bits(), "sin_cos.0 of {:e}", x[i]);
        prop_assert_eq!(c[i].to_bits(), wc.to_bits(), "sin_cos.1 of {:e}", x[i]);
        prop_assert_eq!(s1[i].to_bits(), sin(x[i]).to_bits(), "sin of {:e}", x[i]);
        prop_assert_eq!(t[i].to_bits(), tan(x[i]).to_bits(), "tan of {:e}", x[i]);
    }
    Ok(())
}

fn check_atan2<const N: usize>(y: [f64; N], x: [f64; N]) -> Result<(), TestCaseError> {
    let a = atan2_lanes(&y, &x);
    for i in 0..N {
        let w = atan2(y[i], x[i]);
        prop_assert_eq!(a[i].to_bits(), w.to_bits(), "atan2({:e}, {:e})", y[i], x[i]);
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn trig_lanes_are_the_scalar_bits(x in lanes::<8>(4.0 * PI)) {
        check_trig(x)?;
    }

    #[test]
    fn trig_lanes_are_the_scalar_bits_for_an_odd_lane_count(x in lanes::<3>(4.0 * PI)) {
        check_trig(x)?;
    }

    #[test]
    fn trig_lanes_are_the_scalar_bits_within_pi_over_4(
        x in proptest::collection::vec(prop_oneof![-0.8..0.8f64, -1e-7..1e-7f64], 8)
    ) {
        check_trig::<8>(x.try_into().unwrap())?;
    }

    #[test]
    fn atan2_lanes_are_the_scalar_bits(y in lanes::<8>(1e4), x in lanes::<8>(1e4)) {
        check_atan2(y, x)?;
    }

    #[test]
    fn atan2_lanes_are_the_scalar_bits_in_the_game(
        y in proptest::collection::vec(-1e4..1e4f64, 8),
        x in proptest::collection::vec(-1e4..1e4f64, 8),
    ) {
        check_atan2::<8>(y.try_into().unwrap(), x.try_into().unwrap())?;
    }
}

/// A dense deterministic sweep of the game's ranges, every reduction branch below 4 pi.
#[test]
fn sweeps_of_the_game_ranges_are_the_scalar_bits() {
    let n = 40_000;
    for j in 0..n / 8 {
        let x: [f64; 8] = std::array::from_fn(|i| {
            let k = (j * 8 + i) as f64 / n as f64;
            -4.0 * PI + 8.0 * PI * k + 1e-7 * (i as f64)
        });
        check_trig(x).unwrap();
        let u: [f64; 8] = std::array::from_fn(|i| x[i] / (4.0 * PI));
        check_trig(u).unwrap();
        let y: [f64; 8] = std::array::from_fn(|i| 1e4 * (x[(i + 3) % 8] / (4.0 * PI)).powi(3));
        check_atan2(y, x).unwrap();
        check_atan2(x, y).unwrap();
    }
}

/// The lane-wise paths (not the scalar fallback) cover the game's inputs, so the checks
/// above test them: every heading and arc argument within 4 pi but those next to a multiple
/// of pi/2 where rem_pio2 needs a second step, every steering angle, every line of sight.
#[test]
fn the_lane_wise_paths_cover_the_game_ranges() {
    let n = 200_000;
    let (mut trig, mut at) = (0, 0);
    for j in 0..n {
        let k = (j as f64 + 0.5) / n as f64;
        let x = -4.0 * PI + 8.0 * PI * k;
        trig += trig_fast(x) as usize;
        assert!(trig_fast(x / (4.0 * PI)), "{x}");
        let (y, x) = (1e4 * (2.0 * k - 1.0), 1e4 * (0.37 - k).powi(3));
        at += atan2_fast(y, x) as usize;
    }
    assert!(trig >= n - 10, "{trig} of {n}");
    assert!(at >= n - 10, "{at} of {n}");
}
