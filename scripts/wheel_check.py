"""The wheel test's two halves (run by scripts/wheel_test.sh).

    python scripts/wheel_check.py contents WHEEL [PACKAGE_DIR]
        The wheel holds every file of the package source (default python/rgfacl: each .py,
        .pyi and py.typed) and exactly one extension module rgfacl/_core.abi3.so (.pyd on
        Windows), listed in its RECORD, and is tagged cp39-abi3. Exit 1 with one line per
        problem otherwise.
    python scripts/wheel_check.py sdist SDIST
        The source archive (maturin sdist) holds what building the wheel from it needs: the
        workspace's Cargo.toml and Cargo.lock, pyproject.toml, every crate's Cargo.toml and
        src/**/*.rs, and the package files.
    python scripts/wheel_check.py smoke
        In a venv where only the wheel is installed: import every public module, play, a
        2-trial train, gym.make and check_env, FuzzyActorCritic for a few episodes.
"""

from __future__ import annotations

import sys
import zipfile
from pathlib import Path, PurePosixPath

PACKAGE_FILES = ("*.py", "*.pyi", "py.typed")


def contents_problems(wheel: Path, package_dir: Path) -> list[str]:
    """What the wheel lacks, as sentences; empty when it is complete."""
    problems = []
    if "-cp39-abi3-" not in wheel.name:
        problems.append(f"{wheel.name} is not tagged cp39-abi3 (one wheel for CPython >= 3.9)")
    with zipfile.ZipFile(wheel) as z:
        names = set(z.namelist())
        records = [n for n in names if n.endswith(".dist-info/RECORD")]
        recorded = set()
        if len(records) != 1:
            problems.append(f"{wheel.name} has {len(records)} RECORD files, expected 1")
        else:
            recorded = {line.split(",")[0] for line in z.read(records[0]).decode().splitlines() if line}
    top = package_dir.name
    expected = sorted(
        str(PurePosixPath(top, *p.relative_to(package_dir).parts))
        for pattern in PACKAGE_FILES
        for p in package_dir.rglob(pattern)
        if "__pycache__" not in p.parts
    )
    if not expected:
        problems.append(f"{package_dir} holds no package files")
    for name in expected:
        if name not in names:
            problems.append(f"missing module file {name}")
        elif name not in recorded:
            problems.append(f"{name} is not listed in RECORD")
    extensions = [n for n in names if PurePosixPath(n).parent == PurePosixPath(top)
                  and PurePosixPath(n).name.startswith("_core.") and n.endswith((".so", ".pyd"))]
    if not extensions:
        problems.append(f"missing the extension module {top}/_core.abi3.so")
    elif len(extensions) > 1:
        problems.append(f"several extension modules: {sorted(extensions)}")
    elif not extensions[0].endswith((".abi3.so", ".pyd")):
        problems.append(f"the extension {extensions[0]} is not an abi3 module")
    return problems


def sdist_problems(sdist: Path, root: Path) -> list[str]:
    """What the source archive lacks to build the wheel: the workspace manifests, the lock file,
    pyproject.toml, README.md, every source file of the crates and every file of the package."""
    import tarfile

    with tarfile.open(sdist) as t:
        names = {PurePosixPath(*PurePosixPath(n).parts[1:]).as_posix() for n in t.getnames()}
    wanted = ["Cargo.toml", "Cargo.lock", "pyproject.toml", "README.md"]
    for crate in sorted((root / "crates").iterdir()):
        wanted.append(f"crates/{crate.name}/Cargo.toml")
        wanted += [p.relative_to(root).as_posix() for p in sorted((crate / "src").rglob("*.rs"))]
    package = root / "python" / "rgfacl"
    wanted += [p.relative_to(root).as_posix() for pattern in PACKAGE_FILES for p in package.rglob(pattern)
               if "__pycache__" not in p.parts]
    return [f"missing {w}" for w in wanted if w not in names]


def smoke() -> None:
    import importlib
    import os
    import sysconfig

    import gymnasium as gym
    import numpy as np
    from gymnasium.utils.env_checker import check_env

    import rgfacl

    site = Path(sysconfig.get_paths()["purelib"]).resolve()
    where = Path(rgfacl.__file__).resolve()
    assert site in where.parents, f"rgfacl imported from {where}, not from the venv ({site})"
    assert rgfacl._core.__file__.endswith(".abi3.so"), rgfacl._core.__file__
    for name in ("agent", "envs", "envs.pursuit_evasion", "envs.vector", "figures", "plot", "stats"):
        importlib.import_module(f"rgfacl.{name}")
    print(f"rgfacl {rgfacl.__version__} from {where.parent}; extension {Path(rgfacl._core.__file__).name}")

    game = rgfacl.play(game=2, evader_start=(-9, 7))
    assert game["path"]["t"].shape == (game["steps"] + 1,)
    print(f"play: game 2 from (-9, 7): captured {game['captured']} after {game['steps']} steps")

    res = rgfacl.train(algo="rgfacl", game=2, trials=2, seed=1)
    assert len(res["controllers"]) == 2 and res["curves"]["rgfacl"]["capture_time"].shape[0] == 2
    row = res["rows"][0]
    print(f"train: 2 trials, {res['episodes']} episodes; capture rate from {row['start']}: {row['capture_rate']}")

    env = gym.make(rgfacl.ENV_ID, game=2)
    check_env(env.unwrapped, skip_render_check=True)
    obs, _ = env.reset(seed=0)
    obs, reward, *_ = env.step(env.action_space.sample())
    assert obs.shape == (2,) and np.isfinite(reward)
    env.close()
    print("gym.make + check_env: ok")

    agent = rgfacl.FuzzyActorCritic(gym.make(rgfacl.ENV_ID, game=2, max_steps=200), n_mfs=3, seed=1)
    agent.learn(total_episodes=3)
    action, _ = agent.predict(obs)
    assert agent.num_episodes == 3 and np.shape(action) == (1,)
    print(f"FuzzyActorCritic: {agent.num_episodes} episodes; predict -> {action}")
    print(f"smoke test passed (PATH={os.environ.get('PATH')})")


def main(argv: list[str]) -> int:
    if len(argv) >= 2 and argv[0] == "contents":
        wheel = Path(argv[1])
        package_dir = Path(argv[2]) if len(argv) > 2 else Path(__file__).resolve().parents[1] / "python" / "rgfacl"
        problems = contents_problems(wheel, package_dir)
        for p in problems:
            print(f"error: {wheel.name}: {p}", file=sys.stderr)
        if not problems:
            print(f"{wheel.name}: every module file of {package_dir.name}/ and the extension are there")
        return 1 if problems else 0
    if len(argv) == 2 and argv[0] == "sdist":
        sdist = Path(argv[1])
        problems = sdist_problems(sdist, Path(__file__).resolve().parents[1])
        for p in problems:
            print(f"error: {sdist.name}: {p}", file=sys.stderr)
        if not problems:
            print(f"{sdist.name}: the workspace, every crate source and the package are there")
        return 1 if problems else 0
    if argv == ["smoke"]:
        smoke()
        return 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
