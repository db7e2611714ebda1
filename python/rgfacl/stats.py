"""Statistics for comparing learners over trials, computed in Rust (the
``rgfacl-stats`` crate).

- :func:`wilson` -- Wilson score interval for a capture rate (``successes`` of ``trials``).
- :func:`mean_interval` -- Student-t confidence interval for a mean (e.g. capture time).
- :func:`paired_t_test` -- two-sided paired t test (two learners' capture times, trial by trial).
- :func:`binom_test` -- exact two-sided binomial test.
- :func:`mcnemar_exact`, :func:`mcnemar_exact_counts` -- exact McNemar test on paired binary
  outcomes (two learners captured or not on the same trials): a two-sided binomial test with
  p = 1/2 on the discordant pairs.
- :func:`holm` -- Holm-Bonferroni adjusted p-values, in the order given.
- :func:`t_cdf`, :func:`t_sf`, :func:`t_quantile` -- the Student t distribution (any real
  ``df`` in (0, 1e7]).

Every function raises ``ValueError`` naming the argument on bad input (a count below zero, more
successes than trials, a NaN in a sample, a p-value outside [0, 1], ...). Intervals and tests
are dicts of floats; see each function for the keys.
"""

from __future__ import annotations

from rgfacl import _core

__all__ = [
    "Z95",
    "binom_test",
    "holm",
    "mcnemar_exact",
    "mcnemar_exact_counts",
    "mean_interval",
    "paired_t_test",
    "t_cdf",
    "t_quantile",
    "t_sf",
    "wilson",
]

Z95: float = _core.stats_Z95
"""The standard normal 97.5 % quantile: ``z`` of a two-sided 95 % interval."""

#: ``wilson(successes, trials, z=Z95)`` -> ``{"estimate", "lo", "hi"}``.
wilson = _core.stats_wilson
#: ``mean_interval(sample, confidence=0.95)`` -> ``{"n", "mean", "sd", "t", "lo", "hi"}``.
mean_interval = _core.stats_mean_interval
#: ``paired_t_test(first, second)`` -> ``{"n", "mean_diff", "sd_diff", "t", "df", "p_value"}``.
paired_t_test = _core.stats_paired_t_test
#: ``binom_test(successes, trials, p=0.5)`` -> the two-sided p-value.
binom_test = _core.stats_binom_test
#: ``mcnemar_exact(first, second)`` (boolean arrays, paired by trial) ->
#: ``{"first_only", "second_only", "both", "neither", "p_value"}``.
mcnemar_exact = _core.stats_mcnemar_exact
#: ``mcnemar_exact_counts(first_only, second_only)`` -> as :func:`mcnemar_exact`.
mcnemar_exact_counts = _core.stats_mcnemar_exact_counts
#: ``holm(p_values)`` -> adjusted p-values (float64 array, input order).
holm = _core.stats_holm
#: ``t_cdf(t, df)`` -> P(T <= t).
t_cdf = _core.stats_t_cdf
#: ``t_sf(t, df)`` -> P(T > t).
t_sf = _core.stats_t_sf
#: ``t_quantile(q, df)`` -> the t with P(T <= t) = q.
t_quantile = _core.stats_t_quantile
