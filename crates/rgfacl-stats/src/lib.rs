//! General statistics for comparing learners over trials: confidence intervals for a proportion
//! and a mean, exact and paired tests for two learners run on the same trials, and the
//! Holm–Bonferroni correction for testing several comparisons at once. Nothing here knows of the
//! pursuit–evasion game or of fuzzy learners: these are pure functions on plain numbers (counts,
//! samples, p-values), and every bad input is a [`StatsError`]. The claim study in `pe-sim` and
//! the Python package (`rgfacl.stats`) use them.
//!
//! | module | function | what | method from |
//! | --- | --- | --- | --- |
//! | [`intervals`] | [`wilson`] | Wilson score interval for a binomial proportion | Wilson (1927) |
//! | [`intervals`] | [`mean_interval`] | Student-t confidence interval for a mean | Student (1908) |
//! | [`paired`] | [`paired_t_test`] | two-sided paired t test (e.g. two learners' capture times per trial) | Student (1908) |
//! | [`paired`] | [`mcnemar_exact`], [`mcnemar_exact_counts`] | exact McNemar test on paired binary outcomes | McNemar (1947), exact binomial form |
//! | [`binomial`] | [`binom_test`] | exact two-sided binomial test | the likelihood ordering and tolerance of scipy's `binomtest` |
//! | [`multiple`] | [`holm`] | Holm–Bonferroni adjusted p-values | Holm (1979) |
//! | [`student_t`] | [`student_t_cdf`], [`student_t_sf`], [`student_t_quantile`] | the Student t distribution | via $I_x(a, b)$; quantile by bisection |
//! | [`special`] | [`reg_inc_beta`], [`ln_gamma`] | the special functions underneath | Lanczos (1964); continued fraction by modified Lentz (Lentz 1976; Thompson & Barnett 1986) |
//!
//! Each module's documentation gives its formulas.
//!
//! **References.**
//! S. Holm (1979), A simple sequentially rejective multiple test procedure, *Scand. J. Statist.*
//! 6, 65–70.
//! C. Lanczos (1964), A precision approximation of the gamma function, *SIAM J. Numer. Anal. B*
//! 1, 86–96.
//! W. J. Lentz (1976), Generating Bessel functions in Mie scattering calculations using continued
//! fractions, *Appl. Opt.* 15, 668–671; I. J. Thompson & A. R. Barnett (1986), Coulomb and Bessel
//! functions of complex arguments and order, *J. Comput. Phys.* 64, 490–509 (the modified form).
//! Q. McNemar (1947), Note on the sampling error of the difference between correlated proportions
//! or percentages, *Psychometrika* 12, 153–157.
//! Student (1908), The probable error of a mean, *Biometrika* 6, 1–25.
//! E. B. Wilson (1927), Probable inference, the law of succession, and statistical inference,
//! *J. Amer. Statist. Assoc.* 22, 209–212.
//!
//! **Dependencies.** `fuzzy-core` only for [`rgfacl_math`] (`ln`, `ln_1p`, `exp`, `sin`):
//! the project's own platform-independent maths, so a p-value's bytes do not depend on the
//! platform's libm. The arrow points from this crate to the lowest crate of the workspace;
//! `pe-sim` (the sweep's intervals, the report's capture-rate intervals) and the Python bindings depend on this one.
//!
//! ```
//! use rgfacl_stats::{holm, mcnemar_exact_counts, wilson, Z95};
//! let ci = wilson(18, 20, Z95).unwrap();
//! assert!(ci.lo < 0.9 && 0.9 < ci.hi && ci.hi < 1.0);
//! let p = mcnemar_exact_counts(9, 1).unwrap().p_value; // 2 * 11 / 1024
//! assert!((p - 0.021484375).abs() < 1e-12);
//! assert_eq!(holm(&[0.01, 0.04]).unwrap(), vec![0.02, 0.04]);
//! ```

#![warn(missing_docs)]

pub mod binomial;
pub mod error;
pub mod intervals;
pub mod multiple;
pub mod paired;
mod sample;
pub mod special;
pub mod student_t;

pub use binomial::{binom_test, MAX_TRIALS};
pub use error::StatsError;
pub use intervals::{mean_interval, wilson, Interval, MeanInterval, Z95};
pub use multiple::holm;
pub use paired::{mcnemar_exact, mcnemar_exact_counts, paired_t_test, McNemar, PairedT};
pub use special::{ln_gamma, reg_inc_beta};
pub use student_t::{student_t_cdf, student_t_quantile, student_t_sf, MAX_DF};

/// `a` within a relative `rel` of `b`: the tests' comparison.
#[cfg(test)]
fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}
