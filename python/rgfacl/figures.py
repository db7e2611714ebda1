"""Draw the reproduction's figures from the folder ``rgfacl reproduce --all --out DIR`` wrote.

    python -m rgfacl.figures runs/paper

writes ``figureN/figureN.png`` (the paths of Figs. 4-9: learned starred, classical dotted) and
``tableN/learning_curves.png`` (capture time per episode, median and interquartile range over the
trials, one curve per learner) next to the CSV files they are drawn from. Needs matplotlib
(``pip install .[plot]``).
"""

from __future__ import annotations

import argparse
import csv
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

from rgfacl import plot

_PATH_COLUMNS = ("t", "x_p", "y_p", "theta_p", "x_e", "y_e", "theta_e", "d")


def read_path(csv_path: Path) -> dict[str, np.ndarray]:
    """A trajectory CSV (columns t, x_p, y_p, theta_p, x_e, y_e, theta_e, d) as arrays."""
    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    missing = [c for c in _PATH_COLUMNS if rows and c not in rows[0]]
    if not rows or missing:
        raise ValueError(f"{csv_path}: not a path CSV (missing columns {missing or list(_PATH_COLUMNS)})")
    return {c: np.array([float(r[c]) for r in rows]) for c in _PATH_COLUMNS}


def read_curves(csv_path: Path, column: str = "capture_time") -> dict[str, np.ndarray]:
    """``curves.csv`` as {algorithm: array (trials, episodes)} of ``column`` (NaN where empty)."""
    values: dict[str, dict[int, dict[int, float]]] = defaultdict(lambda: defaultdict(dict))
    with open(csv_path, newline="") as f:
        for r in csv.DictReader(f):
            v = r[column]
            values[r["algorithm"]][int(r["trial"])][int(r["episode"])] = float(v) if v else np.nan
    out = {}
    for algo, trials in values.items():
        n_ep = 1 + max(max(t) for t in trials.values())
        a = np.full((len(trials), n_ep), np.nan)
        for i, t in enumerate(sorted(trials)):
            for e, v in trials[t].items():
                a[i, e] = v
        out[algo] = a
    return out


def draw(run_dir: Path) -> list[Path]:
    """Draw every figure the run folder has data for; return the files written."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    for fig_dir in sorted(run_dir.glob("figure*")):
        learned = sorted(fig_dir.glob("learned_path_trial*.csv"))
        classical = fig_dir / "classical_path.csv"
        if not learned or not classical.exists():
            continue
        fig = plot.paths(
            [read_path(p) for p in learned],
            read_path(classical),
            title=f"{fig_dir.name}: learned (starred) vs classical (dotted)",
        )
        out = fig_dir / f"{fig_dir.name}.png"
        fig.savefig(out, dpi=120, bbox_inches="tight")
        plt.close(fig)
        written.append(out)
    for table_dir in sorted(run_dir.glob("table*")):
        curves = table_dir / "curves.csv"
        if not curves.exists():
            continue
        fig = plot.learning_curves(read_curves(curves), title=f"{table_dir.name}: training capture time")
        out = table_dir / "learning_curves.png"
        fig.savefig(out, dpi=120, bbox_inches="tight")
        plt.close(fig)
        written.append(out)
    return written


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m rgfacl.figures", description=__doc__.split("\n\n")[0])
    parser.add_argument("run_dir", type=Path, help="folder written by `rgfacl reproduce --all --out DIR`")
    args = parser.parse_args(argv)
    if not args.run_dir.is_dir():
        print(f"error: {args.run_dir} is not a folder", file=sys.stderr)
        return 2
    try:
        written = draw(args.run_dir)
    except (ValueError, OSError, KeyError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except ImportError as e:
        print(f"error: {e} (pip install .[plot])", file=sys.stderr)
        return 2
    if not written:
        print(f"error: no figure or table data under {args.run_dir}", file=sys.stderr)
        return 2
    for p in written:
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
