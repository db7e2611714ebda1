"""rgfacl.baird: Baird's counterexample through the learners' critic, both updates, as numpy
arrays; checked against the update equations written out here in numpy."""

from __future__ import annotations

import numpy as np
import pytest

import rgfacl

W0 = np.array([1, 1, 1, 1, 1, 1, 10, 1], dtype=np.float64)


def features() -> np.ndarray:
    x = np.zeros((7, 8))
    for i in range(6):
        x[i, i], x[i, 7] = 2.0, 1.0
    x[6, 6], x[6, 7] = 1.0, 2.0
    return x


def sweep_numpy(w: np.ndarray, alpha: float, gamma: float, residual: bool) -> np.ndarray:
    """One expected sweep: every state towards its (only) transition, to the lower state."""
    x = features()
    v = x @ w
    delta = gamma * v[6] - v  # zero rewards
    direction = x - gamma * x[6] if residual else x
    return w + alpha / 7 * (delta[:, None] * direction).sum(axis=0)


def test_default_run_shapes_and_divergence() -> None:
    r = rgfacl.baird()
    assert r["settings"]["sweeps"] == 1000 and r["settings"]["alpha"] == 0.01
    np.testing.assert_array_equal(r["settings"]["initial_weights"], W0)
    for kind in ("direct", "residual"):
        t = r[kind]
        np.testing.assert_array_equal(t["sweep"], np.arange(1001))
        assert t["weight_norm"].shape == t["value_rms"].shape == t["bellman_rms"].shape == (1001,)
        assert t["weights"].shape == (1001, 8)
        np.testing.assert_array_equal(t["weights"][0], W0)
        np.testing.assert_allclose(t["weight_norm"], np.linalg.norm(t["weights"], axis=1), rtol=1e-12)
        v = t["weights"] @ features().T
        np.testing.assert_allclose(t["value_rms"], np.sqrt((v**2).mean(axis=1)), rtol=1e-12)
        assert t["overflowed_at"] is None
    d, res = r["direct"], r["residual"]
    assert d["weight_norm"][-1] > 30 * d["weight_norm"][0]
    assert np.all(np.diff(d["weight_norm"][100:]) > 0)
    assert res["weight_norm"].max() <= res["weight_norm"][0]
    assert res["bellman_rms"][-1] < 0.01 * res["bellman_rms"][0]
    lines = r["text"].splitlines()
    assert len(lines) == 1 + 1 + 1001 + 2
    assert lines[-2].startswith("# direct: after 1000 sweeps")


@pytest.mark.parametrize("residual", [False, True])
def test_sweeps_follow_the_equations(residual: bool) -> None:
    rng = np.random.default_rng(3)
    w0 = rng.normal(size=8)
    alpha, gamma = 0.2, 0.95
    r = rgfacl.baird(sweeps=20, alpha=alpha, gamma=gamma, initial_weights=w0)
    t = r["residual" if residual else "direct"]
    w = w0.copy()
    for k in range(1, 21):
        w = sweep_numpy(w, alpha, gamma, residual)
        np.testing.assert_allclose(t["weights"][k], w, rtol=1e-12, atol=1e-12)


def test_residual_converges_direct_overflows_at_a_large_step() -> None:
    r = rgfacl.baird(sweeps=500_000, alpha=0.8, record_every=1000)
    res, d = r["residual"], r["direct"]
    assert res["sweep"][-1] == 500_000 and len(res["sweep"]) == 501
    assert res["overflowed_at"] is None
    assert res["value_rms"][-1] < 1e-3 < res["value_rms"][0]
    assert res["weight_norm"].max() < 2 * res["weight_norm"][0]
    assert d["overflowed_at"] is not None and d["overflowed_at"] < 5000
    assert d["sweep"][-1] == d["overflowed_at"] - 1
    assert np.all(np.isfinite(d["weight_norm"])) and d["weight_norm"][-1] > 1e100


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"sweeps": 0}, "sweeps"),
        ({"sweeps": -3}, "sweeps"),
        ({"sweeps": 2_000_000}, "sweeps"),
        ({"sweeps": 2**70}, "sweeps"),
        ({"record_every": 0}, "record_every"),
        ({"alpha": 0.0}, "alpha"),
        ({"alpha": float("nan")}, "alpha"),
        ({"gamma": 1.0}, "gamma"),
        ({"initial_weights": [1.0] * 7}, "initial_weights"),
        ({"initial_weights": np.ones((2, 4))}, "initial_weights"),
        ({"initial_weights": [1, 1, 1, float("inf"), 1, 1, 1, 1]}, "initial_weights"),
    ],
)
def test_bad_arguments_are_value_errors(kwargs: dict, name: str) -> None:
    with pytest.raises(ValueError, match=name):
        rgfacl.baird(**kwargs)


def test_plot_baird(tmp_path) -> None:
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import rgfacl.plot

    r = rgfacl.baird(sweeps=4000, alpha=0.8, record_every=10)
    fig = rgfacl.plot.baird(r, logx=True, title="Baird")
    ax = fig.axes[0]
    assert ax.get_yscale() == "log" and ax.get_xscale() == "log"
    styles = [(line.get_linestyle(), line.get_marker()) for line in ax.get_lines()]
    assert styles.count(("-", "None")) == 2 and styles.count(("--", "None")) == 2
    assert styles.count(("None", "x")) == 2  # the direct run overflowed: both of its lines end in a cross
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "residual: rms value error" in labels and "direct: |w|" in labels
    fig.savefig(tmp_path / "baird.png")
    with pytest.raises(ValueError, match="missing"):
        rgfacl.plot.baird({"direct": r["direct"]})
