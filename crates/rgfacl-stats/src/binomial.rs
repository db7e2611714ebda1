//! The exact two-sided binomial test, and the binomial pmf that the exact McNemar test sums.
//!
//! Two-sided: the total probability of every outcome no more likely than the one observed,
//! $\sum_{i:\thinspace f(i) \le f(k)} f(i)$ with $f$ the Binomial$(n, p)$ pmf (outcomes within a relative
//! $10^{-7}$ of $f(k)$ count as equally likely, as in scipy's `binomtest`). The pmf is
//! $\exp\bigl(\ln\binom{n}{k} + k\ln p + (n-k)\ln(1-p)\bigr)$ with the binomial coefficient
//! from [`ln_gamma`].

use rgfacl_math as math;

use crate::{ln_gamma, StatsError};

/// The largest number of trials [`binom_test`] and the McNemar tests accept.
pub const MAX_TRIALS: u64 = 10_000_000;

/// `Err` if the count `n` is more than [`MAX_TRIALS`].
pub(crate) fn check_trials(field: &'static str, n: u64) -> Result<(), StatsError> {
    if n > MAX_TRIALS {
        return Err(StatsError::TooMany { field, value: n });
    }
    Ok(())
}

fn ln_choose(n: u64, k: u64) -> f64 {
    ln_gamma(n as f64 + 1.0) - ln_gamma(k as f64 + 1.0) - ln_gamma((n - k) as f64 + 1.0)
}

/// The Binomial(`n`, `p`) pmf at `k`, for `0 < p < 1`.
pub(crate) fn binom_pmf(k: u64, n: u64, p: f64) -> f64 {
    math::exp(ln_choose(n, k) + k as f64 * math::ln(p) + (n - k) as f64 * math::ln_1p(-p))
}

/// The exact two-sided binomial test of `successes` out of `trials` against success probability
/// `p`: the probability of every outcome at most as likely as the one observed.
pub fn binom_test(successes: u64, trials: u64, p: f64) -> Result<f64, StatsError> {
    if !(p > 0.0 && p < 1.0) {
        return Err(StatsError::Range {
            field: "p",
            value: p,
            expected: "must be strictly between 0 and 1",
        });
    }
    if trials == 0 {
        return Err(StatsError::TooFew {
            field: "trials",
            value: 0,
            min: 1,
        });
    }
    check_trials("trials", trials)?;
    if successes > trials {
        return Err(StatsError::SuccessesExceedTrials { successes, trials });
    }
    let (k, n) = (successes, trials);
    if k as f64 == p * n as f64 {
        return Ok(1.0);
    }
    let observed = binom_pmf(k, n, p);
    let limit = observed * (1.0 + 1e-7);
    // The pmf is unimodal: every outcome beyond k on k's side of the mode is less likely than k;
    // on the other side, walk in from the far end and stop where the pmf rises above f(k).
    let mode = (((n + 1) as f64) * p).floor().min(n as f64) as u64;
    let mut total = 0.0;
    if k <= mode {
        // Outcomes 0..=k are all at most f(k); then those above the mode with f(i) <= f(k).
        for i in 0..=k {
            total += binom_pmf(i, n, p);
        }
        let mut i = n;
        while i > k {
            let f = binom_pmf(i, n, p);
            if f > limit {
                break;
            }
            total += f;
            i -= 1;
        }
    } else {
        for i in k..=n {
            total += binom_pmf(i, n, p);
        }
        let mut i = 0;
        while i < k {
            let f = binom_pmf(i, n, p);
            if f > limit {
                break;
            }
            total += f;
            i += 1;
        }
    }
    Ok(total.min(1.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::close;

    #[test]
    fn binomial_test_known_values() {
        // 9 of 10 at p = 1/2: 2 * (1 + 10) / 2^10 (the McNemar p-value of 9 vs 1).
        assert!(close(binom_test(9, 10, 0.5).unwrap(), 22.0 / 1024.0, 1e-13));
        // Asymmetric p by enumeration: 3 of 10 at p = 0.2.
        let (k, n, p) = (3u64, 10u64, 0.2f64);
        let pmf: Vec<f64> = (0..=n)
            .map(|i| (ln_choose(n, i) + i as f64 * p.ln() + (n - i) as f64 * (1.0 - p).ln()).exp())
            .collect();
        let want: f64 = pmf
            .iter()
            .filter(|&&f| f <= pmf[k as usize] * (1.0 + 1e-7))
            .sum();
        assert!(close(binom_test(k, n, p).unwrap(), want, 1e-12));
        assert!(binom_test(11, 10, 0.5).is_err());
        assert!(binom_test(1, 10, 1.0)
            .unwrap_err()
            .to_string()
            .contains("p ="));
    }
}
