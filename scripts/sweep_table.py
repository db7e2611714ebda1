#!/usr/bin/env python3
"""Markdown tables of sweep rows (rgfacl sweep's DIR/rows.json), for docs/hyperparameters.md.

    python3 scripts/sweep_table.py DIR [--starts validation] [--algorithm NAME ...]
    python3 scripts/sweep_table.py DIR1 DIR2 ... --by-seed [--starts validation] [--algorithm NAME]

One DIR: one line per row kept (the grid's axes, the method, the capture rate with its 95 %
Wilson interval, the mean capture time). Several DIRs of the same grid run with other seeds
(--by-seed): one line per point and method, one capture-rate column per seed (read from each
DIR/grid.toml), then their range. Standard library only.
"""

from __future__ import annotations

import argparse
import json
import tomllib
from pathlib import Path
from typing import Any

def load(d: Path, starts: str, algorithms: list[str] | None) -> list[dict[str, Any]]:
    rows = json.loads((d / "rows.json").read_text())
    return [r for r in rows if r["starts"] == starts
            and (algorithms is None or r["algorithm"] in algorithms)]


def axes(rows: list[dict[str, Any]]) -> list[str]:
    """The grid's axes: a row's keys between `point` and `algorithm` (the layout rgfacl writes:
    the point, its axes, then the summary's fields)."""
    if not rows:
        return []
    keys = list(rows[0])
    return keys[1:keys.index("algorithm")]


def time_of(r: dict[str, Any]) -> str:
    t = r["mean_capture_time"]
    return "-" if t is None else f"{t:.2f} s"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dirs", nargs="+", type=Path)
    ap.add_argument("--starts", default="validation", choices=["validation", "evaluation"])
    ap.add_argument("--algorithm", action="append")
    ap.add_argument("--by-seed", action="store_true")
    a = ap.parse_args()
    if not a.by_seed:
        if len(a.dirs) != 1:
            ap.error("one DIR, or several with --by-seed")
        rows = load(a.dirs[0], a.starts, a.algorithm)
        ks = axes(rows)
        print("| " + " | ".join(ks + ["method", "capture rate [95 % CI]", "mean capture time"]) + " |")
        print("|" + " --- |" * (len(ks) + 3))
        for r in rows:
            rate = f"{r['capture_rate']:.2f} [{r['capture_rate_lo']:.2f}, {r['capture_rate_hi']:.2f}]"
            print("| " + " | ".join([str(r[k]) for k in ks] + [r["algorithm"], rate, time_of(r)]) + " |")
        return
    runs = []
    for d in a.dirs:
        seed = tomllib.loads((d / "grid.toml").read_text())["sweep"]["seed"]
        runs.append((seed, load(d, a.starts, a.algorithm)))
    ks = axes(runs[0][1])
    seeds = [f"seed {s}" for s, _ in runs]
    print("| " + " | ".join(ks + ["method"] + seeds + ["range"]) + " |")
    print("|" + " --- |" * (len(ks) + 2 + len(seeds)))
    # Rows pair up by point, method and start set, never by position.
    key = lambda r: (r["point"], r["algorithm"], r["starts"])  # noqa: E731
    by_key = [{key(r): r for r in rows} for _, rows in runs]
    for (s, _), keyed in zip(runs, by_key):
        if keyed.keys() != by_key[0].keys():
            ap.error(f"the sweep of seed {s} has other points or methods than the first; "
                     "--by-seed compares runs of one grid")
    for r in runs[0][1]:
        rates = [keyed[key(r)]["capture_rate"] for keyed in by_key]
        cells = [str(r[k]) for k in ks] + [r["algorithm"]] + [f"{x:.2f}" for x in rates]
        print("| " + " | ".join(cells + [f"{min(rates):.2f}-{max(rates):.2f}"]) + " |")


if __name__ == "__main__":
    main()
