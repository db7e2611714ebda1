"""Paired tests of the 100-trial tables (docs/claim/tables-100-trials.md), from one or more run
folders of `rgfacl reproduce --all --trials 100 [--seed S]`:

    python scripts/paired_tables.py RUN_DIR [RUN_DIR ...]

For Tables 3 and 4 (game 2) and every start, RGFACL against QLFIS and against FACL, trial by
trial (trial k of every learner is trained from the same starts and exploration streams, so
the outcomes pair): the exact McNemar test on captures (RGFACL only / other only), and the
paired t test on the capture times counted at the episode cap for a miss (steps x T). The
p-values are Holm-adjusted over the 8 (table, start) cells of each comparison and folder.
Prints markdown; needs rgfacl importable (rgfacl.stats).
"""

from __future__ import annotations

import csv
import json
import sys
from collections import defaultdict
from pathlib import Path

import rgfacl.stats as stats

ALPHA = 0.05


def load(table: Path) -> tuple[dict[tuple[str, int], dict[int, float | None]], float]:
    res = json.loads((table / "result.json").read_text())
    cap = res["steps"] * 0.05
    out: dict[tuple[str, int], dict[int, float | None]] = defaultdict(dict)
    with open(table / "trials.csv", newline="") as f:
        for g in csv.DictReader(f):
            if g["trial"] == "" or g["starts"] != "evaluation":
                continue
            t = float(g["capture_time"]) if g["captured"] == "true" else None
            out[(g["algorithm"], int(g["start_index"]))][int(g["trial"])] = t
    return out, cap


def main(folders: list[Path]) -> int:
    if not folders:
        print(__doc__, file=sys.stderr)
        return 2
    for run in folders:
        seed = json.loads((run / "table3" / "result.json").read_text())["seed"]
        print(f"#### {run.name} (seed {seed})\n")
        print("| table | start | RGFACL | QLFIS | FACL | vs QLFIS: RG only / QL only, p (Holm) | "
              "time diff (s), p (Holm) | vs FACL: RG only / FA only, p (Holm) | time diff (s), p (Holm) |")
        print("|---|---|---|---|---|---|---|---|---|")
        cells = []
        for t in (3, 4):
            d, cap = load(run / f"table{t}")
            res = json.loads((run / f"table{t}" / "result.json").read_text())
            starts = []
            for r in res["rows"]:
                s = tuple(r["start"])
                if s not in starts:
                    starts.append(s)
            for i, s in enumerate(starts):
                row = {"table": t, "start": s}
                for a in ("rgfacl", "qlfis", "facl"):
                    v = d[(a, i)]
                    times = [x for x in v.values() if x is not None]
                    row[a] = (len(times), len(v), sum(times) / len(times) if times else None)
                rg = d[("rgfacl", i)]
                trials = sorted(rg)
                for o in ("qlfis", "facl"):
                    ot = d[(o, i)]
                    mc = stats.mcnemar_exact([rg[k] is not None for k in trials],
                                             [ot[k] is not None for k in trials])
                    a = [rg[k] if rg[k] is not None else cap for k in trials]
                    b = [ot[k] if ot[k] is not None else cap for k in trials]
                    diffs = [x - y for x, y in zip(a, b)]
                    if max(diffs) == min(diffs):
                        tt = {"mean_diff": diffs[0], "p_value": 1.0 if diffs[0] == 0 else 0.0}
                    else:
                        tt = stats.paired_t_test(a, b)
                    row[f"mc-{o}"] = mc
                    row[f"t-{o}"] = tt
                cells.append(row)
        for k in ("mc-qlfis", "t-qlfis", "mc-facl", "t-facl"):
            for row, q in zip(cells, stats.holm([r[k]["p_value"] for r in cells])):
                row[k]["holm"] = q

        def fmt(x: tuple[int, int, float | None]) -> str:
            n, m, mean = x
            return f"{n}/{m}" + (f", {mean:.2f} s" if mean is not None else "")

        def mark(q: float) -> str:
            return "**" if q < ALPHA else ""

        for r in cells:
            parts = [str(r["table"]), f"({r['start'][0]:g}, {r['start'][1]:g})",
                     fmt(r["rgfacl"]), fmt(r["qlfis"]), fmt(r["facl"])]
            for o in ("qlfis", "facl"):
                mc, tt = r[f"mc-{o}"], r[f"t-{o}"]
                parts.append(f"{mark(mc['holm'])}{mc['first_only']} / {mc['second_only']}, "
                             f"{mc['holm']:.3g}{mark(mc['holm'])}")
                parts.append(f"{mark(tt['holm'])}{tt['mean_diff']:+.2f}, {tt['holm']:.3g}{mark(tt['holm'])}")
            print("| " + " | ".join(parts) + " |")
        print()
    print("Cells: captures / trials and the mean capture time of those. Time diff: RGFACL minus the "
          "other learner, trial by trial, a miss counted at the cap (150 s); negative is RGFACL "
          "faster. Bold: Holm-adjusted p below 0.05.")
    return 0


if __name__ == "__main__":
    sys.exit(main([Path(a) for a in sys.argv[1:]]))
