"""rgfacl.sweep(backend="ray"): Ray tasks of one trial (or a few), each trial recorded in the same run
folder as a local sweep, so the folder has the local backend's bytes (and the binary's, where it
is built); and on a multi-node cluster on this machine (``ray.cluster_utils.Cluster``: a head
with no CPUs and two one-CPU worker nodes, joined by address):

(a) a worker node removed mid-sweep: the sweep completes with the local bytes, and with retries
    switched off (``max_retries=0``) it fails, keeping the finished trials;
(b) the driver killed (SIGKILL) mid-sweep, then resumed on a fresh cluster: the trials it had
    recorded are not run again, and the bytes are the local ones;
(c) joining by address: ``address=`` in (a), ``RAY_ADDRESS`` in (b).

Runs in the separate environment .venv-ray (scripts/python_tests.sh); skipped where Ray is not
importable, unless RGFACL_REQUIRE_RAY=1."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

import rgfacl
from rgfacl import _core

if os.environ.get("RGFACL_REQUIRE_RAY") == "1":
    import ray
    from ray.cluster_utils import Cluster
else:
    ray = pytest.importorskip("ray", reason="Ray is not installed (see scripts/python_tests.sh)")
    from ray.cluster_utils import Cluster

from test_sweep import GRID, cli_sweep, same_files  # noqa: E402

# Trials long enough that a node or the driver can be lost while some are in flight: 4 points x
# 1 learner x 3 trials of up to 1200 x 3000 steps, about 0.2 s each on one core here (the 12 in
# 1.2 s on 2 threads; captures end most episodes early).
SLOW_GRID = """[sweep]
game = 2
algorithms = ["rgfacl"]
episodes = 1200
steps = 3000
trials = 3
validation_starts = 2

