"""Issue 13's Gymnasium comparison (docs/claim.md): the noise-free return of RGFACL, QLFIS and
FACL over 10 training seeds, with 95 % t intervals, and a paired t test of RGFACL against QLFIS
over the training seeds (the same seeds, 100..109, and the same 100 evaluation seeds for both).

    python scripts/claim_gym.py docs/gymnasium/results.json docs/claim/gymnasium.md

The input is what `python/benchmarks/gym_results.py` writes."""

from __future__ import annotations

import json
import sys
from collections import defaultdict
from pathlib import Path

import rgfacl.stats as stats


def main(src: Path, dst: Path) -> None:
    data = json.loads(src.read_text())
    by: dict[tuple[str, str], dict[int, float]] = defaultdict(dict)
    for runs in data["runs"].values():
        for r in runs:
            by[(r["env"], r["algo"])][r["seed"]] = r["eval_mean"]
    lines = [f"<!-- written by: python scripts/claim_gym.py {src} {dst} -->", "",
             "| environment | learner | mean return over 10 training seeds | 95 % t interval |",
             "|---|---|---|---|"]
    tests = []
    for env in sorted({e for e, _ in by}):
        for algo in ("rgfacl", "qlfis", "facl"):
            xs = [by[(env, algo)][s] for s in sorted(by[(env, algo)])]
            m = stats.mean_interval(xs)
            lines.append(f"| {env} | {algo.upper()} | {m['mean']:.1f} | {m['lo']:.1f} to {m['hi']:.1f} |")
        seeds = sorted(set(by[(env, "rgfacl")]) & set(by[(env, "qlfis")]))
        t = stats.paired_t_test([by[(env, "rgfacl")][s] for s in seeds],
                                [by[(env, "qlfis")][s] for s in seeds])
        tests.append((env, t))
    lines += ["", "Paired t test, RGFACL minus QLFIS over the training seeds:", ""]
    for env, t in tests:
        lines.append(f"- {env}: mean difference {t['mean_diff']:.1f}, t = {t['t']:.2f}, "
                     f"p = {t['p_value']:.3g}")
    dst.write_text("\n".join(lines) + "\n")
    print(f"wrote {dst}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: python scripts/claim_gym.py RESULTS_JSON OUT_MD")
    main(Path(sys.argv[1]), Path(sys.argv[2]))
