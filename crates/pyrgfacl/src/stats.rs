//! `rgfacl._core.stats_*`, the bindings of [`rgfacl_stats`]: confidence intervals, exact and
//! paired tests, the Holm adjustment and the Student t distribution. Counts are whole numbers
//! (a negative one is a `ValueError` naming it), samples any 1-D array-like of floats, binary
//! outcomes any 1-D array-like of `bool` (or 0 / 1). Results are dicts of floats, or a float.

use pyo3::prelude::*;
use pyo3::types::PyDict;
use rgfacl_stats as stats;

use crate::convert::{array_out, shape_str, take, whole, ArrayIn};
use crate::error::{arg, Result};

fn sample(a: &ArrayIn<'_>, name: &str) -> Result<Vec<f64>> {
    let (shape, v) = take(a);
    if shape.len() != 1 {
        return Err(arg(format!(
            "{name} must be 1-D, got shape {}",
            shape_str(&shape)
        )));
    }
    Ok(v)
}

fn outcomes(a: &ArrayIn<'_>, name: &str) -> Result<Vec<bool>> {
    let v = sample(a, name)?;
    v.iter()
        .enumerate()
        .map(|(i, &x)| match x {
            0.0 => Ok(false),
            1.0 => Ok(true),
            _ => Err(arg(format!(
                "{name}[{i}] = {x}: outcomes must be booleans (or 0 / 1)"
            ))),
        })
        .collect()
}

fn n(obj: &Bound<'_, PyAny>, name: &str) -> Result<u64> {
    let v = whole(obj, name)?;
    u64::try_from(v).map_err(|_| arg(format!("{name} must be a whole number >= 0, got {v}")))
}

fn interval<'py>(py: Python<'py>, i: &stats::Interval) -> Result<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("estimate", i.estimate)?;
    d.set_item("lo", i.lo)?;
    d.set_item("hi", i.hi)?;
    Ok(d)
}

fn mcnemar_dict<'py>(py: Python<'py>, m: &stats::McNemar) -> Result<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("first_only", m.first_only)?;
    d.set_item("second_only", m.second_only)?;
    d.set_item("both", m.both)?;
    d.set_item("neither", m.neither)?;
    d.set_item("p_value", m.p_value)?;
    Ok(d)
}

/// Wilson score interval for `successes` of `trials`: dict `estimate`, `lo`, `hi`.
#[pyfunction]
#[pyo3(signature = (successes, trials, z = stats::Z95))]
pub fn stats_wilson<'py>(
    py: Python<'py>,
    successes: &Bound<'py, PyAny>,
    trials: &Bound<'py, PyAny>,
    z: f64,
) -> Result<Bound<'py, PyDict>> {
    let ci = stats::wilson(n(successes, "successes")?, n(trials, "trials")?, z)?;
    interval(py, &ci)
}

/// Student-t interval for the mean of `sample` at level `confidence`: dict `n`, `mean`, `sd`,
/// `t`, `lo`, `hi`.
#[pyfunction]
#[pyo3(signature = (sample, confidence = 0.95))]
pub fn stats_mean_interval<'py>(
    py: Python<'py>,
    sample: ArrayIn<'py>,
    confidence: f64,
) -> Result<Bound<'py, PyDict>> {
    let xs = self::sample(&sample, "sample")?;
    let m = stats::mean_interval(&xs, confidence)?;
    let d = PyDict::new(py);
    d.set_item("n", m.n)?;
    d.set_item("mean", m.mean)?;
    d.set_item("sd", m.sd)?;
    d.set_item("t", m.t)?;
    d.set_item("lo", m.interval.lo)?;
    d.set_item("hi", m.interval.hi)?;
    Ok(d)
}

