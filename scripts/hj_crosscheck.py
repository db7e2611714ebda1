"""Cross-check rgfacl's game value against hj-reachability (rgfacl.hj; docs/optimal.md, Error).

Needs the extra rgfacl[hj] (a venv like .venv-hj of scripts/python_tests.sh, with the wheel):

    .venv-hj/bin/python scripts/hj_crosscheck.py --half-width 8 --spacing 0.2 --n-psi 48 \
        --horizon 7 --level 0 --out runs/hj/h8-s0.2.json

solves the continuous game's capture time on the box |x|, |y| <= half-width of the pursuer's
frame, reads it at --per-band random relative states in each distance band (seed --seed; the
same states for every grid), asks rgfacl.game_value (level --level, upper value) for the same
states, and prints per band: the number of states, how many lie beyond hj's horizon, and the
mean, 90th percentile and largest |rgfacl - hj| and the mean of rgfacl - hj (s). Bands reaching
closer than --margin (m) to the box edge are left out (the edge's values are wrong). It also
prints the evader straight ahead and fleeing at 1 and 2 m, against the straight-chase bound
(d - d_c) / (V_p - V_e). --out writes all of it, the states and both values as JSON.

    .venv-hj/bin/python scripts/hj_crosscheck.py diff A.json B.json

compares two runs' hj values on their common states (the same states: --states-from), per band
of A: the mean and largest |hj_A - hj_B| (s). Two boxes at one grid step show how far in the
box edge reaches; two grid steps in one box show the grid's own change.

    .venv-hj/bin/python scripts/hj_crosscheck.py rescore A.json LEVEL [CACHE_DIR]

prints A's table again against rgfacl's values at another grid level (no hj solve).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

import rgfacl
from rgfacl import hj


def diff(a_path: Path, b_path: Path) -> int:
    """The ``diff`` command (see the module's docstring)."""
    a, b = (json.loads(p.read_text()) for p in (a_path, b_path))
    key = lambda run: list(zip(run["states"]["x"], run["states"]["y"], run["states"]["psi"]))  # noqa: E731
    hj_b = dict(zip(key(b), b["hj"]))
    print(f"hj of {a_path} minus hj of {b_path} on their common states")
    print("| band (m) | common states | both finite | mean abs (s) | max abs (s) | mean signed (s) |")
    print("|---|---|---|---|---|---|")
    for i, row in enumerate(a["bands"]):
        pairs = [(h, hj_b[s]) for s, h, band in zip(key(a), a["hj"], a["states"]["band"])
                 if band == i and s in hj_b]
        d = np.array([x - y for x, y in pairs if x is not None and y is not None])
        if len(d) == 0:
            print(f"| {row['lo']:g}-{row['hi']:g} | {len(pairs)} | 0 | - | - | - |")
            continue
        print(f"| {row['lo']:g}-{row['hi']:g} | {len(pairs)} | {len(d)} | {np.mean(np.abs(d)):.3f} | "
              f"{np.max(np.abs(d)):.3f} | {np.mean(d):+.3f} |")
    return 0


def print_table(rows: list[dict[str, float]]) -> None:
    """The per-band table of :func:`rgfacl.hj.band_table` rows, as markdown."""
    print("| band (m) | states | hj beyond horizon | mean abs (s) | p90 abs (s) | max abs (s) | mean signed (s) "
          "| median signed (s) |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['lo']:g}-{r['hi']:g} | {r['n']:.0f} | {r['hj_beyond']:.0f} | {r['mean_abs']:.3f} | "
              f"{r['p90_abs']:.3f} | {r['max_abs']:.3f} | {r['mean_signed']:+.3f} | {r['median_signed']:+.3f} |")


def rescore(path: Path, level: str, cache_dir: str | None) -> int:
    """The ``rescore`` command (see the module's docstring)."""
    run = json.loads(path.read_text())
    states = {k: np.asarray(v) for k, v in run["states"].items()}
    theirs = np.array([math.inf if v is None else v for v in run["hj"]])
    lvl: int | str = int(level) if level.isdigit() else level
    ours = hj.rgfacl_values(states["x"], states["y"], states["psi"], level=lvl, cache_dir=cache_dir)
    bands = [(b["lo"], b["hi"]) for b in run["bands"]]
    print(f"rgfacl level {level} (upper value) minus the hj values of {path}")
    print_table(hj.band_table(states, theirs, ours, bands))
    for d in (1.0, 2.0):
        o = float(rgfacl.game_value((0, 0, 0), (d, 0, 0), level=lvl, cache_dir=cache_dir, quiet=True))
        print(f"evader {d:g} m straight ahead, fleeing: rgfacl level {level} {o:.3f} s")
    return 0


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["rescore"]:
        if len(argv) not in (3, 4):
            print("usage: hj_crosscheck.py rescore A.json LEVEL [CACHE_DIR]", file=sys.stderr)
            return 2
        return rescore(Path(argv[1]), argv[2], argv[3] if len(argv) == 4 else None)
    if argv[:1] == ["diff"]:
        if len(argv) != 3:
            print("usage: hj_crosscheck.py diff A.json B.json", file=sys.stderr)
            return 2
        return diff(Path(argv[1]), Path(argv[2]))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--half-width", type=float, required=True, help="box half-width (m)")
    ap.add_argument("--spacing", type=float, required=True, help="grid step in x and y (m)")
    ap.add_argument("--n-psi", type=int, required=True, help="number of heading differences")
    ap.add_argument("--horizon", type=float, required=True, help="longest capture time solved (s)")
    ap.add_argument("--output-step", type=float, default=0.02, help="tube read every this many s")
    ap.add_argument("--accuracy", default="very_high", choices=["low", "medium", "high", "very_high"])
    ap.add_argument("--level", default="0", help="rgfacl grid level: 0, 1, 2 or ci")
    ap.add_argument("--cache-dir", default=None, help="rgfacl grid cache (default as rgfacl value)")
    ap.add_argument("--bands", default="0.5-1,1-2,2-3,3-5", help="distance bands lo-hi (m), comma-separated")
    ap.add_argument("--per-band", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--margin", type=float, default=3.0, help="keep bands this far (m) inside the box edge")
    ap.add_argument("--states-from", type=Path, default=None,
                    help="use the states of an earlier run's --out JSON (those in the bands kept here)")
    ap.add_argument("--out", type=Path, default=None, help="write the results as JSON here")
    a = ap.parse_args(argv)
    try:
        bands = [tuple(float(v) for v in b.split("-")) for b in a.bands.split(",")]
        if any(len(b) != 2 for b in bands):
            raise ValueError
    except ValueError:
        ap.error(f"--bands must be lo-hi pairs separated by commas, found {a.bands!r}")
    kept = [b for b in bands if b[1] <= a.half_width - a.margin]
    dropped = [b for b in bands if b not in kept]
    if not kept:
        ap.error(f"no band lies {a.margin} m inside a box of half-width {a.half_width} m")
    level: int | str = int(a.level) if a.level.isdigit() else a.level

    t0 = time.perf_counter()
    sol = hj.solve(half_width=a.half_width, spacing=a.spacing, n_psi=a.n_psi, horizon=a.horizon,
                   output_step=a.output_step, accuracy=a.accuracy)
    nodes = sol.times.size
    print(f"hj: {len(sol.x)} x {len(sol.y)} x {len(sol.psi)} = {nodes} nodes, horizon {sol.horizon:.2f} s, "
          f"solve {sol.wall:.1f} s wall (with JIT compilation)", flush=True)

    if a.states_from is None:
        states = hj.sample_states(kept, a.per_band, a.seed)
    else:
        other = {k: np.asarray(v) for k, v in json.loads(a.states_from.read_text())["states"].items()}
        band = np.full(len(other["r"]), -1)
        for i, (lo, hi) in enumerate(kept):
            band[(other["r"] >= lo) & (other["r"] < hi)] = i
        states = {k: v[band >= 0] for k, v in other.items()}
        states["band"] = band[band >= 0]
    ours_t0 = time.perf_counter()
    ours = hj.rgfacl_values(states["x"], states["y"], states["psi"], level=level, cache_dir=a.cache_dir)
    ours_wall = time.perf_counter() - ours_t0
    theirs = sol.at(states["x"], states["y"], states["psi"])
    rows = hj.band_table(states, theirs, ours, kept)

    where = f"the states of {a.states_from}" if a.states_from else f"{a.per_band} states per band (seed {a.seed})"
    print(f"\nrgfacl level {a.level} (upper value) minus hj, box half-width {a.half_width} m, "
          f"step {a.spacing} m, {a.n_psi} headings; {where}")
    print_table(rows)
    if dropped:
        print(f"(left out, within {a.margin} m of the box edge: {', '.join(f'{lo:g}-{hi:g}' for lo, hi in dropped)})")

    c = hj.game_constants()
    fleeing = []
    for d in (1.0, 2.0):
        bound = (d - c["capture_radius"]) / (c["pursuer_speed"] - c["evader_speed"])
        h = float(sol.at(d, 0.0, 0.0))
        o = float(rgfacl.game_value((0, 0, 0), (d, 0, 0), level=level, cache_dir=a.cache_dir, quiet=True))
        fleeing.append({"d": d, "bound": bound, "hj": h, "rgfacl": o})
        print(f"evader {d:g} m straight ahead, fleeing: hj {h:.3f} s, rgfacl {o:.3f} s, bound d - d_c = {bound:.3f} s")
    total = time.perf_counter() - t0
    print(f"wall: hj solve {sol.wall:.1f} s, {len(ours)} rgfacl values {ours_wall:.1f} s, total {total:.1f} s")

    if a.out is not None:
        a.out.parent.mkdir(parents=True, exist_ok=True)
        a.out.write_text(json.dumps({
            "settings": {**sol.settings, "horizon": sol.horizon, "level": str(a.level), "seed": a.seed,
                         "per_band": a.per_band, "margin": a.margin,
                         "states_from": None if a.states_from is None else str(a.states_from), "nodes": nodes},
            "wall": {"hj_solve": sol.wall, "rgfacl_values": ours_wall, "total": total},
            "bands": rows, "fleeing": fleeing,
            "states": {k: v.tolist() for k, v in states.items()},
            "hj": [x if math.isfinite(x) else None for x in theirs.tolist()],
            "rgfacl": [x if math.isfinite(x) else None for x in ours.tolist()],
        }, indent=1) + "\n")
        print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
