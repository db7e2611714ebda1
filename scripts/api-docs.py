"""Build the Python API reference into site/ (git-ignored), with warnings as errors:

    python scripts/api-docs.py [--out site]

pdoc renders the docstrings of ``rgfacl`` and its public submodules (numpy/reST style, maths
through MathJax) into ``site/rgfacl.html`` and beside it; nbconvert renders the notebooks of
examples/ (as committed, not executed) into ``site/notebooks/``; ``site/index.html`` links both.
Needs the built package importable (scripts/python-tests.sh runs this in .venv).

It fails (exit 1, one line per problem) when
- a public module, class, function, method, property or module-level variable has no
  docstring (plain attributes of a class, ``self.x = ...``, are left to the class's docstring);
- a cross-reference role in a docstring (:class:`X`, :func:`X`, :meth:`X`, :mod:`X`, :attr:`X`,
  ...) names nothing: not a documented object seen from the docstring's module and class (as
  pdoc resolves links), nor, for another package (numpy, gymnasium, ...), an importable one;
- pdoc or nbconvert warns.
"""

from __future__ import annotations

import argparse
import html
import importlib
import re
import shutil
import sys
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = "rgfacl"
ROLE = re.compile(r"(?::py)?:(mod|func|data|const|class|meth|attr|exc|obj):`([^`]+)`")


def public_modules() -> list[str]:
    """The package and every submodule none of whose name parts starts with ``_``. (pdoc alone
    would follow only the submodules a package's ``__all__`` names.)"""
    import pkgutil

    pkg = importlib.import_module(PACKAGE)
    names = [PACKAGE]
    for info in pkgutil.walk_packages(pkg.__path__, prefix=f"{PACKAGE}."):
        if not any(part.startswith("_") for part in info.name.split(".")):
            names.append(info.name)
    return names


def _importable(target: str) -> bool:
    parts = target.split(".")
    for i in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:i]))
        except ImportError:
            continue
        try:
            for name in parts[i:]:
                obj = getattr(obj, name)
        except AttributeError:
            return False
        return True
    return False


def check(modules: dict) -> list[str]:
    """The problems of the documented modules (pdoc ``Module`` objects by name)."""
    import pdoc.doc

    problems: list[str] = []

    def resolves(target: str, mod: pdoc.doc.Module, namespace: str) -> bool:
        target = target.strip().lstrip("~").removesuffix("()")
        if "<" in target and target.endswith(">"):  # :role:`text <target>`
            target = target.rsplit("<", 1)[1][:-1].strip()
        candidates = [f"{namespace}.{target}", target] if namespace else [target]
        if any(mod.get(q) is not None for q in candidates):
            return True
        parts = target.split(".")
        for i in range(len(parts), 0, -1):
            name = ".".join(parts[:i])
            if name in modules:
                rest = ".".join(parts[i:])
                return not rest or modules[name].get(rest) is not None
        if parts[0] == PACKAGE or parts[0].startswith("_"):
            return False  # ours, but not documented
        return _importable(target)  # another package's object

    def visit(d: pdoc.doc.Doc, mod: pdoc.doc.Module, namespace: str) -> None:
        where = f"{mod.modulename}.{d.qualname}" if d.qualname else mod.modulename
        if not d.docstring.strip():
            problems.append(f"{where}: no docstring ({d.kind} of the public API)")
        for m in ROLE.finditer(d.docstring):
            if m.group(2).startswith("!"):
                continue
            if not resolves(m.group(2), mod, namespace):
                problems.append(f"{where}: broken cross-reference {m.group(0)}")

    for mod in modules.values():
        visit(mod, mod, "")
        for member in mod.members.values():
            if not member.is_inherited and _public(member.name):
                _visit_tree(member, mod, visit)
    return problems


def _public(name: str) -> bool:
    return not name.startswith("_") or name == "__init__"


def _visit_tree(d, mod, visit) -> None:
    import pdoc.doc

    if isinstance(d, pdoc.doc.Class):
        visit(d, mod, d.qualname)
        for m in d.own_members:
            if not _public(m.name) or (m.name == "__init__" and not m.docstring.strip()):
                continue
            if isinstance(m, pdoc.doc.Variable) and not _is_descriptor(d.obj, m.name):
                continue  # a plain attribute (self.x = ...): its class's docstring covers it
            visit(m, mod, d.qualname)
    else:
        visit(d, mod, d.qualname.rpartition(".")[0])


def _is_descriptor(cls: type, name: str) -> bool:
    """Whether ``cls.name`` is a property or another data descriptor (a pyo3 getter): those
    need their own docstring; plain attributes do not."""
    import inspect

    try:
        attr = inspect.getattr_static(cls, name)
    except AttributeError:
        return False  # set in __init__ only
    return isinstance(attr, property) or inspect.isdatadescriptor(attr)


def render_notebooks(out: Path) -> list[tuple[str, str]]:
    import nbconvert
    import nbformat

    exporter = nbconvert.HTMLExporter(template_name="lab")
    pages = []
    (out / "notebooks").mkdir(parents=True, exist_ok=True)
    for nb_path in sorted((ROOT / "examples").glob("*.ipynb")):
        nb = nbformat.read(nb_path, as_version=4)
        body, _ = exporter.from_notebook_node(nb)
        (out / "notebooks" / f"{nb_path.stem}.html").write_text(body, encoding="utf-8")
        title = next(
            (line.lstrip("# ").strip() for c in nb.cells if c.cell_type == "markdown"
             for line in c.source.splitlines() if line.startswith("#")),
            nb_path.stem,
        )
        pages.append((f"notebooks/{nb_path.stem}.html", title))
    return pages


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="scripts/api-docs.py", description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=ROOT / "site", help="output folder (default: site/)")
    args = parser.parse_args(argv)
    import pdoc
    import pdoc.doc
    import pdoc.render

    out: Path = args.out
    problems: list[str] = []
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        names = public_modules()
        for n in names:  # resolve lazily exported names (module __getattr__) for pdoc
            m = importlib.import_module(n)
            for name in getattr(m, "__all__", []):
                getattr(m, name)
        modules = {n: pdoc.doc.Module.from_name(n) for n in names}
        problems += check(modules)
        if out.exists():
            shutil.rmtree(out)
        pdoc.render.configure(docformat="numpy", math=True, show_source=False, search=True,
                              footer_text=f"{PACKAGE} API reference (pdoc)")
        pdoc.pdoc(*names, output_directory=out)
        notebooks = render_notebooks(out)
    problems += [f"warning: {w.filename}:{w.lineno}: {w.message}" for w in caught]
    if problems:
        for p in problems:
            print(f"error: {p}", file=sys.stderr)
        print(f"error: the API reference has {len(problems)} problem(s); {out} is incomplete", file=sys.stderr)
        return 1
    (out / "index.html").write_text(
        "<!doctype html>\n<meta charset=\"utf-8\">\n<title>rgfacl: Python API reference</title>\n"
        "<h1>rgfacl: Python API reference</h1>\n<h2>Modules</h2>\n<ul>\n"
        + "\n".join(f'<li><a href="{n.replace(".", "/")}.html">{n}</a></li>' for n in names)
        + "\n</ul>\n<h2>Notebooks (as committed, not executed)</h2>\n<ul>\n"
        + "\n".join(f'<li><a href="{h}">{html.escape(t)}</a></li>' for h, t in notebooks)
        + "\n</ul>\n",
        encoding="utf-8",
    )
    print(f"API reference: {len(names)} modules and {len(notebooks)} notebooks in {out}/ "
          f"(open {out / 'index.html'})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
