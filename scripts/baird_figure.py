"""Draw docs/claim/baird.png: Baird's counterexample through the learners' critic.

Left: Sutton & Barto's settings (alpha = 0.01, 5000 sweeps). Right: alpha = 0.8, close to the
residual update's stability limit (about 0.895 at gamma = 0.99), 500 000 sweeps on a log scale:
the residual update's value error goes to zero, the direct update's weights overflow f64.

    python scripts/baird_figure.py [--out docs/claim/baird.png]

Needs the rgfacl package (with its native module) and matplotlib. Prints the numbers quoted in
docs/claim.md.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import rgfacl  # noqa: E402
import rgfacl.plot  # noqa: E402

PANELS = [
    ({"sweeps": 5000, "alpha": 0.01}, False, r"$\alpha = 0.01$ (Sutton & Barto)"),
    ({"sweeps": 500_000, "alpha": 0.8, "record_every": 10}, True, r"$\alpha = 0.8$"),
]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("docs/claim/baird.png"))
    args = parser.parse_args()
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    for ax, (kwargs, logx, title) in zip(axes, PANELS):
        r = rgfacl.baird(**kwargs)
        rgfacl.plot.baird(r, ax=ax, logx=logx, title=title)
        overflow = r["direct"]["overflowed_at"]
        if overflow is not None:
            # The direct run leaves any useful range within a few hundred sweeps; keep the
            # residual run readable and say where the direct one ended.
            ax.set_ylim(1e-5, 1e8)
            ax.annotate(f"direct: weights overflow f64\nat sweep {overflow}", xy=(0.3, 0.75),
                        xycoords="axes fraction", color=rgfacl.plot.BAIRD_COLOURS["direct"], va="top")
        for kind in ("direct", "residual"):
            t = r[kind]
            print(
                f"{title}: {kind}: after {t['sweep'][-1]} sweeps |w| = {t['weight_norm'][-1]:.4g} "
                f"(from {t['weight_norm'][0]:.4g}), rms value error = {t['value_rms'][-1]:.4g}, "
                f"rms Bellman error = {t['bellman_rms'][-1]:.4g}, overflowed at {t['overflowed_at']}"
            )
    fig.suptitle("Baird's counterexample through the critic: direct (TD) vs residual gradient update")
    fig.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
