"""The map's analysis (docs/claim.md): RGFACL against QLFIS at every point of a sweep.

    python scripts/claim_map.py SWEEP_DIR OUT_PREFIX

reads `SWEEP_DIR/rows.json` and `SWEEP_DIR/games.csv` (written by `rgfacl sweep`) and writes
`OUT_PREFIX.md` (one table per start set, and a summary) and `OUT_PREFIX-<capture test>.png`
heatmaps (needs matplotlib).

Per point and start set, a trial's outcome is whether its trained pursuer captured from every
start of the set, and (for a sweep run with `[sweep] optimal_level`) its mean ratio to the
optimal pursuer's time over the starts. RGFACL's trial k and the other learners' trial k are
trained from the same training starts (common random numbers), so the outcomes are paired: the
exact McNemar test compares captures and the paired t test the ratios, RGFACL against QLFIS and
against FACL, and Holm's correction adjusts each family's p-values for the number of points.
"Better" and "worse" mean an adjusted p below 0.05, in the direction of the difference.
"""

from __future__ import annotations

import csv
import json
import sys
from collections import defaultdict
from pathlib import Path
from typing import Any

import rgfacl.stats as stats

ALPHA = 0.05


def load(folder: Path) -> tuple[list[dict[str, Any]], dict[tuple[int, str, str], dict[int, bool]]]:
    rows = json.loads((folder / "rows.json").read_text())
    every: dict[tuple[int, str, str], dict[int, bool]] = defaultdict(dict)
    with open(folder / "games.csv", newline="") as f:
        for g in csv.DictReader(f):
            if g["trial"] == "":
                continue
            key = (int(g["point"]), g["algorithm"], g["starts"])
            t = int(g["trial"])
            every[key][t] = every[key].get(t, True) and g["captured"] == "true"
    return rows, every


def axes_of(rows: list[dict[str, Any]]) -> list[str]:
    """The grid's axes: a row's keys between `point` and `algorithm` (the layout rgfacl writes:
    the point, its axes, then the summary's fields)."""
    keys = list(rows[0])
    return keys[1:keys.index("algorithm")]


def short(v: Any) -> Any:
    """A schedule table as `constant 0.8` or `exponential 1.5`; other values as they are."""
    if isinstance(v, dict) and "kind" in v:
        return f"{v['kind']} {v.get('value', v.get('start'))}"
    return json.dumps(v) if isinstance(v, (dict, list)) else v


def rate(r: dict[str, Any]) -> str:
    return f"{100 * r['capture_rate']:.0f}% ({100 * r['capture_rate_lo']:.0f}-{100 * r['capture_rate_hi']:.0f})"


def paired_t(a: list[float], b: list[float]) -> dict[str, float]:
    """The paired t test of `a` against `b`; differences all equal give p = 1 (all zero) or 0."""
    d = [x - y for x, y in zip(a, b)]
    if len(d) < 2 or max(d) == min(d):
        return {"mean_diff": d[0] if d else 0.0, "p_value": 1.0 if not d or d[0] == 0 else 0.0}
    return stats.paired_t_test(a, b)


def verdict(q: float, ahead: bool) -> str:
    if q >= ALPHA:
        return "-"
    return "better" if ahead else "worse"


