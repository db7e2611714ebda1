"""The learning-curve figure of docs/claim.md, from `rgfacl curve`'s CSV:

    python scripts/learning_curves.py CURVE.csv OUT.png [--labels "NAME;NAME;..."]

For every (point, learner) it draws, against the training episodes, the mean over the trials of
the noise-free pursuer's ratio to the optimal pursuer's time on the validation starts (a miss
counts at the episode cap) with its 95 % t interval, and the capture rate; `--labels` names the
points (default: "point 0", ...). Prints the table behind the figure at a few episode counts.
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
from collections import defaultdict
from pathlib import Path


def t975(df: int) -> float:
    try:
        import rgfacl.stats as stats
        return float(stats.t_quantile(0.975, df))
    except Exception:  # pragma: no cover - without the module, the normal quantile
        return 1.96


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("curve", type=Path)
    p.add_argument("out", type=Path)
    p.add_argument("--labels", default="")
    a = p.parse_args(argv)
    try:
        rows = list(csv.DictReader(a.curve.open(newline="")))
    except OSError as e:
        print(f"error: cannot read {a.curve}: {e}", file=sys.stderr)
        return 2
    if not rows or rows[0].get("ratio_to_optimal", "") == "":
        print(f"error: {a.curve} has no rows with ratio_to_optimal (run the grid with "
              "[sweep] optimal_level)", file=sys.stderr)
        return 2
    labels = [s for s in a.labels.split(";") if s]
    ratio: dict[tuple[int, str], dict[int, list[float]]] = defaultdict(lambda: defaultdict(list))
    rate: dict[tuple[int, str], dict[int, list[float]]] = defaultdict(lambda: defaultdict(list))
    for r in rows:
        k = (int(r["point"]), r["algorithm"])
        e = int(r["episode"])
        ratio[k][e].append(float(r["ratio_to_optimal"]))
        rate[k][e].append(int(r["captures"]) / int(r["games"]))

    def name(point: int) -> str:
        return labels[point] if point < len(labels) else f"point {point}"

    def mean_ci(v: list[float]) -> tuple[float, float]:
        m = sum(v) / len(v)
        if len(v) < 2:
            return m, 0.0
        sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1))
        return m, t975(len(v) - 1) * sd / math.sqrt(len(v))

    keys = sorted(ratio)
    episodes = sorted({e for k in keys for e in ratio[k]})
    shown = [e for e in episodes if e in (0, 100, 200, 500, 1000, 2000, 3000)] or episodes[-1:]
    print("| points | learner | " + " | ".join(f"{e} ep. ratio (rate)" for e in shown) + " |")
    print("|---|---|" + "---|" * len(shown))
    for k in keys:
        cells = []
        for e in shown:
            m, h = mean_ci(ratio[k][e])
            cells.append(f"{m:.3f} ± {h:.3f} ({100 * sum(rate[k][e]) / len(rate[k][e]):.0f} %)")
        print(f"| {name(k[0])} | {k[1]} | " + " | ".join(cells) + " |")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("error: matplotlib is not installed (pip install matplotlib)", file=sys.stderr)
        return 2
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4))
    colours = {"rgfacl": "tab:red", "qlfis": "tab:blue", "facl": "tab:green"}
    styles = ["-", "--", ":", "-."]
    for k in keys:
        es = sorted(ratio[k])
        ms, hs = zip(*(mean_ci(ratio[k][e]) for e in es))
        c = colours.get(k[1], None)
        ls = styles[k[0] % len(styles)]
        lab = f"{k[1].upper()}, {name(k[0])}"
        ax1.plot(es, ms, ls, color=c, label=lab)
        ax1.fill_between(es, [m - h for m, h in zip(ms, hs)], [m + h for m, h in zip(ms, hs)],
                         color=c, alpha=0.15, linewidth=0)
        ax2.plot(es, [100 * sum(rate[k][e]) / len(rate[k][e]) for e in es], ls, color=c, label=lab)
    ax1.set_yscale("log")
    ax1.axhline(1.0, color="k", linewidth=0.8)
    ax1.set_xlabel("training episodes")
    ax1.set_ylabel("capture time / optimal pursuer's (miss = cap)")
    ax1.set_title("ratio to optimal play, validation starts (mean, 95 % CI)")
    ax2.set_xlabel("training episodes")
    ax2.set_ylabel("capture rate (%)")
    ax2.set_ylim(-3, 103)
    ax2.set_title("games captured, validation starts")
    ax2.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
