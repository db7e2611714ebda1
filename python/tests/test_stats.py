"""rgfacl.stats (Rust, rgfacl_stats) against scipy: Wilson interval, t interval and
distribution, paired t test, exact binomial and McNemar tests, and Holm against a reference
written out here (scipy has no Holm; its false_discovery_control is Benjamini-Hochberg)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from rgfacl import stats

scipy_stats = pytest.importorskip(
    "scipy.stats", reason="scipy is needed to cross-check rgfacl.stats (pip install scipy)"
)


def holm_reference(p: list[float]) -> np.ndarray:
    """Holm's step-down adjustment, written from its definition."""
    m = len(p)
    order = sorted(range(m), key=lambda i: p[i])
    out = np.empty(m)
    best = 0.0
    for rank, i in enumerate(order):
        best = max(best, min(1.0, (m - rank) * p[i]))
        out[i] = best
    return out


def test_z95_is_the_normal_quantile() -> None:
    assert stats.Z95 == pytest.approx(scipy_stats.norm.ppf(0.975), rel=1e-15)


@pytest.mark.parametrize(("k", "n"), [(0, 1), (1, 1), (0, 20), (3, 20), (10, 20), (20, 20), (37, 200), (999, 1000)])
@pytest.mark.parametrize("level", [0.9, 0.95, 0.99])
def test_wilson_matches_scipy(k: int, n: int, level: float) -> None:
    z = scipy_stats.norm.ppf(1 - (1 - level) / 2)
    ci = stats.wilson(k, n, z)
    ref = scipy_stats.binomtest(k, n).proportion_ci(confidence_level=level, method="wilson")
    assert ci["estimate"] == k / n
    assert ci["lo"] == pytest.approx(ref.low, rel=1e-12, abs=1e-15)
    assert ci["hi"] == pytest.approx(ref.high, rel=1e-12, abs=1e-15)
    # And against the formula with scipy's normal quantile.
    p, c = k / n, z * z / n
    centre = (p + c / 2) / (1 + c)
    half = z / (1 + c) * np.sqrt(p * (1 - p) / n + c / (4 * n))
    assert ci["lo"] == pytest.approx(max(0.0, centre - half), abs=1e-14)
    assert ci["hi"] == pytest.approx(min(1.0, centre + half), abs=1e-14)
    if level == 0.95:
        assert stats.wilson(k, n) == ci


@pytest.mark.parametrize("df", [0.5, 1.0, 2.0, 3.7, 10.0, 29.0, 250.0, 1e4])
def test_t_distribution_matches_scipy(df: float) -> None:
    for t in [-40.0, -5.0, -1.5, -0.2, 0.0, 0.3, 1.96, 4.0, 12.0, 300.0]:
        assert stats.t_cdf(t, df) == pytest.approx(scipy_stats.t.cdf(t, df), rel=1e-11, abs=1e-300)
        assert stats.t_sf(t, df) == pytest.approx(scipy_stats.t.sf(t, df), rel=1e-11, abs=1e-300)
    for q in [1e-8, 0.001, 0.025, 0.3, 0.5, 0.8, 0.975, 0.995, 1 - 1e-6]:
        assert stats.t_quantile(q, df) == pytest.approx(scipy_stats.t.ppf(q, df), rel=1e-9, abs=1e-12)


@pytest.mark.parametrize("df", [1e5, 1e6, 1e7])
def test_t_distribution_large_df(df: float) -> None:
    # The documented accuracy for large df: relative error about 1e-17 * df.
    for q in [0.005, 0.025, 0.5, 0.9]:
        assert stats.t_quantile(q, df) == pytest.approx(scipy_stats.t.ppf(q, df), rel=1e-12 + 1e-16 * df, abs=1e-12)


@pytest.mark.parametrize("n", [2, 3, 10, 57])
@pytest.mark.parametrize("level", [0.9, 0.95, 0.99])
def test_mean_interval_matches_scipy(n: int, level: float) -> None:
    x = np.random.default_rng(n).normal(11.0, 0.8, n)
    m = stats.mean_interval(x, level)
    lo, hi = scipy_stats.t.interval(level, n - 1, loc=x.mean(), scale=scipy_stats.sem(x))
    assert m["n"] == n
    assert m["mean"] == pytest.approx(x.mean(), rel=1e-14)
    assert m["sd"] == pytest.approx(x.std(ddof=1), rel=1e-12)
    assert m["lo"] == pytest.approx(lo, rel=1e-11)
    assert m["hi"] == pytest.approx(hi, rel=1e-11)


