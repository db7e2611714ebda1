//! Statistics for comparing learners over trials: confidence intervals for a capture rate and a
//! mean capture time, exact and paired tests for two learners run on the same trials, and the
//! Holm–Bonferroni correction for testing several comparisons at once. Pure functions on plain
//! numbers; every bad input is a [`StatsError`].
//!
//! | function | what |
//! | --- | --- |
//! | [`wilson`] | Wilson score interval for a binomial proportion |
//! | [`mean_interval`] | Student-t confidence interval for a mean |
//! | [`paired_t_test`] | two-sided paired t test (e.g. two learners' capture times per trial) |
//! | [`binom_test`] | exact two-sided binomial test |
//! | [`mcnemar_exact`], [`mcnemar_exact_counts`] | exact McNemar test on paired binary outcomes |
//! | [`holm`] | Holm–Bonferroni adjusted p-values |
//! | [`student_t_cdf`], [`student_t_sf`], [`student_t_quantile`] | the Student t distribution |
//! | [`reg_inc_beta`], [`ln_gamma`] | the special functions underneath |
//!
//! **Wilson interval.** For $k$ successes in $n$ trials, $\hat p = k/n$ and the normal quantile
//! $z$ ([`Z95`] for 95 %), the interval is the set of $p$ whose score test does not reject:
//! $$ \frac{\hat p + \frac{z^2}{2n}}{1 + \frac{z^2}{n}} \pm
//!    \frac{z}{1 + \frac{z^2}{n}}\sqrt{\frac{\hat p(1-\hat p)}{n} + \frac{z^2}{4n^2}}. $$
//! Unlike the Wald interval $\hat p \pm z\sqrt{\hat p(1-\hat p)/n}$ it stays inside $[0, 1]$ and
//! does not collapse to a point when $k = 0$ or $k = n$.
//!
//! **t interval.** $\bar x \pm t_{1-(1-c)/2,\,n-1}\, s/\sqrt n$ with $s$ the sample standard
//! deviation ($n - 1$ in the denominator) and $t_{q,\nu}$ the $q$-quantile of Student's t with
//! $\nu$ degrees of freedom.
//!
//! **Student t.** With $x = \nu / (\nu + t^2)$, the upper tail is
//! $P(T > t) = \tfrac12 I_x(\nu/2, 1/2)$ for $t \ge 0$, where $I_x(a, b)$ is the regularized
//! incomplete beta function, evaluated by its continued fraction (modified Lentz) on whichever of
//! $I_x(a, b) = 1 - I_{1-x}(b, a)$ converges fast. The quantile inverts the tail by bisection on
//! $t$ after bracketing, so it is as accurate as the tail itself for any $\nu > 0$ (no table).
//!
//! **Exact McNemar.** Two learners on the same $n$ trials: of the pairs where exactly one
//! succeeded, $b$ are "first only" and $c$ "second only". Under the null hypothesis that both
//! succeed equally often, $b \sim \mathrm{Binomial}(b + c, 1/2)$; the p-value is the two-sided
//! exact binomial test of that, $\min\bigl(1, 2\,P(X \le \min(b, c))\bigr)$. Concordant pairs carry
//! no information and do not enter.
//!
//! **Exact binomial test.** Two-sided: the total probability of every outcome no more likely than
//! the one observed, $\sum_{i:\,f(i) \le f(k)} f(i)$ with $f$ the Binomial$(n, p)$ pmf (outcomes
//! within a relative $10^{-7}$ of $f(k)$ count as equally likely, as in scipy's `binomtest`).
//!
//! **Holm–Bonferroni.** Sort the $m$ p-values, $p_{(1)} \le \dots \le p_{(m)}$; the adjusted
//! values are $\tilde p_{(i)} = \max_{j \le i} \min\bigl(1, (m - j + 1)\,p_{(j)}\bigr)$, returned in
//! the input order. Rejecting every hypothesis with $\tilde p \le \alpha$ controls the
//! family-wise error rate at $\alpha$ under any dependence.
//!
//! ```
//! use pe_sim::stats::{holm, mcnemar_exact_counts, wilson, Z95};
//! let ci = wilson(18, 20, Z95).unwrap();
//! assert!(ci.lo < 0.9 && 0.9 < ci.hi && ci.hi < 1.0);
//! let p = mcnemar_exact_counts(9, 1).unwrap().p_value; // 2 * 11 / 1024
//! assert!((p - 0.021484375).abs() < 1e-12);
//! assert_eq!(holm(&[0.01, 0.04]).unwrap(), vec![0.02, 0.04]);
//! ```

use fuzzy_core::math;
use serde::Serialize;

/// The standard normal 97.5 % quantile: $z$ for a two-sided 95 % interval.
pub const Z95: f64 = 1.959963984540054;

/// The largest number of trials [`binom_test`] and the McNemar tests accept.
pub const MAX_TRIALS: u64 = 10_000_000;

