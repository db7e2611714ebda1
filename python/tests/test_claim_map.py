"""The map's analysis (scripts/claim_map.py) on a tiny sweep: one line per point and start set,
McNemar counts that add up to the paired trials, Holm-adjusted p-values at least the raw ones."""

from __future__ import annotations

import re
import runpy
import sys
from pathlib import Path

import pytest

import rgfacl

ROOT = Path(__file__).resolve().parents[2]
GRID = """
[sweep]
game = 1
algorithms = ["rgfacl", "qlfis", "facl"]
episodes = 2
steps = 150
trials = 3
validation_starts = 2

[grid]
"learner.gamma" = [0.8, 0.9]
"game.capture_test" = ["after_step", "sequential"]
"""


def test_the_map_script_runs_on_a_tiny_grid(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    pytest.importorskip("matplotlib")
    out = tmp_path / "sweep"
    rgfacl.sweep(GRID, out)
    prefix = tmp_path / "map"
    monkeypatch.setattr(sys, "argv", ["claim_map.py", str(out), str(prefix)])
    runpy.run_path(str(ROOT / "scripts" / "claim_map.py"), run_name="__main__")
    text = (tmp_path / "map.md").read_text()
    lines = [l for l in text.splitlines() if re.match(r"\| 0\.[89] \|", l)]
    assert len(lines) == 2 * 4  # two start sets x four points
    for line in lines:
        cells = [c.strip() for c in line.strip("|").split("|")]
        counts, p, adjusted = cells[5].split(", ")
        only_rg, only_ql = (int(v) for v in counts.split(" / "))
        assert only_rg + only_ql <= 3
        assert 0.0 <= float(p) <= float(adjusted) <= 1.0
        # Verdicts: captures against QLFIS; no ratio without [sweep] optimal_level.
        assert cells[6] in ("better", "worse", "-") and cells[7] == "n/a"
    assert "### Summary" in text and "of 4 points" in text
    # Two axes: one figure (x = the first axis, y = the second).
    assert sorted(p.name for p in tmp_path.glob("map-*.png")) == ["map-all.png"]