[grid]
"learner.gamma" = [0.8, 0.9]
"learner.sigma_n.value" = [0.3, 0.5]
"""
SLOW_TRIALS = 12


def partial(out: Path) -> list[str]:
    """The trial files recorded in ``out/.partial``."""
    d = out / ".partial"
    if not d.is_dir():
        return []
    return sorted(p.name for p in d.iterdir() if p.suffix == ".json" and not p.name.startswith("."))


def wait_for(cond: Any, what: str, timeout: float = 240.0) -> None:
    t0 = time.monotonic()
    while not cond():
        if time.monotonic() - t0 > timeout:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.02)


@pytest.fixture(scope="module")
def slow_local(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("slow") / "local"
    rgfacl.sweep(SLOW_GRID, out)
    return out


def two_worker_cluster() -> tuple[Any, list[Any]]:
    """A head node with no CPUs (so every task runs on a worker node) and two one-CPU workers."""
    cluster = Cluster(initialize_head=True, head_node_args={"num_cpus": 0,
                                                            "include_dashboard": False})
    workers = [cluster.add_node(num_cpus=1) for _ in range(2)]
    cluster.wait_for_nodes()
    return cluster, workers


@pytest.fixture
def cluster() -> Iterator[tuple[Any, list[Any]]]:
    c, workers = two_worker_cluster()
    try:
        yield c, workers
    finally:
        if ray.is_initialized():
            ray.shutdown()
        c.shutdown()


@pytest.fixture(scope="module")
def local_ray() -> Iterator[None]:
    ray.init(num_cpus=2, log_to_driver=False, include_dashboard=False)
    yield
    ray.shutdown()


def test_ray_rows_are_the_local_backends_and_the_binarys(local_ray: None, tmp_path: Path) -> None:
    rows_ray = rgfacl.sweep(GRID, tmp_path / "ray", backend="ray")
    rows_local = rgfacl.sweep(GRID, tmp_path / "local")
    assert rows_ray == rows_local
    same_files(tmp_path / "ray", tmp_path / "local")
    try:
        cli_sweep(tmp_path / "cli")
    except pytest.skip.Exception:
        return
    same_files(tmp_path / "ray", tmp_path / "cli")


def test_ray_tasks_of_several_trials_give_the_same_bytes(local_ray: None, tmp_path: Path) -> None:
    rows = rgfacl.sweep(GRID, tmp_path / "ray", backend="ray", trials_per_task=3)
    assert rows == rgfacl.sweep(GRID, tmp_path / "local")
    same_files(tmp_path / "ray", tmp_path / "local")


def test_ray_resumes_a_local_folder_without_rerunning_a_trial(local_ray: None,
                                                              tmp_path: Path) -> None:
    full: list[dict[str, Any]] = rgfacl.sweep(GRID, tmp_path / "full")
    part = tmp_path / "part"
    resolved = rgfacl._sweep.plan(GRID)[0]
    todo = _core.sweep_open(resolved, part)
    for key in todo[:7]:
        _core.sweep_store(resolved, part, *key, _core.sweep_trials(resolved, [key])[0])
    kept = {name: (part / ".partial" / name).stat().st_mtime_ns for name in partial(part)}
    assert len(kept) == 7
    assert _core.sweep_open(resolved, part, resume=True) == todo[7:]
    # Record the mtimes of the kept files just before the rows are written: a trial run again
    # would rewrite its file first.
    real_run = _core.sweep_run

    def checked_run(*args: Any) -> str:
        for name, t in kept.items():
            assert (part / ".partial" / name).stat().st_mtime_ns == t, f"{name} was run again"
        return real_run(*args)

    rgfacl._sweep._core.sweep_run = checked_run  # type: ignore[attr-defined]
    try:
        assert rgfacl.sweep(GRID, part, backend="ray", resume=True) == full
    finally:
        rgfacl._sweep._core.sweep_run = real_run  # type: ignore[attr-defined]
    same_files(tmp_path / "full", part)


def test_ray_started_by_sweep_itself(tmp_path: Path) -> None:
    # No Ray running: address=None starts a local one (and shuts it down after).
    if ray.is_initialized():
        ray.shutdown()
    rows = rgfacl.sweep(GRID, tmp_path / "own", backend="ray", num_cpus=2, trials=1)
    assert not ray.is_initialized()
    assert rows == rgfacl.sweep(GRID, trials=1)


def remove_a_worker_when_trials_arrive(cluster: Any, worker: Any, out: Path) -> threading.Thread:
    """Remove ``worker`` once the driver has recorded a trial, while others are in flight."""
    def go() -> None:
        wait_for(lambda: len(partial(out)) >= 1, "the first trial")
        time.sleep(0.15)  # inside the worker's next trial (each takes about 0.2 s; 10 or more to go)
        cluster.remove_node(worker)

    t = threading.Thread(target=go, daemon=True)
    t.start()
    return t


def test_a_lost_worker_node_is_retried_and_gives_the_local_bytes(
        cluster: tuple[Any, list[Any]], slow_local: Path, tmp_path: Path) -> None:
    c, workers = cluster
    out = tmp_path / "ray"
    t = remove_a_worker_when_trials_arrive(c, workers[0], out)
    t0 = time.monotonic()
    rows = rgfacl.sweep(SLOW_GRID, out, backend="ray", address=c.address)
    print(f"\nsweep with a node lost: {time.monotonic() - t0:.1f} s")
    t.join(timeout=60)
    assert not t.is_alive()
    ray.init(address=c.address, log_to_driver=False)
    alive = [n for n in ray.nodes() if n["Alive"]]
    assert len(alive) == 2, "the head and one worker are left"
    assert len(rows) == 4 * 2 * 2
    same_files(slow_local, out)


def test_without_retries_a_lost_node_fails_the_sweep_and_keeps_its_trials(
        cluster: tuple[Any, list[Any]], tmp_path: Path) -> None:
    c, workers = cluster
    out = tmp_path / "ray"
    t = remove_a_worker_when_trials_arrive(c, workers[0], out)
    with pytest.raises(RuntimeError, match="Ray could not run trial") as e:
        rgfacl.sweep(SLOW_GRID, out, backend="ray", address=c.address, max_retries=0)
    t.join(timeout=60)
    assert "resume=True" in str(e.value)
    assert 1 <= len(partial(out)) < SLOW_TRIALS
    assert not (out / "rows.json").exists()


DRIVER = """
import sys, rgfacl
rgfacl.sweep(sys.argv[1], sys.argv[2], backend="ray")
"""


def test_a_killed_driver_resumes_on_a_fresh_cluster_with_the_same_bytes(
        slow_local: Path, tmp_path: Path) -> None:
    out = tmp_path / "ray"
    grid = tmp_path / "grid.toml"
    grid.write_text(SLOW_GRID)
    c, _ = two_worker_cluster()
    try:
        # (c) The driver joins by RAY_ADDRESS.
        env = dict(os.environ, RAY_ADDRESS=c.address)
        driver = subprocess.Popen([sys.executable, "-c", DRIVER, str(grid), str(out)], env=env,
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            wait_for(lambda: len(partial(out)) >= 2 or driver.poll() is not None,
                     "two recorded trials")
        finally:
            driver.send_signal(signal.SIGKILL)
            driver.wait()
        kept = partial(out)
        assert 2 <= len(kept) < SLOW_TRIALS, kept
        assert not (out / "rows.json").exists()
    finally:
        c.shutdown()
    resolved = rgfacl._sweep.plan(SLOW_GRID)[0]
    left = _core.sweep_open(resolved, out, resume=True)
    assert len(left) == SLOW_TRIALS - len(kept), "the recorded trials are not run again"
    c, _ = two_worker_cluster()
    try:
        rgfacl.sweep(SLOW_GRID, out, backend="ray", address=c.address, resume=True)
    finally:
        if ray.is_initialized():
            ray.shutdown()
        c.shutdown()
    same_files(slow_local, out)
