"""``rgfacl.sweep``: ``rgfacl sweep`` from Python, on this machine or on a Ray cluster.

Both backends run the same Rust code (:mod:`rgfacl._core`'s ``sweep_*`` functions, the bindings
of ``rgfacl_experiment::sweep``) and write the same output folder, byte for byte; see
``docs/sweep.md`` for the grid file, the files and the columns.
"""

from __future__ import annotations

import json
import os
import shutil
import sys
import tempfile
from os import PathLike
from typing import Any, Literal

from rgfacl import _core
from rgfacl._paths import _toml_path

Backend = Literal["local", "ray"]

RAY_INSTALL_HINT = "pip install 'rgfacl[ray]' (or pip install 'ray>=2.9')"


def _grid_text(grid: str | PathLike[str]) -> tuple[str, str | None]:
    path = _toml_path(grid)
    if path is None:
        if not isinstance(grid, str):
            raise TypeError(
                f"grid must be a grid file's path or its TOML text, got {type(grid).__name__}"
            )
        return grid, None
    try:
        with open(path, encoding="utf-8") as f:
            return f.read(), path
    except OSError as e:
        raise ValueError(f"grid: cannot read `{path}`: {e.strerror or e}") from e


def plan(
    grid: str | PathLike[str], trials: int | None = None, seed: int | None = None
) -> tuple[str, int, list[str]]:
    """Resolve a grid (a file's path, or TOML text) as ``rgfacl sweep`` does:
    ``(resolved grid text, number of points, axes)``. Bad keys and values are a ``ValueError``
    here, before anything runs."""
    text, origin = _grid_text(grid)
    return _core.sweep_plan(text, origin, trials, seed)


Trial = tuple[int, str, int]
"""A sweep's trial: ``(point, learner, trial)``."""


MAX_TRIALS_PER_TASK = 8
"""The most trials ``trials_per_task=None`` puts in one Ray task (see :func:`_tasks`)."""


def _trials_task(resolved: str, keys: list[Trial]) -> list[str]:
    """One Ray task: some trials of the resolved grid, one after the other; their trial files'
    JSON texts."""
    return _core.sweep_trials(resolved, keys)