def main(folder: Path, prefix: Path) -> None:
    rows, every = load(folder)
    axes = axes_of(rows)
    by = {(r["point"], r["algorithm"], r["starts"]): r for r in rows}
    points = sorted({r["point"] for r in rows})
    has_ratio = all(r.get("ratio_to_optimal") is not None for r in rows if r["algorithm"] != "classical")
    out = [f"<!-- written by: python scripts/claim_map.py {folder} {prefix} -->", ""]
    summary = []
    for starts in ("evaluation", "validation"):
        tests: dict[str, list[tuple[int, dict[str, Any]]]] = defaultdict(list)
        for p in points:
            for other in ("qlfis", "facl"):
                if (p, other, starts) not in by:
                    continue
                a = every[(p, "rgfacl", starts)]
                b = every[(p, other, starts)]
                trials = sorted(a)
                tests[f"mc-{other}"].append(
                    (p, stats.mcnemar_exact([a[t] for t in trials], [b[t] for t in trials])))
                if has_ratio:
                    ra = by[(p, "rgfacl", starts)]["trial_ratio_to_optimal"]
                    rb = by[(p, other, starts)]["trial_ratio_to_optimal"]
                    tests[f"t-{other}"].append((p, paired_t(ra, rb)))
        holm = {k: dict(zip((p for p, _ in v), stats.holm([m["p_value"] for _, m in v])))
                for k, v in tests.items()}
        raw = {k: dict(v) for k, v in tests.items()}
        out += [f"### {starts.capitalize()} starts", "",
                "Per learner: the capture rate over games (95 % Wilson interval) and, where the sweep "
                "scored it, the mean ratio to the optimal pursuer's time (a miss counts at the "
                "cap). RGFACL against QLFIS and against FACL, trial by trial (trial k of each "
                "learner is trained from the same starts): the exact McNemar test on the trials "
                "that captured from every start (RGFACL only / other only) and the paired t test on "
                "the trials' mean ratios; p Holm-adjusted over the map's points, 'better' or "
                "'worse' at an adjusted p below 0.05, '-' otherwise.", ""]
        head = axes + ["RGFACL", "QLFIS", "FACL"]
        if has_ratio:
            head += ["RGFACL ratio", "QLFIS ratio", "FACL ratio"]
        head += ["vs QLFIS: RG only / QL only, p, p (Holm)", "captures", "ratio", "vs FACL: captures", "ratio"]
        out += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        counts: dict[str, int] = defaultdict(int)
        pattern = []
        per_axis: dict[tuple[str, str], list[tuple[float, float]]] = defaultdict(list)
        for p in points:
            r, ql = by[(p, "rgfacl", starts)], by[(p, "qlfis", starts)]
            fa = by.get((p, "facl", starts))
            m = raw["mc-qlfis"][p]
            v = {}
            for other in ("qlfis", "facl"):
                if f"mc-{other}" in holm and p in holm[f"mc-{other}"]:
                    mc = raw[f"mc-{other}"][p]
                    v[f"mc-{other}"] = verdict(holm[f"mc-{other}"][p], mc["first_only"] > mc["second_only"])
                if f"t-{other}" in holm and p in holm[f"t-{other}"]:
                    tt = raw[f"t-{other}"][p]
                    v[f"t-{other}"] = verdict(holm[f"t-{other}"][p], tt["mean_diff"] < 0)
            for k, x in v.items():
                counts[f"{k}:{x}"] += 1
            for k in axes:
                per_axis[(k, str(short(r[k])))].append(
                    (r["capture_rate"] - ql["capture_rate"], m["p_value"]))
            if (r["capture_rate"] == 1.0 and 0.2 <= ql["capture_rate"] <= 0.5
                    and fa is not None and fa["capture_rate"] == 0.0):
                pattern.append(p)
            cells = [str(short(r[k])) for k in axes] + [rate(r), rate(ql), rate(fa) if fa else "-"]
            if has_ratio:
                cells += [f"{x['ratio_to_optimal']:.3f}" if x else "-" for x in (r, ql, fa)]
            cells += [f"{m['first_only']} / {m['second_only']}, {m['p_value']:.3g}, {holm['mc-qlfis'][p]:.3g}",
                      v.get("mc-qlfis", "-"), v.get("t-qlfis", "n/a"),
                      v.get("mc-facl", "-"), v.get("t-facl", "n/a")]
            out.append("| " + " | ".join(cells) + " |")
        n = len(points)

        def said(k: str) -> str:
            return (f"better at {counts[k + ':better']}, worse at {counts[k + ':worse']}, "
                    f"not distinguishable at {counts[k + ':-']} of {n} points")
        line = (f"- {starts} starts, RGFACL against QLFIS: captures {said('mc-qlfis')}")
        if has_ratio:
            line += f"; ratio to optimal {said('t-qlfis')}"
        line += f". Against FACL: captures {said('mc-facl')}"
        if has_ratio:
            line += f"; ratio {said('t-facl')}"
        line += (f". The paper's pattern (RGFACL 100 %, QLFIS 20-50 %, FACL 0 %) at "
                 f"{', '.join(map(str, pattern)) if pattern else 'no point'}.")
        summary.append(line)
        out += ["", f"Where RGFACL and QLFIS differ ({starts} starts), by the value of each axis: the mean "
                "over those points of RGFACL's capture rate minus QLFIS's, and the points where the "
                "unadjusted McNemar p is below 0.05 (RGFACL ahead / behind).", "",
                "| axis | value | points | mean rate difference | raw p < 0.05 (ahead / behind) |",
                "|---|---|---|---|---|"]
        for (k, val), ds in sorted(per_axis.items(), key=lambda kv: axes.index(kv[0][0])):
            ahead = sum(1 for d, q in ds if q < ALPHA and d > 0)
            behind = sum(1 for d, q in ds if q < ALPHA and d < 0)
            mean = sum(d for d, _ in ds) / len(ds)
            out.append(f"| {k} | `{val}` | {len(ds)} | {100 * mean:+.1f} pp | {ahead} / {behind} |")
        out.append("")
    out += ["### Summary", ""] + summary + [""]
    Path(f"{prefix}.md").write_text("\n".join(out))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from rgfacl.plot import heatmap
    except ImportError:
        print("matplotlib not installed: no heatmaps")
        return
    rows = [{k: short(v) if k in axes else v for k, v in r.items()} for r in rows]
    if len(axes) >= 2:
        x, y = axes[0], axes[1]
        rest = axes[2:]
        groups = defaultdict(list)
        for r in rows:
            groups[tuple(r[k] for k in rest)].append(r)
        if len(groups) > 4:
            print(f"{len(groups)} combinations of the other axes: no heatmaps (at most 4)")
            groups = {}
        for key, group in groups.items():
            fig, axs = plt.subplots(1, 2, figsize=(9, 3.5))
            for ax, algo in zip(axs, ("rgfacl", "qlfis")):
                heatmap(group, x, y, "capture_rate", algorithm=algo, starts="evaluation", ax=ax)
            # One colour scale for both panels, so equal colours are equal rates.
            images = [im for ax in axs for im in ax.images]
            lo = min(float(im.get_array().min()) for im in images)
            hi = max(float(im.get_array().max()) for im in images)
            for im in images:
                im.set_clim(lo, hi)
            name = "-".join(str(k) for k in key) or "all"
            fig.suptitle(", ".join(f"{k} = {v}" for k, v in zip(rest, key)))
            fig.tight_layout()
            fig.savefig(f"{prefix}-{name}.png", dpi=110)
            plt.close(fig)
            print(f"drew {prefix}-{name}.png")
    print(f"wrote {prefix}.md")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: python scripts/claim_map.py SWEEP_DIR OUT_PREFIX")
    main(Path(sys.argv[1]), Path(sys.argv[2]))
