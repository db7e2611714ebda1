"""The learner defaults' selection rule (docs/hyperparameters.md), applied to sweep folders:

    python3 scripts/choose_defaults.py SWEEP_DIR [SWEEP_DIR ...] [--algorithm rgfacl]
        [--where KEY=VALUE ...] [--top N] [--by rate]

Reads each `SWEEP_DIR/rows.json` (written by `rgfacl sweep`) and ranks the points by the chosen
learner's rows on the **validation** starts only (the evaluation starts are never read).

The score (the default, `--by ratio`) is the mean ratio of the noise-free trained pursuer's
capture time to the optimal pursuer's time from the same start (`ratio_to_optimal`, from a sweep
run with `[sweep] optimal_level`; a game not captured counts at the episode cap, so the ratio
folds the capture rate in), averaged over the folders given (e.g. the same grid at 200 and at
1000 episodes, or at several seeds): lower is better. Points are matched across folders by
their grid values; a point missing from a folder is left out. `--by rate` ranks as the earlier
rule did: the highest capture rate first, then the shortest mean capture time (first folder).

`--where game.capture_test=after_step` keeps the points of one setting. Prints a markdown table
of the best N points: the varying axes, then per folder the ratio, the capture rate and the mean
capture time, with the other learners' validation ratios at the same points for reference.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any


def short(v: Any) -> str:
    if isinstance(v, dict) and "kind" in v:
        if v["kind"] == "exponential":
            hold = f", held {v['hold']} ep." if v.get("hold") else ""
            return f"{v['start']} x {v['decay']}^e >= {v['min']}{hold}"
        return f"{v['kind']} {v.get('value', v.get('start'))}"
    return json.dumps(v) if isinstance(v, (dict, list)) else str(v)


def load(path: Path) -> list[dict[str, Any]]:
    rows = json.loads((path / "rows.json").read_text())
    if not isinstance(rows, list) or not rows:
        raise ValueError("no rows")
    return rows


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("sweeps", type=Path, nargs="+")
    p.add_argument("--algorithm", default="rgfacl")
    p.add_argument("--where", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--top", type=int, default=8)
    p.add_argument("--by", choices=["ratio", "rate"], default="ratio")
    a = p.parse_args(argv)
    if a.top < 1:
        print("error: --top must be at least 1", file=sys.stderr)
        return 2
    tables = []
    for d in a.sweeps:
        try:
            tables.append(load(d))
        except (OSError, ValueError) as e:
            print(f"error: cannot read {d / 'rows.json'}: {e}", file=sys.stderr)
            return 2
    axes = [k for k in tables[0][0] if "." in k]
    conds = []
    for w in a.where:
        k, sep, v = w.partition("=")
        if not sep or k not in axes:
            print(f"error: --where {w!r}: expected KEY=VALUE with KEY one of {axes}", file=sys.stderr)
            return 2
        conds.append((k, v))

    def key(r: dict[str, Any]) -> tuple[str, ...]:
        return tuple(short(r.get(k)) for k in axes)

    # Per folder: {point key: {algorithm: validation row}}.
    per: list[dict[tuple[str, ...], dict[str, dict[str, Any]]]] = []
    for rows in tables:
        m: dict[tuple[str, ...], dict[str, dict[str, Any]]] = {}
        for r in rows:
            if r["starts"] == "validation" and all(short(r.get(k)) == v for k, v in conds):
                m.setdefault(key(r), {})[r["algorithm"]] = r
        per.append(m)
    points = [k for k in per[0] if a.algorithm in per[0][k]
              and all(k in m and a.algorithm in m[k] for m in per)]
    if not points:
        print(f"error: no validation rows of {a.algorithm!r} match in every folder", file=sys.stderr)
        return 2
    if a.by == "ratio":
        missing = [str(d) for d, m in zip(a.sweeps, per)
                   if any(m[k][a.algorithm].get("ratio_to_optimal") is None for k in points)]
        if missing:
            print(f"error: no ratio_to_optimal in {', '.join(missing)}: run the sweep with "
                  "[sweep] optimal_level = \"0\", or rank --by rate", file=sys.stderr)
            return 2

    def score(k: tuple[str, ...]) -> tuple[float, ...]:
        if a.by == "ratio":
            return (sum(m[k][a.algorithm]["ratio_to_optimal"] for m in per) / len(per),)
        r = per[0][k][a.algorithm]
        t = r["mean_capture_time"]
        return (-r["capture_rate"], t if t is not None else 1e9)

    points.sort(key=score)
    varying = [i for i, ax in enumerate(axes) if len({k[i] for k in points}) > 1]
    others = sorted({alg for m in per for k in points for alg in m[k]} - {a.algorithm, "classical"})
    names = [d.name for d in a.sweeps]
    head = ["rank"] + [axes[i] for i in varying]
    if a.by == "ratio" and len(per) > 1:
        head.append("mean ratio")
    for n in names:
        head += [f"{n} ratio", f"{n} rate", f"{n} time"]
    for o in others:
        head += [f"{o} {n} ratio" for n in names]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))

    def f(x: Any, fmt: str) -> str:
        return "-" if x is None else format(x, fmt)

    for i, k in enumerate(points[: a.top], 1):
        line = [str(i)] + [k[j] for j in varying]
        if a.by == "ratio" and len(per) > 1:
            line.append(f"{score(k)[0]:.3f}")
        for m in per:
            r = m[k][a.algorithm]
            line += [f(r.get("ratio_to_optimal"), ".3f"), f"{100 * r['capture_rate']:.1f} %",
                     f(r["mean_capture_time"], ".2f")]
        for o in others:
            line += [f(m[k].get(o, {}).get("ratio_to_optimal"), ".3f") for m in per]
        print("| " + " | ".join(line) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
