"""Time ``rgfacl.train`` from Python against the ``rgfacl train`` binary on the same work (not
part of the tests):

1. ``rgfacl.train(algo="rgfacl", game=2, episodes=200, trials=20, seed=1)`` in this process (no
   output folder: nothing is written);
2. the same with ``out=`` a temporary folder (the files the binary writes, too);
3. ``target/release/rgfacl train --algo rgfacl --game 2 --episodes 200 --trials 20 --seed 1
   --json --quiet --out TMP`` as a subprocess (the binary always writes a run folder; ``--out``
   sends it to a temporary one). Nothing is subtracted: process start-up, parsing the
   arguments, writing the folder and printing the JSON are all in its time.

Each is the best of R wall-clock runs; the three are run in turn within each repeat, so a
slow spell of a shared machine does not favour one of them. The rows of (1) are checked against
the binary's JSON first, so both did the same work. ``--threads N`` sets ``RAYON_NUM_THREADS``
for both (default: rayon's, one thread per CPU). Run from the repository root after ``bash
scripts/python_tests.sh`` (which builds the wheel and the release binary):

    .venv/bin/python python/benchmarks/bench_train.py [--repeats R] [--threads N] [--trials N] [--episodes N]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Callable

import rgfacl

ROOT = Path(__file__).resolve().parents[2]


def best_of(fns: list[Callable[[], object]], repeats: int) -> list[float]:
    """The best wall time of each of `fns`, run in turn `repeats` times."""
    best = [math.inf] * len(fns)
    for _ in range(repeats):
        for i, fn in enumerate(fns):
            t0 = time.perf_counter()
            fn()
            best[i] = min(best[i], time.perf_counter() - t0)
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--trials", type=int, default=20)
    ap.add_argument("--episodes", type=int, default=200)
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--binary", type=Path, default=ROOT / "target" / "release" / "rgfacl")
    args = ap.parse_args()
    if not args.binary.exists():
        sys.exit(f"no binary at {args.binary}: cargo build --release -p rgfacl-cli --bin rgfacl")
    if args.threads is not None:
        # Read by rayon when its pool starts: at the first train() here, in the child's env there.
        os.environ["RAYON_NUM_THREADS"] = str(args.threads)
    kwargs = dict(algo="rgfacl", game=2, episodes=args.episodes, trials=args.trials, seed=1)
    cmd = [str(args.binary), "train", "--algo", "rgfacl", "--game", "2", "--episodes",
           str(args.episodes), "--trials", str(args.trials), "--seed", "1", "--json", "--quiet"]

    with tempfile.TemporaryDirectory(prefix="bench_train_") as tmp:
        binary_out = os.path.join(tmp, "binary")
        python_out = os.path.join(tmp, "python")

        def run_binary() -> str:
            return subprocess.run(cmd + ["--out", binary_out], check=True, capture_output=True,
                                  text=True).stdout

        expected = json.loads(run_binary())
        got = rgfacl.train(**kwargs)
        assert {k: got[k] for k in expected} == expected, "Python and binary results differ"

        t_py, t_py_out, t_bin = best_of(
            [lambda: rgfacl.train(**kwargs), lambda: rgfacl.train(**kwargs, out=python_out),
             run_binary], args.repeats)

    print(f"rgfacl.train(algo='rgfacl', game=2, episodes={args.episodes}, trials={args.trials}, "
          f"seed=1) vs {' '.join(cmd)} --out TMP")
    threads = os.environ.get("RAYON_NUM_THREADS", f"{os.cpu_count()} (one per CPU)")
    print(f"best of {args.repeats}, wall clock, {os.cpu_count()} CPUs, rayon threads {threads}; "
          "results checked equal")
    rows = [
        ("python rgfacl.train (no files)", t_py),
        ("python rgfacl.train(out=TMP)", t_py_out),
        ("binary rgfacl train --out TMP", t_bin),
    ]
    for name, t in rows:
        print(f"  {name:34s} {t:8.3f} s   python/binary ratio {t / t_bin:6.3f}" if "python" in name
              else f"  {name:34s} {t:8.3f} s")


if __name__ == "__main__":
    main()
