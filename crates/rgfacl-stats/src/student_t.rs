//! Student's t distribution (Student 1908): upper tail, CDF and quantile, for any real degrees of
//! freedom $\nu$ in $(0, 10^7]$.
//!
//! With $x = \nu / (\nu + t^2)$, the upper tail is $P(T > t) = \tfrac12 I_x(\nu/2, 1/2)$ for
//! $t \ge 0$, where $I_x(a, b)$ is the regularized incomplete beta function ([`reg_inc_beta`]).
//! The quantile inverts the tail by bisection on $t$ after bracketing, so it is as accurate as
//! the tail itself for any $\nu > 0$ (no table).

#[cfg(doc)]
use crate::reg_inc_beta;
use crate::special::inc_beta;
use crate::StatsError;

/// The largest degrees of freedom the t functions accept. For large `df` the continued fraction
/// cancels in the body of the distribution: the relative error of a tail probability grows
/// like $10^{-17}\thinspace\nu$ (about $10^{-12}$ at $\nu = 10^5$, $2\cdot10^{-10}$ at $10^7$; exact to
/// rounding for $\nu \le 10^4$). Beyond $10^7$ the normal quantile is within $3\cdot10^{-7}$ of
/// the t one anyway.
pub const MAX_DF: f64 = 1e7;

fn check_df(df: f64) -> Result<(), StatsError> {
    if df > 0.0 && df <= MAX_DF {
        Ok(())
    } else {
        Err(StatsError::Range {
            field: "df",
            value: df,
            expected: "degrees of freedom must be in (0, 1e7]",
        })
    }
}

/// The upper tail $P(T > t)$ of Student's t with `df` degrees of freedom (any real `df` in (0, [`MAX_DF`]]).
pub fn student_t_sf(t: f64, df: f64) -> Result<f64, StatsError> {
    check_df(df)?;
    if t.is_nan() {
        return Err(StatsError::Range {
            field: "t",
            value: t,
            expected: "must not be NaN",
        });
    }
    if t.is_infinite() {
        return Ok(if t > 0.0 { 0.0 } else { 1.0 });
    }
    // x = df / (df + t^2) and 1 - x = t^2 / (df + t^2), each formed directly; large |t| must
    // not overflow t^2.
    let (x, y) = if t.abs() > 1e150 {
        (0.0, 1.0)
    } else {
        let t2 = t * t;
        (df / (df + t2), t2 / (df + t2))
    };
    let half_tail = 0.5 * inc_beta(df / 2.0, 0.5, x, y);
    Ok(if t >= 0.0 { half_tail } else { 1.0 - half_tail })
}

/// The CDF $P(T \le t)$ of Student's t with `df` degrees of freedom.
pub fn student_t_cdf(t: f64, df: f64) -> Result<f64, StatsError> {
    // Symmetry keeps the small lower tail accurate (1 - sf would lose it).
    student_t_sf(-t, df)
}

