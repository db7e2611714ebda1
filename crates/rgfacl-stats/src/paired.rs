//! Tests for two learners run on the same trials: the paired t test on a real outcome per trial
//! (a capture time) and the exact McNemar test on a binary one (captured or not).
//!
//! **Paired t test** (Student 1908). With $d_i$ the differences `first[i] - second[i]`, $\bar d$
//! their mean and $s_d$ their sample standard deviation, $t = \bar d / (s_d / \sqrt n)$ and the
//! two-sided p-value is $P(|T_{n-1}| \ge |t|)$ ([`student_t_sf`]).
//!
//! **Exact McNemar** (McNemar 1947, in its exact, binomial form). Two learners on the same $n$
//! trials: of the pairs where exactly one succeeded, $b$ are "first only" and $c$ "second only".
//! Under the null hypothesis that both succeed equally often, $b \sim \mathrm{Binomial}(b + c,
//! 1/2)$; the p-value is the two-sided exact binomial test of that,
//! $\min\bigl(1, 2\thinspace P(X \le \min(b, c))\bigr)$. Concordant pairs carry no information and do
//! not enter.

use serde::Serialize;

use crate::binomial::{binom_pmf, check_trials};
use crate::sample::{check_sample, mean_sd};
use crate::{student_t_sf, StatsError};

/// A paired t test.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PairedT {
    /// Number of pairs.
    pub n: usize,
    /// Mean of the differences `first - second`.
    pub mean_diff: f64,
    /// Standard deviation of the differences (denominator $n - 1$).
    pub sd_diff: f64,
    /// $t = \bar d / (s_d / \sqrt n)$.
    pub t: f64,
    /// Degrees of freedom, $n - 1$.
    pub df: f64,
    /// Two-sided p-value, $P(|T_{n-1}| \ge |t|)$.
    pub p_value: f64,
}

/// An exact McNemar test.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct McNemar {
    /// Pairs where only the first succeeded ($b$).
    pub first_only: u64,
    /// Pairs where only the second succeeded ($c$).
    pub second_only: u64,
    /// Pairs where both succeeded.
    pub both: u64,
    /// Pairs where neither did.
    pub neither: u64,
    /// Two-sided exact p-value.
    pub p_value: f64,
}

/// The two-sided paired t test of `first[i] - second[i]` having mean zero (e.g. two learners'
/// capture times on the same trials). Needs at least two pairs whose differences are not all
/// equal.
pub fn paired_t_test(first: &[f64], second: &[f64]) -> Result<PairedT, StatsError> {
    if first.len() != second.len() {
        return Err(StatsError::Unpaired {
            first: "first",
            n_first: first.len(),
            second: "second",
            n_second: second.len(),
        });
    }
    if first.len() < 2 {
        return Err(StatsError::TooFew {
            field: "number of pairs",
            value: first.len() as u64,
            min: 2,
        });
    }
    check_sample("first", first)?;
    check_sample("second", second)?;
    let d: Vec<f64> = first.iter().zip(second).map(|(a, b)| a - b).collect();
    check_sample("first - second", &d)?;
    let n = d.len();
    let (mean, sd) = mean_sd(&d);
    if sd == 0.0 {
        return Err(StatsError::ZeroVariance { n, value: d[0] });
    }
    let df = (n - 1) as f64;
    let t = mean / (sd / (n as f64).sqrt());
    let p_value = (2.0 * student_t_sf(t.abs(), df)?).min(1.0);
    Ok(PairedT {
        n,
        mean_diff: mean,
        sd_diff: sd,
        t,
        df,
        p_value,
    })
}