@pytest.mark.parametrize("seed", range(5))
def test_paired_t_matches_scipy(seed: int) -> None:
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 60))
    a = rng.normal(10.7, 1.0, n)
    b = a + rng.normal(0.3 * (seed - 2), 0.5, n)
    r = stats.paired_t_test(a, b)
    ref = scipy_stats.ttest_rel(a, b)
    assert r["n"] == n and r["df"] == n - 1
    assert r["t"] == pytest.approx(ref.statistic, rel=1e-11)
    assert r["p_value"] == pytest.approx(ref.pvalue, rel=1e-9, abs=1e-300)


def test_binom_test_matches_scipy() -> None:
    for n in [1, 2, 7, 20, 101, 1000]:
        for p in [0.05, 0.2, 0.5, 0.77]:
            ks = sorted({0, 1, n // 3, n // 2, int(p * n), n - 1, n})
            for k in (k for k in ks if 0 <= k <= n):
                ref = scipy_stats.binomtest(k, n, p).pvalue
                assert stats.binom_test(k, n, p) == pytest.approx(ref, rel=1e-9, abs=1e-300), (k, n, p)


def test_mcnemar_is_binomtest_on_discordant_pairs() -> None:
    for b, c in itertools.product([0, 1, 2, 5, 9, 30], repeat=2):
        r = stats.mcnemar_exact_counts(b, c)
        ref = 1.0 if b + c == 0 else scipy_stats.binomtest(b, b + c, 0.5).pvalue
        assert r["p_value"] == pytest.approx(ref, rel=1e-10), (b, c)
        assert (r["first_only"], r["second_only"]) == (b, c)
    rng = np.random.default_rng(0)
    first = rng.random(40) < 0.8
    second = rng.random(40) < 0.5
    r = stats.mcnemar_exact(first, second)
    b, c = int(np.sum(first & ~second)), int(np.sum(~first & second))
    assert (r["first_only"], r["second_only"]) == (b, c)
    assert r["both"] == int(np.sum(first & second)) and r["neither"] == int(np.sum(~first & ~second))
    assert r["p_value"] == pytest.approx(scipy_stats.binomtest(b, b + c, 0.5).pvalue, rel=1e-10)
    assert stats.mcnemar_exact(list(first), [int(v) for v in second]) == r


def test_holm_matches_the_reference() -> None:
    rng = np.random.default_rng(1)
    for m in [1, 2, 5, 13]:
        p = list(rng.uniform(0, 0.2, m) ** 2)
        np.testing.assert_allclose(stats.holm(p), holm_reference(p), rtol=1e-15)
    p = [0.01, 0.04, 0.03, 0.005]
    np.testing.assert_allclose(stats.holm(p), [0.03, 0.06, 0.06, 0.02], rtol=1e-14)
    assert stats.holm([]).shape == (0,)
    # Holm is not BH: scipy's false_discovery_control gives smaller values here.
    bh = scipy_stats.false_discovery_control(p)
    assert np.all(stats.holm(p) >= bh) and np.any(stats.holm(p) > bh)


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: stats.wilson(-1, 10), "successes"),
        (lambda: stats.wilson(11, 10), "successes"),
        (lambda: stats.wilson(1, 0), "trials"),
        (lambda: stats.wilson(1, 10, -1.0), "z"),
        (lambda: stats.mean_interval([1.0]), "sample"),
        (lambda: stats.mean_interval([1.0, np.nan]), r"sample\[1\]"),
        (lambda: stats.mean_interval([[1.0, 2.0]]), "sample"),
        (lambda: stats.mean_interval([1.0, 2.0], 1.5), "confidence"),
        (lambda: stats.paired_t_test([1.0, 2.0], [1.0]), "paired"),
        (lambda: stats.paired_t_test([1.0, 2.0], [0.0, 1.0]), "zero variance"),
        (lambda: stats.binom_test(3, 10, 0.0), "p ="),
        (lambda: stats.mcnemar_exact([True, False], [0.5, 1.0]), r"second\[0\]"),
        (lambda: stats.mcnemar_exact_counts(-2, 3), "first_only"),
        (lambda: stats.holm([0.1, 1.2]), "p_values"),
        (lambda: stats.holm([np.nan]), "p_values"),
        (lambda: stats.t_quantile(1.0, 3.0), "q"),
        (lambda: stats.t_cdf(1.0, 0.0), "df"),
        (lambda: stats.t_sf(1.0, 1e8), "df"),
    ],
)
def test_bad_input_is_a_value_error_naming_it(call, name: str) -> None:
    with pytest.raises(ValueError, match=name):
        call()
