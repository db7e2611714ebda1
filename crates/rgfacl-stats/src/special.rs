//! The special functions underneath the t distribution and the binomial pmf: $\ln\Gamma$
//! (Lanczos 1964, $g = 7$, nine coefficients, with the reflection formula below $1/2$) and the
//! regularized incomplete beta function $I_x(a, b)$, evaluated by its continued fraction with the
//! modified Lentz method (Lentz 1976; Thompson & Barnett 1986) on whichever side of
//! $I_x(a, b) = 1 - I_{1-x}(b, a)$ converges fast, with $\ln B(a, b)$ by Stirling's series when an
//! argument is large.

use rgfacl_math as math;

use crate::StatsError;

/// $\ln\Gamma(x)$ for $x > 0$ (Lanczos approximation, g = 7, nine terms; relative error about
/// $10^{-15}$).
pub fn ln_gamma(x: f64) -> f64 {
    const G: f64 = 7.0;
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        // Reflection: Gamma(x) Gamma(1 - x) = pi / sin(pi x).
        let pi = std::f64::consts::PI;
        return math::ln((pi / math::sin(pi * x)).abs()) - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let mut a = C[0];
    let t = x + G + 0.5;
    for (i, &c) in C.iter().enumerate().skip(1) {
        a += c / (x + i as f64);
    }
    0.5 * math::ln(2.0 * std::f64::consts::PI) + (x + 0.5) * math::ln(t) - t + math::ln(a)
}

/// The continued fraction of the incomplete beta function (modified Lentz), for
/// $x < (a + 1)/(a + b + 2)$ where it converges quickly.
fn beta_cf(a: f64, b: f64, x: f64) -> f64 {
    const TINY: f64 = 1e-300;
    const EPS: f64 = 1e-16;
    let away_from_zero = |v: f64| if v.abs() < TINY { TINY } else { v };
    // One Lentz step with the term `aa`: updates c and d, returns the factor for h.
    let step = |aa: f64, c: &mut f64, d: &mut f64| {
        *d = 1.0 / away_from_zero(1.0 + aa * *d);
        *c = away_from_zero(1.0 + aa / *c);
        *d * *c
    };
    let (qab, qap, qam) = (a + b, a + 1.0, a - 1.0);
    let mut c = 1.0;
    let mut d = 1.0 / away_from_zero(1.0 - qab * x / qap);
    let mut h = d;
    // Near x = (a + 1)/(a + b + 2) it needs of the order of sqrt(max(a, b)) terms.
    for m in 1..1_000_000 {
        let m = m as f64;
        let m2 = 2.0 * m;
        h *= step(m * (b - m) * x / ((qam + m2) * (a + m2)), &mut c, &mut d);
        let del = step(
            -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2)),
            &mut c,
            &mut d,
        );
        h *= del;
        if (del - 1.0).abs() < EPS {
            break;
        }
    }
    h
}

/// The regularized incomplete beta function $I_x(a, b)$ for $a, b > 0$, $0 \le x \le 1$.
pub fn reg_inc_beta(a: f64, b: f64, x: f64) -> Result<f64, StatsError> {
    for (field, v) in [("a", a), ("b", b)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(StatsError::Range {
                field,
                value: v,
                expected: "must be finite and > 0",
            });
        }
    }
    if !(0.0..=1.0).contains(&x) {
        return Err(StatsError::Range {
            field: "x",
            value: x,
            expected: "must be in [0, 1]",
        });
    }
    Ok(inc_beta(a, b, x, 1.0 - x))
}

/// $\ln\Gamma(x) - \bigl[(x - \tfrac12)\ln x - x + \tfrac12\ln 2\pi\bigr]$ for $x \ge 10$
/// (Stirling's series, five terms: error below $10^{-17}$ there).
fn stirling_correction(x: f64) -> f64 {
    let r = 1.0 / (x * x);
    (1.0 / 12.0 - r * (1.0 / 360.0 - r * (1.0 / 1260.0 - r * (1.0 / 1680.0 - r / 1188.0)))) / x
}

/// $\ln B(a, b) = \ln\Gamma(a) + \ln\Gamma(b) - \ln\Gamma(a + b)$ without the cancellation
/// of three large log-gammas when one argument is large.
fn ln_beta(a: f64, b: f64) -> f64 {
    let (small, big) = if a < b { (a, b) } else { (b, a) };
    if big < 10.0 {
        return ln_gamma(a) + ln_gamma(b) - ln_gamma(a + b);
    }
    // ln Gamma(big) - ln Gamma(small + big) by Stirling, the large terms cancelled by hand.
    let ratio = -(big - 0.5) * math::ln_1p(small / big) - small * math::ln(small + big)
        + small
        + stirling_correction(big)
        - stirling_correction(small + big);
    ln_gamma(small) + ratio
}

/// $I_x(a, b)$ given both $x$ and $y = 1 - x$ (each accurate on its own, so that neither is
/// formed as a difference near 0 or 1), $0 < x < 1$.
pub(crate) fn inc_beta(a: f64, b: f64, x: f64, y: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    if y <= 0.0 {
        return 1.0;
    }
    let ln_x = if x < 0.5 {
        math::ln(x)
    } else {
        math::ln_1p(-y)
    };
    let ln_y = if y < 0.5 {
        math::ln(y)
    } else {
        math::ln_1p(-x)
    };
    let front = math::exp(a * ln_x + b * ln_y - ln_beta(a, b));
    if x < (a + 1.0) / (a + b + 2.0) {
        front * beta_cf(a, b, x) / a
    } else {
        1.0 - front * beta_cf(b, a, y) / b
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::close;
    use std::f64::consts::PI;

    #[test]
    fn ln_gamma_at_known_points() {
        // Gamma(n) = (n - 1)!, Gamma(1/2) = sqrt(pi).
        let mut fact = 1.0f64;
        for n in 1..30 {
            assert!(close(ln_gamma(n as f64), fact.ln(), 1e-13) || n <= 2, "{n}");
            fact *= n as f64;
        }
        assert!(ln_gamma(1.0).abs() < 1e-14 && ln_gamma(2.0).abs() < 1e-14);
        assert!(close(ln_gamma(0.5), PI.sqrt().ln(), 1e-14));
        assert!(close(ln_gamma(0.1), 9.513_507_698_668_732f64.ln(), 1e-13));
    }

    #[test]
    fn incomplete_beta_closed_forms() {
        // I_x(a, 1) = x^a, I_x(1, b) = 1 - (1 - x)^b, I_x(1/2, 1/2) = (2/pi) asin(sqrt x).
        for &x in &[1e-6, 0.01, 0.2, 0.5, 0.77, 0.999] {
            for &a in &[0.3, 1.0, 2.5, 40.0] {
                assert!(close(reg_inc_beta(a, 1.0, x).unwrap(), x.powf(a), 1e-12));
                let want = -(a * (-x).ln_1p()).exp_m1();
                assert!(close(reg_inc_beta(1.0, a, x).unwrap(), want, 1e-12));
            }
            let want = 2.0 / PI * x.sqrt().asin();
            assert!(close(reg_inc_beta(0.5, 0.5, x).unwrap(), want, 1e-12));
        }
        assert!(reg_inc_beta(0.0, 1.0, 0.5).is_err());
        assert!(reg_inc_beta(1.0, 1.0, 1.5).is_err());
    }
}
