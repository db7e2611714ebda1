"""Time ``rgfacl.sweep`` (not part of the tests):

1. the local backend on 1 and on 2 threads (``RAYON_NUM_THREADS``; each run in a fresh Python
   process, since rayon's pool is sized once per process): points per second and the speed-up;
2. the Ray backend (a local Ray with 2 CPUs, started before the clock, one task per trial on one
   core each) against the local backend on 2 threads, on the same grid: Ray's overhead in %,
   with the default batching of trials into tasks (``trials_per_task=None``) and with one trial
   per task.

Every run writes a fresh temporary folder; the rows of every run are checked to be the same
bytes. Each figure is the best of R wall-clock runs, the variants run in turn within each repeat
so that a slow spell of a shared machine does not favour one. Run from the repository root, Ray
in ``.venv-ray`` (scripts/python_tests.sh makes it), the rest anywhere ``rgfacl`` is installed:

    .venv-ray/bin/python python/benchmarks/bench_sweep.py [--repeats R] [--points P]
        [--episodes E] [--trials T] [--no-ray] [--ray-niceness N]

The default grid: game 2, RGFACL, P points over ``learner.gamma``, E episodes of 3000 steps,
T trials, 4 validation starts (about a second or more per point on one core of this machine).
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import rgfacl


def grid_text(points: int, episodes: int, trials: int) -> str:
    gammas = ", ".join(f"{0.6 + 0.35 * i / max(points - 1, 1):.4f}" for i in range(points))
    return (
        "[sweep]\ngame = 2\nalgorithms = [\"rgfacl\"]\n"
        f"episodes = {episodes}\nsteps = 3000\ntrials = {trials}\nvalidation_starts = 4\n"
        f"[grid]\n\"learner.gamma\" = [{gammas}]\n"
    )


CHILD = """
import sys, time, rgfacl
grid, out = sys.argv[1], sys.argv[2]
t0 = time.perf_counter()
rgfacl.sweep(open(grid).read(), out)
print(time.perf_counter() - t0)
"""


CPU: dict[str, float] = {}


def local_in_child(grid: Path, out: Path, threads: int) -> float:
    env = dict(os.environ, RAYON_NUM_THREADS=str(threads))
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    r = subprocess.run([sys.executable, "-c", CHILD, str(grid), str(out)], env=env,
                       capture_output=True, text=True, check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    wall = float(r.stdout.strip().splitlines()[-1])
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    # CPU seconds per wall second of the child (its Python start-up included in the CPU): near
    # the thread count on an idle machine, lower when other work shares the cores.
    CPU[f"{threads}"] = max(CPU.get(f"{threads}", 0.0), cpu / wall)
    return wall


def ray_run(grid: Path, out: Path, trials_per_task: int | None) -> float:
    t0 = time.perf_counter()
    rgfacl.sweep(grid.read_text(), out, backend="ray", trials_per_task=trials_per_task)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--points", type=int, default=6)
    ap.add_argument("--episodes", type=int, default=200)
    ap.add_argument("--trials", type=int, default=16)
    ap.add_argument("--no-ray", action="store_true")
    ap.add_argument("--ray-niceness", type=int, default=0,
                    help="the Ray workers' niceness (Ray's own default is 15; 0, the default "
                         "here, gives them the local backend's priority)")
    a = ap.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="rgfacl-bench-sweep-"))
    grid = tmp / "grid.toml"
    grid.write_text(grid_text(a.points, a.episodes, a.trials))
    ray = None
    if not a.no_ray:
        try:
            import ray as ray_mod

            ray = ray_mod
        except ImportError:
            print(f"note: Ray is not installed ({rgfacl._sweep.RAY_INSTALL_HINT}); Ray part skipped")
    if ray is not None:
        # Ray starts its workers at niceness 15, below this process and the local backend's
        # threads (niceness 0): on a shared machine the other load then takes their share and
        # the figure measures priority, not overhead. Read by the raylet that ray.init starts.
        os.environ["RAY_worker_niceness"] = str(a.ray_niceness)
        t0 = time.perf_counter()
        ray.init(num_cpus=2, log_to_driver=False, include_dashboard=False)
        print(f"ray.init(num_cpus=2), workers at niceness {a.ray_niceness}: "
              f"{time.perf_counter() - t0:.1f} s (not counted below)")
    times: dict[str, list[float]] = {"1 thread": [], "2 threads": [], "ray (2 CPUs)": [],
                                     "ray, 1 trial/task": []}
    reference: bytes | None = None
    for r in range(a.repeats):
        for name in times:
            if name.startswith("ray") and ray is None:
                continue
            out = tmp / f"{name.replace(' ', '_')}-{r}"
            if name == "1 thread":
                t = local_in_child(grid, out, 1)
            elif name == "2 threads":
                t = local_in_child(grid, out, 2)
            elif name == "ray (2 CPUs)":
                t = ray_run(grid, out, None)
            else:
                t = ray_run(grid, out, 1)
            times[name].append(t)
            rows = (out / "rows.json").read_bytes()
            if reference is None:
                reference = rows
            assert rows == reference, f"{name}: rows differ"
    n = a.points
    print(f"grid: game 2, rgfacl, {n} points x {a.trials} trials x {a.episodes} episodes "
          f"(3000 steps); best of {a.repeats}; all rows identical")
    best = {k: min(v) for k, v in times.items() if v}
    for k, t in best.items():
        busy = CPU.get(k.split()[0])
        note = "" if busy is None else f"  (best CPU use {busy:.2f} cores)"
        print(f"  {k:>17}: {t:7.2f} s  {n / t:6.3f} points/s  ({t / n:.2f} s per point){note}")
    print(f"  speed-up 2 threads / 1 thread: {best['1 thread'] / best['2 threads']:.2f}x (goal >= 1.8x)")
    if "ray (2 CPUs)" in best:
        over = 100 * (best["ray (2 CPUs)"] / best["2 threads"] - 1)
        one = 100 * (best["ray, 1 trial/task"] / best["2 threads"] - 1)
        print(f"  Ray overhead against local on 2 threads: {over:+.1f} % (goal within 10 %); "
              f"with one trial per task: {one:+.1f} %")
    if ray is not None:
        ray.shutdown()
    shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
