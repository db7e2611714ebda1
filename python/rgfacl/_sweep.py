"""``rgfacl.sweep``: ``rgfacl sweep`` from Python, on this machine or on a Ray cluster.

Both backends run the same Rust code (:mod:`rgfacl._core`'s ``sweep_*`` functions, the bindings
of ``pe_sim::experiment::sweep``) and write the same output folder, byte for byte; see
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
from rgfacl._play import _toml_path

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


def _point_task(resolved: str, index: int, threads: int | None) -> str:
    """One Ray task: one point of the resolved grid, its ``points/NNNN.json`` text."""
    return _core.sweep_point(resolved, index, threads)


def _run_ray(
    resolved: str,
    out: str,
    pending: list[int],
    address: str | None,
    num_cpus: int | None,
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
        # One point per task, on one core: Ray spreads the points over the cluster's CPUs.
        # Ray retries a task whose worker dies (max_retries); the point is a function of the
        # resolved grid and its index alone, so a retry gives the same bytes.
        task = ray.remote(num_cpus=1, max_retries=3)(_point_task)
        refs = {task.remote(resolved, i, 1): i for i in pending}
        seen: set[int] = set()
        waiting = list(refs)
        while waiting:
            ready, waiting = ray.wait(waiting, num_returns=1)
            for ref in ready:
                index = _core.sweep_save(resolved, out, ray.get(ref))
                if index != refs[ref] or index in seen:
                    raise RuntimeError(f"Ray returned point {index} for task of point {refs[ref]}")
                seen.add(index)
                if progress:
                    print(f"rgfacl sweep (ray): {len(seen)}/{len(pending)} points run",
                          file=sys.stderr, flush=True)
        if seen != set(pending):
            raise RuntimeError(f"Ray lost points {sorted(set(pending) - seen)}")
    finally:
        if started:
            ray.shutdown()


def sweep(
    grid: str | PathLike[str],
    out: str | PathLike[str] | None = None,
    *,
    trials: int | None = None,
    seed: int | None = None,
    resume: bool = False,
    backend: Backend = "local",
    address: str | None = None,
    num_cpus: int | None = None,
    progress: bool = False,
) -> list[dict[str, Any]]:
    """Run a sweep, as ``rgfacl sweep --grid GRID --out OUT [--trials N] [--seed S] [--resume]``,
    and return its rows (``rows.json``): one flat dict per (point, method, start set), so
    ``pandas.DataFrame(rgfacl.sweep(...))`` is the table.

    Parameters
    ----------
    grid
        The grid file (an ``os.PathLike``, or a one-line ``str`` ending in ``.toml``) or its TOML
        text (a relative ``base = FILE`` is then read from the working folder).
    out
        The output folder (``grid.toml``, ``points/``, ``rows.json``, ``rows.csv``,
        ``games.csv``); ``None``: a temporary folder, removed afterwards.
    trials, seed
        Instead of the grid's.
    resume
        Continue the sweep already in ``out``, skipping the points on disk.
    backend
        ``"local"``: every point here, points and trials on all cores (the Rust runner of the
        binary). ``"ray"``: one Ray task per point, each calling the same Rust runner in a worker
        (needs ``pip install 'rgfacl[ray]'``, and ``rgfacl`` installed on the workers); the rows
        are the local backend's, byte for byte.
    address
        Ray only: the cluster to join; ``None`` joins ``RAY_ADDRESS`` if set, else starts a local
        Ray with ``num_cpus`` CPUs (all by default). A Ray already initialised is used as is.
    progress
        One line on ``sys.stderr`` per finished point.
    """
    if backend not in ("local", "ray"):
        raise ValueError(f"backend must be 'local' or 'ray', got {backend!r}")
    if address is not None and backend != "ray":
        raise ValueError("address is for backend='ray' only")
    if num_cpus is not None and (not isinstance(num_cpus, int) or num_cpus < 1):
        raise ValueError(f"num_cpus must be a whole number >= 1, got {num_cpus!r}")
    if out is None and resume:
        raise ValueError("resume=True needs the out folder of the sweep to resume")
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
            text = _core.sweep_run(resolved, folder, resume, progress)
        else:
            pending = _core.sweep_prepare(resolved, folder, resume)
            _run_ray(resolved, folder, pending, address, num_cpus, progress)
            text = _core.sweep_assemble(resolved, folder)
        rows: list[dict[str, Any]] = json.loads(text)
        return rows
    finally:
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)
