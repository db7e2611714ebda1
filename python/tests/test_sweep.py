"""rgfacl.sweep (local backend): the binary's files byte for byte, resume, bad input, the Ray
backend's install hint, and rgfacl.plot.heatmap."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

import rgfacl
from rgfacl import _core, plot

ROOT = Path(__file__).resolve().parents[2]
GRID = ROOT / "tests" / "fixtures" / "sweep-2x2.toml"
FILES = ("manifest.json", "grid.toml", "rows.json", "rows.csv", "games.csv")


def binary() -> Path:
    """The rgfacl binary (RGFACL_BIN, else target/release, else target/debug), or skip."""
    candidates = [os.environ.get("RGFACL_BIN")] + [
        str(ROOT / "target" / p / "rgfacl") for p in ("release", "debug")
    ]
    for c in candidates:
        if c and Path(c).is_file():
            return Path(c)
    pytest.skip("the rgfacl binary is not built (cargo build --release -p rgfacl-cli)")


def cli_sweep(out: Path, *extra: str) -> None:
    r = subprocess.run([str(binary()), "sweep", "--grid", str(GRID), "--out", str(out), "--quiet",
                        *extra], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr


def same_files(a: Path, b: Path) -> None:
    """The two run folders hold the same files with the same bytes (and no ``.partial/``)."""
    assert sorted(p.name for p in a.iterdir()) == sorted(FILES)
    assert sorted(p.name for p in b.iterdir()) == sorted(FILES)
    for f in FILES:
        assert (a / f).read_bytes() == (b / f).read_bytes(), f


@pytest.fixture(scope="module")
def local(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, list[dict[str, Any]]]:
    out = tmp_path_factory.mktemp("sweep") / "py"
    return out, rgfacl.sweep(GRID, out)


def test_local_backend_writes_the_binarys_bytes(local: tuple[Path, list[dict[str, Any]]],
                                                tmp_path: Path) -> None:
    out, rows = local
    cli_sweep(tmp_path / "cli")
    same_files(out, tmp_path / "cli")
    assert rows == json.loads((tmp_path / "cli" / "rows.json").read_text())


def test_rows_are_a_table(local: tuple[Path, list[dict[str, Any]]]) -> None:
    _, rows = local
    # 4 points x (classical + 2 learners) x (evaluation, validation).
    assert len(rows) == 24
    keys = list(rows[0])
    assert keys[:3] == ["point", "learner.gamma", "game.capture_test"]
    assert all(list(r) == keys for r in rows), "every row has the same columns in the same order"
    assert {(r["learner.gamma"], r["game.capture_test"]) for r in rows} == {
        (0.8, "after_step"), (0.8, "sequential"), (0.9, "after_step"), (0.9, "sequential")}
    for r in rows:
        assert r["capture_rate_lo"] <= r["capture_rate"] <= r["capture_rate_hi"]
        assert sum(r["trial_captures"]) == r["captures"]
    # Text and the file give the same rows; out=None leaves nothing behind.
    again = rgfacl.sweep(GRID.read_text(), None)
    assert again == rows


def test_resume_completes_a_partial_folder(local: tuple[Path, list[dict[str, Any]]],
                                           tmp_path: Path) -> None:
    out, rows = local
    part = tmp_path / "part"
    resolved = rgfacl._sweep.plan(GRID)[0]
    todo = _core.sweep_open(resolved, part)
    assert len(todo) == 4 * 2 * 2 and todo[0] == (0, "rgfacl", 0) and todo[-1] == (3, "qlfis", 1)
    # Five trials finished elsewhere (as an interrupted sweep or a Ray worker leaves them).
    for key in todo[:5]:
        _core.sweep_store(resolved, part, *key, _core.sweep_trials(resolved, [key])[0])
    with pytest.raises(ValueError, match="resume"):
        rgfacl.sweep(GRID, part)
    assert _core.sweep_open(resolved, part, resume=True) == todo[5:]
    assert rgfacl.sweep(GRID, part, resume=True) == rows
    same_files(out, part)
    with pytest.raises(ValueError, match="already complete"):
        rgfacl.sweep(GRID, part, resume=True)
    with pytest.raises(ValueError, match="differs in seed, config"):
        rgfacl.sweep(GRID, part, resume=True, seed=2)
    # force=True clears a folder holding another sweep.
    rows2 = rgfacl.sweep(GRID, part, seed=2, force=True)
    assert rows2 != rows and "seed = 2" in (part / "grid.toml").read_text()
    with pytest.raises(ValueError, match="at most one"):
        rgfacl.sweep(GRID, part, force=True, resume=True)


def test_trials_and_seed_override_the_grid() -> None:
    rows = rgfacl.sweep(GRID, trials=1, seed=3)
    learners = [r for r in rows if r["algorithm"] != "classical"]
    assert all(r["trials"] == 1 and len(r["trial_captures"]) == 1 for r in learners)
    text, n, axes = rgfacl._sweep.plan(GRID, trials=1, seed=3)
    assert n == 4 and axes == ["learner.gamma", "game.capture_test"]
    assert "trials = 1" in text and "seed = 3" in text


@pytest.mark.parametrize("grid,needle", [
    ('[sweep]\ngame = 2\n[grid]\n"learner.gama" = [0.8]\n', "gama"),
    ('[sweep]\ngame = 2\n[grid]\n"learner.gamma" = [0.8, 2.0]\n', "point 1"),
    ('[sweep]\ngame = 9\n', "9"),
    ("/no/such/grid.toml", "/no/such/grid.toml"),
])
def test_bad_grids_are_value_errors(grid: str, needle: str, tmp_path: Path) -> None:
    with pytest.raises(ValueError, match=needle):
        rgfacl.sweep(grid, tmp_path / "o")
    assert not (tmp_path / "o").exists()


def test_bad_arguments(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="backend"):
        rgfacl.sweep(GRID, backend="spark")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="resume"):
        rgfacl.sweep(GRID, resume=True)
    with pytest.raises(ValueError, match="trials"):
        rgfacl.sweep(GRID, trials=0)
    with pytest.raises(ValueError, match="address"):
        rgfacl.sweep(GRID, address="ray://x:10001")
    with pytest.raises(ValueError, match="max_retries"):
        rgfacl.sweep(GRID, backend="ray", max_retries=-1)
    with pytest.raises(ValueError, match="force"):
        rgfacl.sweep(GRID, force=True)
    resolved = rgfacl._sweep.plan(GRID)[0]
    with pytest.raises(ValueError, match="point must be a whole number"):
        _core.sweep_trials(resolved, [(-1, "rgfacl", 0)])
    with pytest.raises(ValueError, match="no trial 0 of rgfacl at point 4"):
        _core.sweep_trials(resolved, [(4, "rgfacl", 0)])
    with pytest.raises(ValueError, match="no trial 2 of qlfis"):
        _core.sweep_trials(resolved, [(0, "qlfis", 2)])
    with pytest.raises(ValueError, match="no trial 0 of facl"):
        _core.sweep_trials(resolved, [(0, "facl", 0)])
    with pytest.raises(ValueError, match="sarsa"):
        _core.sweep_trials(resolved, [(0, "sarsa", 0)])
    with pytest.raises(ValueError, match="no trial 0 of rgfacl at point 4"):
        # A bad key anywhere in a task is refused before any of its trials runs.
        _core.sweep_trials(resolved, [(0, "rgfacl", 0), (4, "rgfacl", 0)])
    assert _core.sweep_trials(resolved, []) == []
    for bad in (0, -2, 1.5, True):
        with pytest.raises(ValueError, match="trials_per_task"):
            rgfacl.sweep(GRID, backend="ray", trials_per_task=bad)
    with pytest.raises(ValueError, match="trials_per_task is for backend='ray'"):
        rgfacl.sweep(GRID, trials_per_task=2)
    with pytest.raises(ValueError, match="no manifest.json"):
        _core.sweep_store(resolved, str(tmp_path), 0, "rgfacl", 0, "{}")
    _core.sweep_open(resolved, tmp_path / "s")
    with pytest.raises(ValueError, match="invalid checkpoint"):
        _core.sweep_store(resolved, tmp_path / "s", 0, "rgfacl", 0, "{}")
    unit = _core.sweep_trials(resolved, [(0, "rgfacl", 0)])[0]
    with pytest.raises(ValueError, match="expected rgfacl trial 1"):
        _core.sweep_store(resolved, tmp_path / "s", 0, "rgfacl", 1, unit)


def test_ray_tasks_cut_the_trials_in_order() -> None:
    tasks = rgfacl._sweep._tasks
    keys = [(p, "rgfacl", t) for p in range(6) for t in range(16)]
    # By default: at least four tasks per CPU, at most eight trials each.
    assert [len(k) for k in tasks(keys, None, 2)] == [8] * 12
    assert [len(k) for k in tasks(keys, None, 4)] == [6] * 16
    assert [len(k) for k in tasks(keys, None, 64)] == [1] * 96
    assert [len(k) for k in tasks(keys[:12], None, 2)] == [1] * 12
    assert [len(k) for k in tasks(keys, 40, 2)] == [40, 40, 16]
    for n in (None, 1, 5):
        assert [k for task in tasks(keys, n, 2) for k in task] == keys


def test_ray_backend_without_ray_says_how_to_install(monkeypatch: pytest.MonkeyPatch,
                                                      tmp_path: Path) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray raises ImportError
    with pytest.raises(ImportError, match=r"pip install 'rgfacl\[ray\]'"):
        rgfacl.sweep(GRID, tmp_path / "o", backend="ray")
    assert not (tmp_path / "o").exists()


def test_heatmap(local: tuple[Path, list[dict[str, Any]]]) -> None:
    _, rows = local
    fig = plot.heatmap(rows, x="learner.gamma", y="game.capture_test", metric="mean_min_distance")
    img = fig.axes[0].images[0].get_array()
    assert img.shape == (2, 2)
    want = {(r["game.capture_test"], r["learner.gamma"]): r["mean_min_distance"] for r in rows
            if r["algorithm"] == "rgfacl" and r["starts"] == "validation"}
    assert img[1, 0] == pytest.approx(want[("sequential", 0.8)])
    assert img[0, 1] == pytest.approx(want[("after_step", 0.9)])
    with pytest.raises(ValueError, match="no column"):
        plot.heatmap(rows, x="learner.alpha", y="game.capture_test")
    with pytest.raises(ValueError, match="several rows"):
        plot.heatmap(rows, x="learner.gamma", y="game.capture_test", starts=None)
    with pytest.raises(ValueError, match="no rows"):
        plot.heatmap(rows, x="learner.gamma", y="game.capture_test", algorithm="facl")
