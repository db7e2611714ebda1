"""The learner defaults' selection rule (docs/hyperparameters.md), applied to a sweep folder:

    python3 scripts/choose_defaults.py SWEEP_DIR [--algorithm rgfacl] [--where KEY=VALUE ...] [--top N]

Reads `SWEEP_DIR/rows.json` (written by `rgfacl sweep`) and ranks the points by the chosen
learner's rows on the **validation** starts only (the evaluation starts are never read): the
highest capture rate first, then the shortest mean capture time. `--where game.capture_test=after_step`
keeps the points of one model. Prints a markdown table of the best N points, with the other
learners' validation rows at the same points for reference.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any


def short(v: Any) -> str:
    if isinstance(v, dict) and "kind" in v:
        return f"{v['kind']} {v.get('value', v.get('start'))}"
    return json.dumps(v) if isinstance(v, (dict, list)) else str(v)


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("sweep", type=Path)
    p.add_argument("--algorithm", default="rgfacl")
    p.add_argument("--where", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--top", type=int, default=8)
    a = p.parse_args(argv)
    try:
        rows = json.loads((a.sweep / "rows.json").read_text())
    except (OSError, ValueError) as e:
        print(f"error: cannot read {a.sweep / 'rows.json'}: {e}", file=sys.stderr)
        return 2
    if a.top < 1:
        print("error: --top must be at least 1", file=sys.stderr)
        return 2
    axes = [k for k in rows[0] if "." in k]
    conds = []
    for w in a.where:
        k, sep, v = w.partition("=")
        if not sep or k not in axes:
            print(f"error: --where {w!r}: expected KEY=VALUE with KEY one of {axes}", file=sys.stderr)
            return 2
        conds.append((k, v))
    val = [r for r in rows if r["starts"] == "validation"
           and all(short(r[k]) == v for k, v in conds)]
    mine = [r for r in val if r["algorithm"] == a.algorithm]
    if not mine:
        print(f"error: no validation rows of {a.algorithm!r} match", file=sys.stderr)
        return 2
    mine.sort(key=lambda r: (-r["capture_rate"], r["mean_capture_time"] if r["mean_capture_time"] is not None else 1e9))
    varying = [k for k in axes if len({short(r[k]) for r in mine}) > 1]
    others = sorted({r["algorithm"] for r in val} - {a.algorithm, "classical"})
    print("| rank | " + " | ".join(varying) + f" | {a.algorithm} rate | time | "
          + " | ".join(f"{o} rate | time" for o in others) + " |")
    print("|" + "---|" * (2 + len(varying) + 1 + 2 * len(others)))
    for i, r in enumerate(mine[: a.top], 1):
        cells = [short(r[k]) for k in varying]
        t = lambda x: "-" if x["mean_capture_time"] is None else f"{x['mean_capture_time']:.2f} s"
        line = [str(i)] + cells + [f"{100 * r['capture_rate']:.1f} %", t(r)]
        for o in others:
            q = next(x for x in val if x["algorithm"] == o and x["point"] == r["point"])
            line += [f"{100 * q['capture_rate']:.1f} %", t(q)]
        print("| " + " | ".join(line) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
