"""The package's structure: no import cycle between the modules of python/rgfacl; and
scripts/extras.py, which reads the pins of the test environments from pyproject.toml.

Every module of the package is parsed with ``ast`` (nothing is imported), and each of its
imports of the package (``import rgfacl.x``, ``from rgfacl.x import y``, relative imports; at
module level or inside a function) becomes an edge of a graph; that graph must have no cycle.
``from rgfacl.p import name`` points at the submodule ``rgfacl.p.name`` when there is one, else
at ``rgfacl.p`` itself. A package's ``__init__`` that a submodule's import runs first is not an
edge (it would make every submodule a cycle with its package).
"""

from __future__ import annotations

import ast
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PACKAGE_DIR = ROOT / "python" / "rgfacl"
EXTRAS = ROOT / "scripts" / "extras.py"
PACKAGE = PACKAGE_DIR.name


def modules(package_dir: Path = PACKAGE_DIR) -> dict[str, Path]:
    """Every ``.py`` file of the package by dotted module name (a package by its name), and the
    stub (``.pyi``) of an extension module that has no ``.py`` (``rgfacl._core``)."""
    out = {}
    paths = sorted(package_dir.rglob("*.py"))
    paths += [p for p in sorted(package_dir.rglob("*.pyi")) if p.with_suffix(".py") not in paths]
    for path in paths:
        parts = [package_dir.name, *path.relative_to(package_dir).with_suffix("").parts]
        if parts[-1] == "__init__":
            parts.pop()
        out[".".join(parts)] = path
    return out


def import_graph(package_dir: Path = PACKAGE_DIR) -> dict[str, set[str]]:
    """Each module's imports of the package's own modules."""
    mods = modules(package_dir)
    root = package_dir.name
    graph: dict[str, set[str]] = {name: set() for name in mods}
    for name, path in mods.items():
        is_package = path.name == "__init__.py"
        here = name if is_package else name.rpartition(".")[0]

        def target(dotted: str) -> str | None:
            while dotted and dotted not in mods:  # rgfacl.x.name -> rgfacl.x
                dotted = dotted.rpartition(".")[0]
            return dotted or None

        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
            found: list[str] = []
            if isinstance(node, ast.Import):
                found += [a.name for a in node.names if a.name.split(".")[0] == root]
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base_parts = here.split(".")
                    base_parts = base_parts[: len(base_parts) - (node.level - 1)]
                    base = ".".join(base_parts + ([node.module] if node.module else []))
                else:
                    base = node.module or ""
                if base.split(".")[0] != root:
                    continue
                for alias in node.names:
                    sub = f"{base}.{alias.name}"
                    found.append(sub if sub in mods else base)
            for dotted in found:
                t = target(dotted)
                if t is not None and t != name:
                    graph[name].add(t)
    return graph


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One cycle of the graph as a list of nodes (first = last), or ``None``."""
    state: dict[str, int] = {}  # 1: on the current path, 2: done
    stack: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        stack.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                return stack[stack.index(nxt):] + [nxt]
            if nxt not in state:
                cycle = visit(nxt)
                if cycle:
                    return cycle
        stack.pop()
        state[node] = 2
        return None

    for node in sorted(graph):
        if node not in state:
            cycle = visit(node)
            if cycle:
                return cycle
    return None


def test_the_graph_sees_the_package() -> None:
    graph = import_graph()
    assert {PACKAGE, f"{PACKAGE}._play", f"{PACKAGE}._train", f"{PACKAGE}.envs",
            f"{PACKAGE}.envs.pursuit_evasion"} <= set(graph)
    # Known edges, module-level and inside a function, absolute and to a submodule by name.
    assert f"{PACKAGE}._train" in graph[f"{PACKAGE}._play"]  # play() imports run_config
    assert f"{PACKAGE}._play" in graph[f"{PACKAGE}"]
    assert f"{PACKAGE}.envs._common" in graph[f"{PACKAGE}.envs.pursuit_evasion"]


def test_the_cycle_finder_finds_cycles() -> None:
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": set()}) is None


def test_relative_and_function_level_imports_are_edges(tmp_path: Path) -> None:
    pkg = tmp_path / "pkg"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "a.py").write_text("from . import b\n")
    (pkg / "b.py").write_text("def f():\n    from .sub.c import g\n")
    (pkg / "sub" / "__init__.py").write_text("")
    (pkg / "sub" / "c.py").write_text("def g():\n    from ..a import x\n")
    graph = import_graph(pkg)
    assert graph["pkg.a"] == {"pkg.b"} and graph["pkg.b"] == {"pkg.sub.c"}
    assert graph["pkg.sub.c"] == {"pkg.a"}
    assert find_cycle(graph) == ["pkg.a", "pkg.b", "pkg.sub.c", "pkg.a"]


def test_no_import_cycle_in_the_package() -> None:
    cycle = find_cycle(import_graph())
    assert cycle is None, "import cycle: " + " -> ".join(cycle or [])


def _extras(*names: str, reader: str | None = None) -> list[str]:
    env = {k: v for k, v in os.environ.items() if k != "RGFACL_EXTRAS_READER"}
    if reader:
        env["RGFACL_EXTRAS_READER"] = reader
    out = subprocess.run([sys.executable, str(EXTRAS), *names], capture_output=True, text=True,
                         env=env, check=True)
    return out.stdout.splitlines()


def test_the_extras_script_prints_the_pins_of_pyproject() -> None:
    """scripts/extras.py (what the test venvs get): self-references expanded, each line once,
    the same lines from its fallback reader (Pythons without tomllib) as from tomllib."""
    tomllib = pytest.importorskip("tomllib")
    data = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    table = data["project"]["optional-dependencies"]
    test = _extras("build-system", "test")
    assert test[0] == data["build-system"]["requires"][0] and test[0].startswith("maturin")
    assert not any(line.startswith("rgfacl") for line in test) and len(test) == len(set(test))
    for extra in ("pytest", "pettingzoo", "plot", "docs"):
        assert set(table[extra]) <= set(test)
    names = {re.split(r"[<>=!~ \[]", line)[0] for line in test}
    assert {"pytest", "mpmath", "gmpy2", "moviepy", "pdoc", "nbconvert", "maturin"} <= names
    assert "fuzzylite" not in " ".join(test)  # numpy<2: its own venv
    for extra in [*table, "build-system"]:
        assert _extras(extra, reader="fallback") == _extras(extra), extra
    bad = subprocess.run([sys.executable, str(EXTRAS), "no-such-extra"], capture_output=True,
                         text=True)
    assert bad.returncode == 2 and "no extra 'no-such-extra'" in bad.stderr
