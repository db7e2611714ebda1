//! Descriptive statistics of a sample, shared by the interval and the paired t test: the mean and
//! the sample standard deviation $s = \sqrt{\sum_i (x_i - \bar x)^2 / (n - 1)}$ (two passes:
//! the mean first, then the squared deviations from it, so no cancellation for samples far from
//! zero), and the check that every value is finite.

use crate::StatsError;

/// `Err` naming the first element of `xs` that is NaN or infinite.
pub(crate) fn check_sample(field: &'static str, xs: &[f64]) -> Result<(), StatsError> {
    match xs.iter().position(|x| !x.is_finite()) {
        Some(index) => Err(StatsError::NonFinite {
            field,
            index,
            value: xs[index],
        }),
        None => Ok(()),
    }
}

/// The mean and the sample standard deviation (denominator $n - 1$) of `xs`, at least two values.
pub(crate) fn mean_sd(xs: &[f64]) -> (f64, f64) {
    let n = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / n;
    // Two-pass variance: no cancellation for samples far from zero.
    let ss: f64 = xs.iter().map(|x| (x - mean) * (x - mean)).sum();
    (mean, (ss / (n - 1.0)).sqrt())
}