/// The exact McNemar test from the discordant counts: `first_only` pairs where only the first
/// learner succeeded and `second_only` where only the second did. With no discordant pair the
/// p-value is 1.
pub fn mcnemar_exact_counts(first_only: u64, second_only: u64) -> Result<McNemar, StatsError> {
    check_trials("first_only", first_only)?;
    check_trials("second_only", second_only)?;
    let n = first_only + second_only;
    check_trials("first_only + second_only", n)?;
    let p_value = if n == 0 {
        1.0
    } else {
        let k = first_only.min(second_only);
        let tail: f64 = (0..=k).map(|i| binom_pmf(i, n, 0.5)).sum();
        (2.0 * tail).min(1.0)
    };
    Ok(McNemar {
        first_only,
        second_only,
        both: 0,
        neither: 0,
        p_value,
    })
}

/// The exact McNemar test on two learners' per-trial outcomes (`true` = captured), paired by
/// trial.
pub fn mcnemar_exact(first: &[bool], second: &[bool]) -> Result<McNemar, StatsError> {
    if first.len() != second.len() {
        return Err(StatsError::Unpaired {
            first: "first",
            n_first: first.len(),
            second: "second",
            n_second: second.len(),
        });
    }
    let (mut b, mut c, mut both, mut neither) = (0u64, 0u64, 0u64, 0u64);
    for (&x, &y) in first.iter().zip(second) {
        match (x, y) {
            (true, false) => b += 1,
            (false, true) => c += 1,
            (true, true) => both += 1,
            (false, false) => neither += 1,
        }
    }
    Ok(McNemar {
        both,
        neither,
        ..mcnemar_exact_counts(b, c)?
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::close;

    #[test]
    fn paired_t_known_value() {
        // Differences 1, 2, 3, 4: mean 2.5, sd sqrt(5/3), t = 2.5 / (sd / 2) = 3.8730; df = 3.
        let a = [2.0, 4.0, 6.0, 8.0];
        let b = [1.0, 2.0, 3.0, 4.0];
        let r = paired_t_test(&a, &b).unwrap();
        let t = 2.5 / ((5.0f64 / 3.0).sqrt() / 2.0);
        assert!(close(r.t, t, 1e-14) && r.df == 3.0);
        assert!(close(r.p_value, 2.0 * student_t_sf(t, 3.0).unwrap(), 1e-14));
        assert!((r.p_value - 0.0305).abs() < 1e-4, "{}", r.p_value);
        let swapped = paired_t_test(&b, &a).unwrap();
        assert!(close(swapped.t, -t, 1e-14) && close(swapped.p_value, r.p_value, 1e-14));
        assert!(paired_t_test(&a, &b[..3]).is_err());
        assert!(matches!(
            paired_t_test(&a, &a),
            Err(StatsError::ZeroVariance { .. })
        ));
    }

    #[test]
    fn mcnemar_exact_known_values() {
        // 9 vs 1 discordant: 2 * (1 + 10) / 2^10.
        let m = mcnemar_exact_counts(9, 1).unwrap();
        assert!(close(m.p_value, 22.0 / 1024.0, 1e-13));
        assert_eq!(mcnemar_exact_counts(1, 9).unwrap().p_value, m.p_value);
        assert_eq!(mcnemar_exact_counts(0, 0).unwrap().p_value, 1.0);
        assert_eq!(mcnemar_exact_counts(5, 5).unwrap().p_value, 1.0);
        // 0 vs 6: 2 / 64.
        assert!(close(
            mcnemar_exact_counts(0, 6).unwrap().p_value,
            2.0 / 64.0,
            1e-13
        ));
        // By pairs: concordant pairs are counted but do not change the p-value.
        let first = [true, true, false, true, false, true, true];
        let second = [true, false, false, false, true, false, false];
        let m = mcnemar_exact(&first, &second).unwrap();
        assert_eq!(
            (m.first_only, m.second_only, m.both, m.neither),
            (4, 1, 1, 1)
        );
        assert!(close(m.p_value, 2.0 * 6.0 / 32.0, 1e-13));
        assert!(mcnemar_exact(&first, &second[..3]).is_err());
    }
}