/// What can go wrong: each variant names the argument and the value found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StatsError {
    /// A count that must be at least some minimum was not.
    #[error("{field} = {value}: need at least {min}")]
    TooFew {
        /// which argument
        field: &'static str,
        /// the value found
        value: u64,
        /// the smallest allowed
        min: u64,
    },
    /// More successes than trials.
    #[error("successes = {successes} is more than trials = {trials}")]
    SuccessesExceedTrials {
        /// successes given
        successes: u64,
        /// trials given
        trials: u64,
    },
    /// More trials than [`MAX_TRIALS`].
    #[error("{field} = {value} is more than the {max} allowed", max = MAX_TRIALS)]
    TooMany {
        /// which argument
        field: &'static str,
        /// the value found
        value: u64,
    },
    /// A real argument outside its range.
    #[error("{field} = {value}: {expected}")]
    Range {
        /// which argument
        field: &'static str,
        /// the value found
        value: f64,
        /// what was expected
        expected: &'static str,
    },
    /// An element of a sample was NaN or infinite.
    #[error("{field}[{index}] = {value} is not finite")]
    NonFinite {
        /// which sample
        field: &'static str,
        /// position in it
        index: usize,
        /// the value found
        value: f64,
    },
    /// Two paired samples of different lengths.
    #[error(
        "paired samples differ in length: {first} has {n_first} values, {second} has {n_second}"
    )]
    Unpaired {
        /// name of the first sample
        first: &'static str,
        /// its length
        n_first: usize,
        /// name of the second sample
        second: &'static str,
        /// its length
        n_second: usize,
    },
    /// Every paired difference is the same, so the t statistic is undefined.
    #[error(
        "all {n} paired differences equal {value}: the t statistic is undefined (zero variance)"
    )]
    ZeroVariance {
        /// number of pairs
        n: usize,
        /// the common difference
        value: f64,
    },
}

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
    /// The quantile $t_{1-(1-c)/2,\,n-1}$ used.
    pub t: f64,
    /// The interval.
    pub interval: Interval,
}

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

fn check_trials(field: &'static str, n: u64) -> Result<(), StatsError> {
    if n > MAX_TRIALS {
        return Err(StatsError::TooMany { field, value: n });
    }
    Ok(())
}

fn check_sample(field: &'static str, xs: &[f64]) -> Result<(), StatsError> {
    match xs.iter().position(|x| !x.is_finite()) {
        Some(index) => Err(StatsError::NonFinite {
            field,
            index,
            value: xs[index],
        }),
        None => Ok(()),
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

fn mean_sd(xs: &[f64]) -> (f64, f64) {
    let n = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / n;
    // Two-pass variance: no cancellation for samples far from zero.
    let ss: f64 = xs.iter().map(|x| (x - mean) * (x - mean)).sum();
    (mean, (ss / (n - 1.0)).sqrt())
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

fn ln_choose(n: u64, k: u64) -> f64 {
    ln_gamma(n as f64 + 1.0) - ln_gamma(k as f64 + 1.0) - ln_gamma((n - k) as f64 + 1.0)
}

/// The Binomial(`n`, `p`) pmf at `k`, for `0 < p < 1`.
fn binom_pmf(k: u64, n: u64, p: f64) -> f64 {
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

/// Holm–Bonferroni adjusted p-values, in the order given. Each must be in [0, 1]; an empty slice
/// gives an empty vector.
pub fn holm(p_values: &[f64]) -> Result<Vec<f64>, StatsError> {
    if let Some(i) = p_values.iter().position(|p| !(0.0..=1.0).contains(p)) {
        return Err(StatsError::Range {
            field: "p_values",
            value: p_values[i],
            expected: "every p-value must be in [0, 1]",
        });
    }
    let m = p_values.len();
    let mut order: Vec<usize> = (0..m).collect();
    // Stable, so tied p-values keep their input order (their adjusted values are equal anyway).
    order.sort_by(|&a, &b| p_values[a].total_cmp(&p_values[b]));
    let mut adjusted = vec![0.0; m];
    let mut running = 0.0f64;
    for (rank, &i) in order.iter().enumerate() {
        let scaled = ((m - rank) as f64 * p_values[i]).min(1.0);
        running = running.max(scaled);
        adjusted[i] = running;
    }
    Ok(adjusted)
}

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
fn inc_beta(a: f64, b: f64, x: f64, y: f64) -> f64 {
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

/// The largest degrees of freedom the t functions accept. For large `df` the continued fraction
/// cancels in the body of the distribution: the relative error of a tail probability grows
/// like $10^{-17}\,\nu$ (about $10^{-12}$ at $\nu = 10^5$, $2\cdot10^{-10}$ at $10^7$; exact to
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
    use std::f64::consts::PI;

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs().max(1e-300)
    }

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
    fn binomial_and_mcnemar_exact() {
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
        // The binomial test at p = 1/2 is the McNemar p-value.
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

    #[test]
    fn holm_adjusts_and_stays_monotone() {
        let adj = holm(&[0.01, 0.04, 0.03, 0.005]).unwrap();
        let want = [0.03, 0.06, 0.06, 0.02];
        for (a, w) in adj.iter().zip(want) {
            assert!(close(*a, w, 1e-14), "{adj:?}");
        }
        assert_eq!(holm(&[0.6, 0.9]).unwrap(), vec![1.0, 1.0]);
        assert_eq!(holm(&[]).unwrap(), Vec::<f64>::new());
        assert_eq!(holm(&[0.2]).unwrap(), vec![0.2]);
        // Monotone in the order of the raw p-values, and never below them.
        let ps = [0.001, 0.5, 0.02, 0.019, 0.3, 0.0001];
        let adj = holm(&ps).unwrap();
        let mut idx: Vec<usize> = (0..ps.len()).collect();
        idx.sort_by(|&a, &b| ps[a].total_cmp(&ps[b]));
        assert!(idx.windows(2).all(|w| adj[w[0]] <= adj[w[1]]));
        assert!(ps.iter().zip(&adj).all(|(p, a)| a >= p));
        assert!(holm(&[0.1, 1.5])
            .unwrap_err()
            .to_string()
            .contains("p_values"));
        assert!(holm(&[f64::NAN]).is_err());
    }
}