/// Two-sided paired t test of `first - second`: dict `n`, `mean_diff`, `sd_diff`, `t`, `df`,
/// `p_value`.
#[pyfunction]
pub fn stats_paired_t_test<'py>(
    py: Python<'py>,
    first: ArrayIn<'py>,
    second: ArrayIn<'py>,
) -> Result<Bound<'py, PyDict>> {
    let a = sample(&first, "first")?;
    let b = sample(&second, "second")?;
    let r = stats::paired_t_test(&a, &b)?;
    let d = PyDict::new(py);
    d.set_item("n", r.n)?;
    d.set_item("mean_diff", r.mean_diff)?;
    d.set_item("sd_diff", r.sd_diff)?;
    d.set_item("t", r.t)?;
    d.set_item("df", r.df)?;
    d.set_item("p_value", r.p_value)?;
    Ok(d)
}

/// Exact two-sided binomial test of `successes` of `trials` against probability `p`.
#[pyfunction]
#[pyo3(signature = (successes, trials, p = 0.5))]
pub fn stats_binom_test(
    successes: &Bound<'_, PyAny>,
    trials: &Bound<'_, PyAny>,
    p: f64,
) -> Result<f64> {
    Ok(stats::binom_test(
        n(successes, "successes")?,
        n(trials, "trials")?,
        p,
    )?)
}

/// Exact McNemar test on paired binary outcomes: dict `first_only`, `second_only`, `both`,
/// `neither`, `p_value`.
#[pyfunction]
pub fn stats_mcnemar_exact<'py>(
    py: Python<'py>,
    first: ArrayIn<'py>,
    second: ArrayIn<'py>,
) -> Result<Bound<'py, PyDict>> {
    let a = outcomes(&first, "first")?;
    let b = outcomes(&second, "second")?;
    mcnemar_dict(py, &stats::mcnemar_exact(&a, &b)?)
}

/// Exact McNemar test from the discordant counts (`both`, `neither` are 0 in the result).
#[pyfunction]
pub fn stats_mcnemar_exact_counts<'py>(
    py: Python<'py>,
    first_only: &Bound<'py, PyAny>,
    second_only: &Bound<'py, PyAny>,
) -> Result<Bound<'py, PyDict>> {
    let m =
        stats::mcnemar_exact_counts(n(first_only, "first_only")?, n(second_only, "second_only")?)?;
    mcnemar_dict(py, &m)
}

/// Holm-Bonferroni adjusted p-values, in the order given (a float64 array).
#[pyfunction]
pub fn stats_holm<'py>(
    py: Python<'py>,
    p_values: ArrayIn<'py>,
) -> Result<Bound<'py, numpy::PyArrayDyn<f64>>> {
    let p = sample(&p_values, "p_values")?;
    let adj = stats::holm(&p)?;
    array_out(py, &[adj.len()], adj)
}

/// Student t CDF, $P(T \le t)$, with `df` degrees of freedom.
#[pyfunction]
pub fn stats_t_cdf(t: f64, df: f64) -> Result<f64> {
    Ok(stats::student_t_cdf(t, df)?)
}

/// Student t upper tail, $P(T > t)$, with `df` degrees of freedom.
#[pyfunction]
pub fn stats_t_sf(t: f64, df: f64) -> Result<f64> {
    Ok(stats::student_t_sf(t, df)?)
}

/// Student t quantile: the `t` with $P(T \le t) = q$.
#[pyfunction]
pub fn stats_t_quantile(q: f64, df: f64) -> Result<f64> {
    Ok(stats::student_t_quantile(q, df)?)
}

/// Add every `stats_*` function to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(stats_wilson, m)?)?;
    m.add_function(wrap_pyfunction!(stats_mean_interval, m)?)?;
    m.add_function(wrap_pyfunction!(stats_paired_t_test, m)?)?;
    m.add_function(wrap_pyfunction!(stats_binom_test, m)?)?;
    m.add_function(wrap_pyfunction!(stats_mcnemar_exact, m)?)?;
    m.add_function(wrap_pyfunction!(stats_mcnemar_exact_counts, m)?)?;
    m.add_function(wrap_pyfunction!(stats_holm, m)?)?;
    m.add_function(wrap_pyfunction!(stats_t_cdf, m)?)?;
    m.add_function(wrap_pyfunction!(stats_t_sf, m)?)?;
    m.add_function(wrap_pyfunction!(stats_t_quantile, m)?)?;
    m.add("stats_Z95", stats::Z95)?;
    Ok(())
}
