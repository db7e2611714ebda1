"""The tables of docs/results.md, from the run folders of `rgfacl reproduce --all`:

    python3 scripts/results_tables.py RUN_DIR [LABEL]

prints markdown: Table 2 (ours / paper per start), Tables 3 and 4 (ours and the paper's
capture time and rate per start) and Figures 4-9 (learned and classical capture times), read
from RUN_DIR/table2, table3, table4 and figure4..figure9 (each a `result.json`). LABEL (e.g.
"sequential capture test") heads the tables.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

NAMES = {"classical": "Classical", "rgfacl": "RGFACL", "qlfis": "QLFIS", "facl": "FACL"}


def cell(rate: float | None, time: float | None) -> str:
    if not rate:
        return "no capture"
    return f"{time:.2f} s, {100 * rate:.0f} %"


def table(res: dict[str, Any], head: str, short: bool) -> list[str]:
    starts: list[tuple[float, float]] = []
    by: dict[str, dict[tuple[float, float], dict[str, Any]]] = {}
    for r in res["rows"]:
        s = tuple(r["start"])
        if s not in starts:
            starts.append(s)
        by.setdefault(r["algorithm"], {})[s] = r
    out = [f"| {head} | " + " | ".join(f"({s[0]:g}, {s[1]:g})" for s in starts) + " |",
           "|---|" + "---|" * len(starts)]
    for alg, cells in by.items():
        ours = [cells[s] for s in starts]
        if short:
            def f(r: dict[str, Any]) -> str:
                p = r["paper"]
                o = f"{r['mean_capture_time']:.2f}" if r["capture_rate"] else "none"
                q = f"{p['capture_time']:.2f}" if p and p.get("capture_rate") else "none"
                return f"{o} / {q}"
            out.append(f"| {NAMES[alg]}, ours / paper | " + " | ".join(f(r) for r in ours) + " |")
        else:
            out.append(f"| {NAMES[alg]}, ours | "
                       + " | ".join(cell(r["capture_rate"], r["mean_capture_time"]) for r in ours) + " |")
            out.append(f"| {NAMES[alg]}, paper | "
                       + " | ".join(cell((r["paper"] or {}).get("capture_rate"), (r["paper"] or {}).get("capture_time")) for r in ours) + " |")
    return out


def main(argv: list[str]) -> int:
    if len(argv) not in (1, 2):
        print(__doc__, file=sys.stderr)
        return 2
    run = Path(argv[0])
    label = f" ({argv[1]})" if len(argv) == 2 else ""
    try:
        t = {k: json.loads((run / f"table{k}" / "result.json").read_text()) for k in (2, 3, 4)}
        figs = {k: json.loads((run / f"figure{k}" / "result.json").read_text()) for k in range(4, 10)}
    except (OSError, ValueError) as e:
        print(f"error: {run} is not a complete `reproduce --all` folder: {e}", file=sys.stderr)
        return 2
    print("\n".join(table(t[2], f"Table 2{label}", short=True)))
    print()
    print("\n".join(table(t[3], f"Table 3, 200 episodes{label}", short=False)))
    print()
    print("\n".join(table(t[4], f"Table 4, 1000 episodes{label}", short=False)))
    print()
    print(f"| figure{label} | learner, episodes | learned vs learned | classical vs classical |")
    print("|---|---|---|---|")
    for k, f in figs.items():
        lr = f["learned"][0]
        c = f["classical"]
        d = lambda g: f"captured at {g['capture_time']:.2f} s" if g["captured"] else "no capture"
        print(f"| {k} | {NAMES[f['algorithm']]}, {f['episodes']} | {d(lr)} | {d(c)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
