"""rgfacl.plot draws what it says (headless Agg) and explains a missing matplotlib."""

from __future__ import annotations

import sys

import numpy as np
import pytest

import rgfacl
import rgfacl.plot

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")


def test_paths_learned_with_stars_classical_dotted(tmp_path) -> None:
    learned = rgfacl.play(2, evader_start=(-9.0, 7.0), steps=400)
    classical = rgfacl.play(2, evader_start=(-9.0, 7.0), steps=400)
    fig = rgfacl.plot.paths(learned=learned, classical=[classical["path"]], title="game 2")
    ax = fig.axes[0]
    styles = [(line.get_linestyle(), line.get_marker()) for line in ax.get_lines()]
    assert ("-", "*") in styles and (":", "None") in styles
    assert ax.get_title() == "game 2"
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels == ["pursuer (classical)", "evader (classical)", "pursuer (learned)", "evader (learned)"]
    fig.savefig(tmp_path / "paths.png")
    with pytest.raises(ValueError, match="nothing to draw"):
        rgfacl.plot.paths()
    with pytest.raises(ValueError, match="missing"):
        rgfacl.plot.paths(learned={"x_p": [0.0]})


def test_learning_curves_median_and_interquartile_band() -> None:
    rng = np.random.default_rng(0)
    a = rng.uniform(10, 20, (20, 50))
    a[:, 0] = np.nan  # no capture in any trial
    a[:5, 1] = np.nan
    fig = rgfacl.plot.learning_curves({"RGFACL": a, "QLFIS": a + 3})
    ax = fig.axes[0]
    lines = ax.get_lines()
    assert len(lines) == 2
    y = lines[0].get_ydata()
    assert np.isnan(y[0]) and y[1] == np.nanmedian(a[:, 1]) and y[7] == np.median(a[:, 7])
    assert len(ax.collections) == 2
    rgfacl.plot.learning_curves(a[0])
    with pytest.raises(ValueError, match="trials, episodes"):
        rgfacl.plot.learning_curves(np.zeros((2, 3, 4)))


def test_membership_functions_before_and_after() -> None:
    before = rgfacl.Fis.grid([(-np.pi / 2, np.pi / 2), (-1.0, 1.0)], 3)
    after = rgfacl.Fis(before.means * 1.2, before.sigmas * 0.8, before.consequents)
    fig = rgfacl.plot.membership_functions(before, after)
    assert len(fig.axes) == 4
    assert [ax.get_title() for ax in fig.axes[:2]] == ["before", "after"]
    assert all(len(ax.get_lines()) == 3 for ax in fig.axes)
    peak = fig.axes[0].get_lines()[1]
    assert max(peak.get_ydata()) == pytest.approx(1.0, abs=1e-3)
    assert len(rgfacl.plot.membership_functions(before).axes) == 2
    with pytest.raises(ValueError, match="same shape"):
        rgfacl.plot.membership_functions(before, rgfacl.Fis.grid([(-1.0, 1.0)], 2))


def test_missing_matplotlib_gives_a_clear_import_error(monkeypatch) -> None:
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    monkeypatch.setitem(sys.modules, "matplotlib.pyplot", None)
    with pytest.raises(ImportError, match=r"pip install 'rgfacl\[plot\]'"):
        rgfacl.plot.learning_curves([[1.0, 2.0]])
