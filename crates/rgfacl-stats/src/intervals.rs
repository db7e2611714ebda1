//! Confidence intervals: the Wilson score interval for a proportion (a capture rate) and the
//! Student-t interval for a mean (a mean capture time).
//!
//! **Wilson interval** (Wilson 1927). For $k$ successes in $n$ trials, $\hat p = k/n$ and the
//! normal quantile $z$ ([`Z95`] for 95 %), the interval is the set of $p$ whose score test does
//! not reject:
//! $$ \frac{\hat p + \frac{z^2}{2n}}{1 + \frac{z^2}{n}} \pm
//!    \frac{z}{1 + \frac{z^2}{n}}\sqrt{\frac{\hat p(1-\hat p)}{n} + \frac{z^2}{4n^2}}. $$
//! Unlike the Wald interval $\hat p \pm z\sqrt{\hat p(1-\hat p)/n}$ it stays inside $[0, 1]$ and
//! does not collapse to a point when $k = 0$ or $k = n$.
//!
//! **t interval** (Student 1908). $\bar x \pm t_{1-(1-c)/2,\thinspace n-1}\thinspace s/\sqrt n$ with $s$ the
//! sample standard deviation ($n - 1$ in the denominator) and $t_{q,\nu}$ the $q$-quantile of
//! Student's t with $\nu$ degrees of freedom ([`student_t_quantile`]).

use serde::Serialize;

use crate::sample::{check_sample, mean_sd};
use crate::{student_t_quantile, StatsError};

/// The standard normal 97.5 % quantile: $z$ for a two-sided 95 % interval.
pub const Z95: f64 = 1.959963984540054;

/// A point estimate with a two-sided confidence interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Interval {
    /// The estimate (the proportion $k/n$, or the sample mean).
    pub estimate: f64,
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

/// A Student-t interval for a mean, with what it was computed from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MeanInterval {
    /// Sample size.
    pub n: usize,
    /// Sample mean $\bar x$ (also `interval.estimate`).
    pub mean: f64,
    /// Sample standard deviation $s$ (denominator $n - 1$).
    pub sd: f64,
    /// The quantile $t_{1-(1-c)/2,\thinspace n-1}$ used.
    pub t: f64,
    /// The interval.
    pub interval: Interval,
}

fn check_z(z: f64) -> Result<(), StatsError> {
    if z.is_finite() && z > 0.0 {
        Ok(())
    } else {
        Err(StatsError::Range {
            field: "z",
            value: z,
            expected: "must be finite and > 0",
        })
    }
}

fn check_confidence(confidence: f64) -> Result<(), StatsError> {
    if confidence > 0.0 && confidence < 1.0 {
        Ok(())
    } else {
        Err(StatsError::Range {
            field: "confidence",
            value: confidence,
            expected: "must be strictly between 0 and 1",
        })
    }
}

/// The Wilson score interval for `successes` out of `trials`, with normal quantile `z`
/// ([`Z95`] for 95 %). `trials` must be at least 1.
pub fn wilson(successes: u64, trials: u64, z: f64) -> Result<Interval, StatsError> {
    check_z(z)?;
    if trials == 0 {
        return Err(StatsError::TooFew {
            field: "trials",
            value: 0,
            min: 1,
        });
    }
    if successes > trials {
        return Err(StatsError::SuccessesExceedTrials { successes, trials });
    }
    let n = trials as f64;
    let p = successes as f64 / n;
    let z2 = z * z;
    let denom = 1.0 + z2 / n;
    let centre = (p + z2 / (2.0 * n)) / denom;
    let half = z / denom * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
    // At k = 0 (k = n) the lower (upper) end is 0 (1) exactly; rounding must not cross it.
    let lo = if successes == 0 {
        0.0
    } else {
        (centre - half).max(0.0)
    };
    let hi = if successes == trials {
        1.0
    } else {
        (centre + half).min(1.0)
    };
    Ok(Interval {
        estimate: p,
        lo,
        hi,
    })
}

