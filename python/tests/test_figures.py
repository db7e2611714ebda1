"""python -m rgfacl.figures: PNGs from a reproduce --all folder, and its errors."""

from __future__ import annotations

from pathlib import Path

import pytest

import rgfacl
from reference import write_path
from rgfacl import figures

pytest.importorskip("matplotlib")


def test_figures_from_a_run_folder(tmp_path: Path) -> None:
    fig = tmp_path / "figure6"
    fig.mkdir()
    write_path(fig / "learned_path_trial00.csv", rgfacl.play(game=1, evader_start=(-10, -10)))
    write_path(fig / "classical_path.csv", rgfacl.play(game=1, evader_start=(-10, -10)))
    table = tmp_path / "table3"
    table.mkdir()
    (table / "curves.csv").write_text(
        "algorithm,trial,episode,captured,capture_time,steps,return,mean_abs_td\n"
        "rgfacl,0,0,false,,3000,-1.0,0.5\nrgfacl,0,1,true,20.5,410,3.0,0.2\n"
        "rgfacl,1,0,true,30.0,600,2.0,0.4\nrgfacl,1,1,true,25.0,500,2.5,0.3\n"
    )
    curves = figures.read_curves(table / "curves.csv")
    assert curves["rgfacl"].shape == (2, 2)
    assert curves["rgfacl"][0, 0] != curves["rgfacl"][0, 0]  # NaN where no capture
    assert figures.main([str(tmp_path)]) == 0
    assert (fig / "figure6.png").stat().st_size > 1000
    assert (table / "learning_curves.png").stat().st_size > 1000


def test_figures_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert figures.main([str(tmp_path / "missing")]) == 2
    assert "is not a folder" in capsys.readouterr().err
    assert figures.main([str(tmp_path)]) == 2
    assert "no figure or table data" in capsys.readouterr().err
    bad = tmp_path / "figure4"
    bad.mkdir()
    (bad / "learned_path_trial00.csv").write_text("a,b\n1,2\n")
    (bad / "classical_path.csv").write_text("a,b\n1,2\n")
    assert figures.main([str(tmp_path)]) == 2
    assert "not a path CSV" in capsys.readouterr().err