def _tasks(pending: list[Trial], trials_per_task: int | None, cpus: int) -> list[list[Trial]]:
    """``pending`` cut, in order, into the trials of each Ray task.

    ``trials_per_task=None`` chooses ``len(pending) // (4 * cpus)`` trials per task, between 1
    and :data:`MAX_TRIALS_PER_TASK`: at least four tasks per CPU, so the tail of the sweep
    stays balanced, and no more than eight trials lost with a node. Each task costs a few
    milliseconds of Ray's time (see ``docs/sweep.md``), against trials of 50-100 ms in the
    benchmark, so a sweep of many short trials gains from the batching and one of few or long trials runs
    a trial per task."""
    n = trials_per_task or max(1, min(MAX_TRIALS_PER_TASK, len(pending) // (4 * max(cpus, 1))))
    return [pending[i:i + n] for i in range(0, len(pending), n)]


def _which(keys: list[Trial]) -> str:
    if len(keys) == 1:
        p, a, t = keys[0]
        return f"trial {t} of {a} at point {p}"
    return f"the {len(keys)} trials {keys[0]} to {keys[-1]} (point, learner, trial)"


def _run_ray(
    resolved: str,
    out: str,
    pending: list[Trial],
    address: str | None,
    num_cpus: int | None,
    max_retries: int,
    trials_per_task: int | None,
    progress: bool,
) -> None:
    try:
        import ray
    except ImportError as e:
        raise ImportError(f"backend='ray' needs Ray, which is not installed: {RAY_INSTALL_HINT}") from e
    started = False
    if not ray.is_initialized():
        address = address or os.environ.get("RAY_ADDRESS") or None
        if address is not None:
            ray.init(address=address, log_to_driver=False)
        else:
            ray.init(num_cpus=num_cpus or os.cpu_count() or 1, log_to_driver=False)
        started = True
    try:
        # A few trials per task (one by default when trials are few or the cluster is large,
        # see _tasks), on one core: Ray spreads the tasks over the cluster's CPUs. A task whose
        # worker or node dies is retried up to max_retries times (a trial is a function of the
        # resolved grid and its key alone, so a retry gives the same bytes); an exception
        # raised by a trial itself (a diverged learner) is not retried.
        task = ray.remote(num_cpus=1, max_retries=max_retries, retry_exceptions=False)(_trials_task)
        grid_ref = ray.put(resolved)
        cpus = int(ray.cluster_resources().get("CPU", 1))
        refs = {task.remote(grid_ref, keys): keys
                for keys in _tasks(pending, trials_per_task, cpus)}
        waiting = list(refs)
        done = 0
        step = max(1, len(pending) // 100)
        while waiting:
            ready, waiting = ray.wait(waiting, num_returns=1)
            for ref in ready:
                keys = refs[ref]
                try:
                    units = ray.get(ref)
                except ray.exceptions.RayError as e:
                    for r in waiting:
                        ray.cancel(r)
                    raise RuntimeError(
                        f"Ray could not run {_which(keys)} ({type(e).__name__}, after up to "
                        f"{max_retries} retries): the {done} trials that finished are kept in "
                        f"`{out}`; rerun with resume=True to continue. Ray said: "
                        f"{str(e).splitlines()[0]}"
                    ) from None
                if len(units) != len(keys):
                    raise RuntimeError(f"a Ray task returned {len(units)} trials for {len(keys)}")
                for key, unit in zip(keys, units):
                    # Checked against the grid and the key before it is recorded.
                    _core.sweep_store(resolved, out, *key, unit)
                    done += 1
                    if progress and (done % step == 0 or done == len(pending)):
                        print(f"rgfacl sweep (ray): {done}/{len(pending)} trials run",
                              file=sys.stderr, flush=True)
    finally:
        if started:
            ray.shutdown()


def sweep(
    grid: str | PathLike[str],
    out: str | PathLike[str] | None = None,
    *,
    trials: int | None = None,
    seed: int | None = None,
    force: bool = False,
    resume: bool = False,
    backend: Backend = "local",
    address: str | None = None,
    num_cpus: int | None = None,
    max_retries: int = 3,
    trials_per_task: int | None = None,
    progress: bool = False,
) -> list[dict[str, Any]]:
    """Run a sweep, as ``rgfacl sweep --grid GRID --out OUT [--trials N] [--seed S]``
    (``--force``, or ``--resume OUT``), and return its rows (``rows.json``): one flat dict per
    (point, method, start set), so ``pandas.DataFrame(rgfacl.sweep(...))`` is the table.

    Parameters
    ----------
    grid
        The grid file (an ``os.PathLike``, or a one-line ``str`` ending in ``.toml``) or its TOML
        text (a relative ``base = FILE`` is then read from the working folder).
    out
        The run folder (``manifest.json``, ``grid.toml``, ``rows.json``, ``rows.csv``,
        ``games.csv``; ``.partial/`` holds the finished trials until the sweep completes);
        ``None``: a temporary folder, removed afterwards.
    trials, seed
        Instead of the grid's.
    force, resume
        What to do when ``out`` is not empty, as the binary's ``--force`` and ``--resume``:
        by default a folder holding anything but this same sweep is refused; ``force=True``
        clears it first; ``resume=True`` continues the interrupted sweep there from the trials
        it finished (those of unfinished points included), and gives the uninterrupted
        sweep's bytes.
    backend
        ``"local"``: every trial here, on all cores (the Rust runner of the binary). ``"ray"``:
        Ray tasks of a few trials each (``trials_per_task``; one per (point, learner, trial)
        when trials are few), each training its trials with the same Rust code in a worker
        (needs ``pip install 'rgfacl[ray]'``, and ``rgfacl`` installed on the workers); this
        process records each trial in ``out`` as it arrives, then writes the rows as the local
        backend does: the same bytes.
    address
        Ray only: the cluster to join; ``None`` joins ``RAY_ADDRESS`` if set, else starts a local
        Ray with ``num_cpus`` CPUs (all by default). A Ray already initialised is used as is.
    max_retries
        Ray only: how often a trial whose worker or node dies is rerun elsewhere (Ray's
        ``max_retries``; 0 turns retries off, and a lost node then fails the sweep, keeping
        the finished trials for ``resume=True``).
    trials_per_task
        Ray only: how many trials (in sweep order) one task trains, one after the other; each
        is recorded as its task returns, and a lost node costs its tasks in flight. ``None``:
        ``len(trials to run) // (4 * the cluster's CPUs)``, between 1 and 8, so that short
        trials do not pay Ray's few milliseconds per task each (``docs/sweep.md``).
    progress
        Progress lines on ``sys.stderr``.
    """
    if backend not in ("local", "ray"):
        raise ValueError(f"backend must be 'local' or 'ray', got {backend!r}")
    if address is not None and backend != "ray":
        raise ValueError("address is for backend='ray' only")
    if num_cpus is not None and (
        isinstance(num_cpus, bool) or not isinstance(num_cpus, int) or num_cpus < 1
    ):
        raise ValueError(f"num_cpus must be a whole number >= 1, got {num_cpus!r}")
    if isinstance(max_retries, bool) or not isinstance(max_retries, int) or max_retries < 0:
        raise ValueError(f"max_retries must be a whole number >= 0, got {max_retries!r}")
    if trials_per_task is not None and (
        isinstance(trials_per_task, bool) or not isinstance(trials_per_task, int)
        or trials_per_task < 1
    ):
        raise ValueError(f"trials_per_task must be a whole number >= 1, got {trials_per_task!r}")
    if trials_per_task is not None and backend != "ray":
        raise ValueError("trials_per_task is for backend='ray' only")
    if out is None and (resume or force):
        raise ValueError("resume=True and force=True need the out folder of the sweep")
    resolved, _, _ = plan(grid, trials, seed)
    if backend == "ray":
        try:
            import ray  # noqa: F401
        except ImportError as e:
            raise ImportError(
                f"backend='ray' needs Ray, which is not installed: {RAY_INSTALL_HINT}"
            ) from e
    tmp: str | None = None
    if out is None:
        tmp = folder = tempfile.mkdtemp(prefix="rgfacl-sweep-")
    else:
        folder = os.fspath(out)
    try:
        if backend == "local":
            text = _core.sweep_run(resolved, folder, force, resume, progress)
        else:
            pending = _core.sweep_open(resolved, folder, force, resume)
            _run_ray(resolved, folder, pending, address, num_cpus, max_retries, trials_per_task,
                     progress)
            # Every trial is recorded now: this trains nothing, it evaluates and writes.
            text = _core.sweep_run(resolved, folder, False, True, False)
        rows: list[dict[str, Any]] = json.loads(text)
        return rows
    finally:
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)