/// The two-sided Student-t confidence interval, at level `confidence` (e.g. 0.95), for the mean
/// of `sample` (at least two finite values).
pub fn mean_interval(sample: &[f64], confidence: f64) -> Result<MeanInterval, StatsError> {
    check_confidence(confidence)?;
    if sample.len() < 2 {
        return Err(StatsError::TooFew {
            field: "sample length",
            value: sample.len() as u64,
            min: 2,
        });
    }
    check_sample("sample", sample)?;
    let n = sample.len();
    let (mean, sd) = mean_sd(sample);
    let t = student_t_quantile(1.0 - (1.0 - confidence) / 2.0, (n - 1) as f64)?;
    let half = t * sd / (n as f64).sqrt();
    Ok(MeanInterval {
        n,
        mean,
        sd,
        t,
        interval: Interval {
            estimate: mean,
            lo: mean - half,
            hi: mean + half,
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::close;

    #[test]
    fn wilson_known_values_and_edges() {
        // By hand from the formula for 0 of 10 (lower end 0, upper z^2 / (n + z^2)).
        let z2 = Z95 * Z95;
        let ci = wilson(0, 10, Z95).unwrap();
        assert_eq!(ci.lo, 0.0);
        assert!(close(ci.hi, z2 / (10.0 + z2), 1e-14));
        let ci = wilson(10, 10, Z95).unwrap();
        assert_eq!(ci.hi, 1.0);
        assert!(close(ci.lo, 10.0 / (10.0 + z2), 1e-14));
        // Symmetry: k of n and n - k of n mirror each other.
        let (a, b) = (wilson(3, 17, Z95).unwrap(), wilson(14, 17, Z95).unwrap());
        assert!(close(a.lo, 1.0 - b.hi, 1e-14) && close(a.hi, 1.0 - b.lo, 1e-14));
        // 1/2 of 50 at z = 1.96: the standard textbook (0.3664, 0.6336).
        let ci = wilson(25, 50, 1.96).unwrap();
        assert!((ci.lo - 0.3664).abs() < 1e-4 && (ci.hi - 0.6336).abs() < 1e-4);
        // The score test at either end is exactly z: (k - n p) / sqrt(n p (1 - p)) = +-z.
        let (k, n) = (7.0, 40.0);
        let ci = wilson(7, 40, Z95).unwrap();
        for (p, sign) in [(ci.lo, 1.0), (ci.hi, -1.0)] {
            let score = (k - n * p) / (n * p * (1.0 - p)).sqrt();
            assert!(close(score, sign * Z95, 1e-12));
        }
        assert!(wilson(1, 0, Z95)
            .unwrap_err()
            .to_string()
            .contains("trials"));
        assert!(wilson(5, 4, Z95)
            .unwrap_err()
            .to_string()
            .contains("successes"));
        assert!(wilson(1, 4, 0.0).unwrap_err().to_string().contains("z"));
    }

    #[test]
    fn mean_interval_matches_the_formula() {
        let xs = [10.7, 10.9, 11.2, 10.4, 10.8, 11.0];
        let m = mean_interval(&xs, 0.95).unwrap();
        let mean = xs.iter().sum::<f64>() / 6.0;
        let sd = (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / 5.0).sqrt();
        let t = student_t_quantile(0.975, 5.0).unwrap();
        assert!((t - 2.5706).abs() < 1e-4);
        assert!(close(m.mean, mean, 1e-15) && close(m.sd, sd, 1e-14));
        assert!(close(
            m.interval.hi - m.interval.lo,
            2.0 * t * sd / 6f64.sqrt(),
            1e-13
        ));
        // Higher confidence, wider interval.
        let w99 = mean_interval(&xs, 0.99).unwrap().interval;
        assert!(w99.lo < m.interval.lo && w99.hi > m.interval.hi);
        assert!(mean_interval(&[1.0], 0.95).is_err());
        assert!(mean_interval(&xs, 1.0)
            .unwrap_err()
            .to_string()
            .contains("confidence"));
        let err = mean_interval(&[1.0, f64::NAN], 0.95)
            .unwrap_err()
            .to_string();
        assert!(err.contains("sample[1]"), "{err}");
    }
}