/// The `q`-quantile of Student's t with `df` degrees of freedom, `0 < q < 1`: the $t$ with
/// $P(T \le t) = q$. Bisection on the tail probability after bracketing.
pub fn student_t_quantile(q: f64, df: f64) -> Result<f64, StatsError> {
    check_df(df)?;
    if !(q > 0.0 && q < 1.0) {
        return Err(StatsError::Range {
            field: "q",
            value: q,
            expected: "must be strictly between 0 and 1",
        });
    }
    if q == 0.5 {
        return Ok(0.0);
    }
    // Solve P(T > t) = tail for t > 0, then restore the sign.
    let (tail, sign) = if q > 0.5 { (1.0 - q, 1.0) } else { (q, -1.0) };
    let mut hi = 1.0;
    while student_t_sf(hi, df)? > tail {
        hi *= 2.0;
        if !hi.is_finite() {
            return Err(StatsError::Range {
                field: "q",
                value: q,
                expected: "the quantile is too far in the tail to represent",
            });
        }
    }
    let mut lo = 0.0;
    for _ in 0..2000 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if student_t_sf(mid, df)? > tail {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(sign * 0.5 * (lo + hi))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{close, Z95};
    use std::f64::consts::PI;

    #[test]
    fn student_t_closed_forms() {
        // df = 1 (Cauchy): F(t) = 1/2 + atan(t)/pi; df = 2: F(t) = 1/2 + t / (2 sqrt(2 + t^2)).
        // The lower tails in forms without cancellation: atan(1/|t|)/pi and 1/(s (s + |t|)).
        for &t in &[-50.0f64, -3.0, -0.4, 0.0, 0.1, 1.0, 2.5, 12.0, 1e4] {
            let c1 = if t < 0.0 {
                (1.0 / -t).atan() / PI
            } else {
                0.5 + f64::atan(t) / PI
            };
            assert!(close(student_t_cdf(t, 1.0).unwrap(), c1, 1e-12), "{t}");
            let s = (2.0 + t * t).sqrt();
            let c2 = if t < 0.0 {
                1.0 / (s * (s - t))
            } else {
                0.5 + t / (2.0 * s)
            };
            assert!(close(student_t_cdf(t, 2.0).unwrap(), c2, 1e-12), "{t}");
        }
        for &q in &[1e-9, 0.001, 0.025, 0.3, 0.5, 0.9, 0.975, 0.999_999] {
            // tan(pi (q - 1/2)) = -1 / tan(pi q), the second without the pole's rounding.
            let t1 = -1.0 / (PI * q).tan();
            let got = student_t_quantile(q, 1.0).unwrap();
            assert!((got - t1).abs() <= 1e-10 * t1.abs() + 1e-15, "{q}");
            let t2 = (2.0 * q - 1.0) / (2.0 * q * (1.0 - q)).sqrt();
            assert!(close(student_t_quantile(q, 2.0).unwrap(), t2, 1e-10), "{q}");
        }
        // Large df: the Cornish-Fisher expansion about the normal quantile z,
        // t = z + (z^3 + z) / (4 df) + (5 z^5 + 16 z^3 + 3 z) / (96 df^2)
        //     + (3 z^7 + 19 z^5 + 17 z^3 - 15 z) / (384 df^3) + O(df^-4).
        let z = Z95;
        for &df in &[1e3, 1e4, 1e5, 1e6, 1e7] {
            let cf = z
                + (z.powi(3) + z) / (4.0 * df)
                + (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / (96.0 * df * df)
                + (3.0 * z.powi(7) + 19.0 * z.powi(5) + 17.0 * z.powi(3) - 15.0 * z)
                    / (384.0 * df.powi(3));
            let got = student_t_quantile(0.975, df).unwrap();
            // The documented accuracy: relative error about 1e-17 df (see MAX_DF).
            assert!(close(got, cf, 1e-12 + 2e-17 * df), "df {df}: {got} vs {cf}");
        }
        // Textbook table values (2-sided 95 %, df = 10 and 30; 99 % one-sided df = 5).
        assert!((student_t_quantile(0.975, 10.0).unwrap() - 2.228).abs() < 5e-4);
        assert!((student_t_quantile(0.975, 30.0).unwrap() - 2.042).abs() < 5e-4);
        assert!((student_t_quantile(0.99, 5.0).unwrap() - 3.365).abs() < 5e-4);
        // Quantile and CDF invert each other at fractional df.
        for &df in &[0.7, 3.5, 17.25, 250.0] {
            for &q in &[0.0001, 0.2, 0.8, 0.995] {
                let t = student_t_quantile(q, df).unwrap();
                assert!(close(student_t_cdf(t, df).unwrap(), q, 1e-11), "{df} {q}");
            }
        }
        assert!(student_t_quantile(0.0, 3.0).is_err());
        assert!(student_t_quantile(0.5, 0.0).is_err());
        assert!(student_t_sf(1.0, 2e7)
            .unwrap_err()
            .to_string()
            .contains("df"));
        assert!(student_t_cdf(f64::NAN, 3.0).is_err());
        assert_eq!(student_t_sf(f64::INFINITY, 3.0).unwrap(), 0.0);
    }
}
