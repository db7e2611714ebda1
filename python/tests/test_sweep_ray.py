"""rgfacl.sweep(backend="ray"): a local Ray instance gives the local backend's files byte for
byte (and the binary's, where it is built), and resumes a folder the local backend started.
Runs in the separate environment .venv-ray (scripts/python-tests.sh); skipped where Ray is not
importable, unless RGFACL_REQUIRE_RAY=1."""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

import rgfacl

if os.environ.get("RGFACL_REQUIRE_RAY") == "1":
    import ray
else:
    ray = pytest.importorskip("ray", reason="Ray is not installed (see scripts/python-tests.sh)")

from test_sweep import GRID, cli_sweep, same_files  # noqa: E402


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


def test_ray_resumes_a_local_folder_without_running_a_point_twice(local_ray: None,
                                                                    tmp_path: Path) -> None:
    full: list[dict[str, Any]] = rgfacl.sweep(GRID, tmp_path / "full")
    part = tmp_path / "part"
    rgfacl.sweep(GRID, part)
    for f in ("rows.json", "points/0000.json", "points/0002.json"):
        (part / f).unlink()
    kept = {p.name: p.stat().st_mtime_ns for p in (part / "points").iterdir()}
    assert rgfacl.sweep(GRID, part, backend="ray", resume=True) == full
    for name, t in kept.items():
        assert (part / "points" / name).stat().st_mtime_ns == t, f"{name} was run again"
    same_files(tmp_path / "full", part)


def test_ray_started_by_sweep_itself(tmp_path: Path) -> None:
    # No Ray running: address=None starts a local one (and shuts it down after).
    if ray.is_initialized():
        ray.shutdown()
    rows = rgfacl.sweep(GRID, tmp_path / "own", backend="ray", num_cpus=2, trials=1)
    assert not ray.is_initialized()
    assert rows == rgfacl.sweep(GRID, trials=1)
