"""Draw the figures of any run folder: of ``rgfacl train``, ``reproduce --table N``,
``--figure N`` or ``--all``.

    python -m rgfacl.figures runs/paper

writes ``<figure>.png`` (the paths of Figs. 4-9: learned starred, classical dotted) where a folder
holds paths, and ``learning_curves.png`` (capture time per episode, median and interquartile range
over the trials, one curve per learner) where it holds ``curves.csv``, next to the CSV files they
are drawn from, and prints one line per file saying what it shows. Needs matplotlib
(``pip install .[plot]``).

    python -m rgfacl.figures runs/paper --animate [--every N] [--fps F] [--format gif|mp4]

also writes ``<name>.gif`` (or ``.mp4``) next to every path CSV of the folder (the learned and
classical paths, and any ``rgfacl play/eval --path`` CSV put there): the game played out by
:func:`rgfacl.plot.animate`, every ``N``-th step a frame.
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


def _unit_dirs(run_dir: Path) -> list[Path]:
    """The folder itself (a ``train``, ``--table`` or ``--figure`` run) and its ``table*`` and
    ``figure*`` subfolders (``reproduce --all``)."""
    subs = [d for d in sorted(run_dir.iterdir()) if d.is_dir() and d.name.startswith(("table", "figure"))]
    return [run_dir, *subs]


def draw_described(run_dir: Path) -> list[tuple[Path, str]]:
    """Draw every figure the run folder has data for, whatever run wrote it (``train``,
    ``reproduce --table``, ``--figure`` or ``--all``); return ``(file, what it shows)`` pairs."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written: list[tuple[Path, str]] = []
    for d in _unit_dirs(run_dir):
        name = d.resolve().name
        learned = sorted(d.glob("learned_path_trial*.csv"))
        classical = d / "classical_path.csv"
        if learned and classical.exists():
            fig = plot.paths(
                [read_path(p) for p in learned],
                read_path(classical),
                title=f"{name}: learned (starred) vs classical (dotted)",
            )
            out = d / f"{name}.png"
            fig.savefig(out, dpi=120, bbox_inches="tight")
            plt.close(fig)
            written.append((out, f"paths: {len(learned)} learned (one per trial) and the classical one"))
        curves = d / "curves.csv"
        if curves.exists():
            grids = read_curves(curves)
            if not grids:
                continue
            fig = plot.learning_curves(grids, title=f"{name}: training capture time")
            out = d / "learning_curves.png"
            fig.savefig(out, dpi=120, bbox_inches="tight")
            plt.close(fig)
            trials = {a: g.shape[0] for a, g in grids.items()}
            written.append(
                (out, "learning curves (capture time per episode) of "
                 + ", ".join(f"{a} ({n} trials)" for a, n in trials.items()))
            )
    return written


def path_csvs(run_dir: Path) -> list[Path]:
    """Every CSV file of the run folder (and its ``table*`` / ``figure*`` subfolders) whose
    header holds the path columns t, x_p, y_p, theta_p, x_e, y_e, theta_e, d."""
    found = []
    for d in _unit_dirs(run_dir):
        for p in sorted(d.glob("*.csv")):
            with open(p, newline="") as f:
                header = next(csv.reader(f), [])
            if all(c in header for c in _PATH_COLUMNS):
                found.append(p)
    return found


def animate_described(
    run_dir: Path, every: int = 1, fps: float | None = None, fmt: str = "gif"
) -> list[tuple[Path, str]]:
    """Animate every path CSV of the run folder (:func:`path_csvs`) with
    :func:`rgfacl.plot.animate` into ``<csv name>.<fmt>`` beside it; return ``(file, what it
    shows)`` pairs."""
    if fmt not in ("gif", "mp4"):
        raise ValueError(f"the format must be gif or mp4, got {fmt!r}")
    written: list[tuple[Path, str]] = []
    for p in path_csvs(run_dir):
        path = read_path(p)
        out = p.with_suffix(f".{fmt}")
        title = f"{p.parent.resolve().name}: {p.stem}"
        plot.animate(path, out, every=every, fps=fps, title=title)
        n = len(plot.animation_frames(len(path["t"]), every))
        written.append((out, f"animation of {p.name}: {n} frames, {path['t'][-1]:.2f} s of play"))
    return written


def draw(run_dir: Path) -> list[Path]:
    """Draw every figure the run folder has data for; return the files written."""
    return [p for p, _ in draw_described(run_dir)]


def _status(run_dir: Path) -> str | None:
    import json

    try:
        return str(json.loads((run_dir / "manifest.json").read_text())["status"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


def main(argv: list[str] | None = None) -> int:
    """The command line, ``python -m rgfacl.figures DIR [--animate ...]``: 0 when it drew
    something, 2 (after one ``error: ...`` line) on bad input."""
    parser = argparse.ArgumentParser(prog="python -m rgfacl.figures", description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "run_dir", type=Path, help="a run folder: of `rgfacl train`, `reproduce --table N`, `--figure N` or `--all`"
    )
    parser.add_argument(
        "--animate", action="store_true",
        help="also write an animation next to every path CSV (rgfacl.plot.animate)",
    )
    parser.add_argument("--every", metavar="N", help="with --animate: a frame every N steps (default 1)")
    parser.add_argument("--fps", metavar="F", help="with --animate: frames per second (default real time)")
    parser.add_argument("--format", metavar="gif|mp4", help="with --animate: gif (default) or mp4 (needs ffmpeg)")
    args = parser.parse_args(argv)
    if not args.run_dir.is_dir():
        print(f"error: {args.run_dir} is not a folder", file=sys.stderr)
        return 2
    given = [f"--{k}" for k in ("every", "fps", "format") if getattr(args, k) is not None]
    if given and not args.animate:
        print(f"error: {', '.join(given)} only go with --animate", file=sys.stderr)
        return 2
    try:
        every = 1 if args.every is None else int(args.every)
        if every < 1:
            raise ValueError
    except ValueError:
        print(f"error: --every must be a whole number >= 1, got {args.every!r}", file=sys.stderr)
        return 2
    try:
        fps = None if args.fps is None else float(args.fps)
        if fps is not None and not (np.isfinite(fps) and fps > 0):
            raise ValueError
    except ValueError:
        print(f"error: --fps must be a number > 0, got {args.fps!r}", file=sys.stderr)
        return 2
    fmt = "gif" if args.format is None else args.format
    if fmt not in ("gif", "mp4"):
        print(f"error: --format must be gif or mp4, got {fmt!r}", file=sys.stderr)
        return 2
    if _status(args.run_dir) == "running":
        print(f"note: {args.run_dir} is an unfinished run (manifest.json says running); drawing what it holds",
              file=sys.stderr)
    try:
        written = draw_described(args.run_dir)
        if args.animate:
            written += animate_described(args.run_dir, every=every, fps=fps, fmt=fmt)
    except (ValueError, OSError, KeyError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except ImportError as e:
        print(f"error: {e} (pip install .[plot])", file=sys.stderr)
        return 2
    if not written:
        what = "figure, table or path data" if args.animate else "figure or table data"
        print(f"error: no {what} under {args.run_dir}", file=sys.stderr)
        return 2
    for p, what in written:
        print(f"drew {p}: {what}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
