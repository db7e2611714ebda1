"""Draw docs/optimal/value-slice.png: a slice of the game's value V*(x, y) with played paths.

The background is the upper value at the start configuration: the pursuer at the origin heading
0, the evader at (x, y) heading 0 (``rgfacl.game_value_slice``). Over it, from one Table 3
start: the optimal pursuer against the optimal evader, and a learned RGFACL pursuer (trial 0 of
game 2 at the defaults, seed 1: 200 episodes x 3000 steps against the intelligent evader)
against the optimal evader. Both optimal players steer on the grids of ``--level``.

    python scripts/value_slice_figure.py [--level 0] [--start=-9,7] [--out docs/optimal/value-slice.png]

Needs the rgfacl package (with its native module) and matplotlib. The grids are read from the
cache (``rgfacl optimal solve --level 0``) or solved first (minutes at level 0). Prints the
capture times and the value at the start.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import rgfacl  # noqa: E402
import rgfacl.plot  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--level", default="0", help="grid level: 0, 1, 2 or ci (default 0)")
    ap.add_argument("--start", default="-9,7", help="the evader's start X,Y (default -9,7)")
    ap.add_argument("--half-width", type=float, default=None, help="the slice's half-width (m; default the grid's r_max)")
    ap.add_argument("--n", type=int, default=141, help="slice points per axis (default 141)")
    ap.add_argument("--episodes", type=int, default=None, help="training episodes (default: the defaults' 200)")
    ap.add_argument("--out", type=Path, default=Path("docs/optimal/value-slice.png"))
    args = ap.parse_args()
    sx, sy = (float(v) for v in args.start.split(","))
    level = args.level

    evader = rgfacl.OptimalPlayer("evader", level=level)
    half = args.half_width if args.half_width is not None else evader.r_max
    xs = np.linspace(-half, half, args.n)
    values = rgfacl.game_value_slice(xs, xs, level=level)

    steps = 3000
    optimal = rgfacl.play(2, pursuer="optimal", evader="optimal", evader_start=(sx, sy), steps=steps, optimal_level=level)
    run = rgfacl.train("rgfacl", game=2, trials=1, episodes=args.episodes, eval_starts=[(sx, sy)])
    actor = run["controllers"][0]["actor"]
    learned = rgfacl.play(2, pursuer=actor, evader="optimal", evader_start=(sx, sy), steps=steps, optimal_level=level)
    v0 = rgfacl.game_value((0, 0, 0), (sx, sy, 0), level=level)

    def t(r: dict) -> str:
        return "no capture" if r["capture_time"] is None else f"{r['capture_time']:.2f} s"

    print(f"V*({sx:g}, {sy:g}) = {v0:.2f} s (level {level})")
    print(f"optimal pursuer vs optimal evader: {t(optimal)}")
    print(f"learned RGFACL pursuer (trial 0) vs optimal evader: {t(learned)}")

    fig, ax = plt.subplots(figsize=(6.4, 5.6))
    rgfacl.plot.value_slice(
        values,
        xs,
        xs,
        games={f"optimal pursuer ({t(optimal)})": optimal, f"learned RGFACL ({t(learned)})": learned},
        ax=ax,
        title=f"V*(x, y), both headings 0; start ({sx:g}, {sy:g}), V* = {v0:.2f} s",
    )
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=90, bbox_inches="tight")
    print(f"wrote {args.out} ({args.out.stat().st_size // 1024} KB)")


if __name__ == "__main__":
    main()
