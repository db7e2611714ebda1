"""Build the Python API reference into site/ (git-ignored), with warnings as errors:

    python scripts/api_docs.py [--out site]

pdoc renders the docstrings of ``rgfacl`` and its public submodules (numpy/reST style, maths
through MathJax) into ``site/rgfacl.html`` and beside it; nbconvert renders the notebooks of
examples/ (as committed, not executed) into ``site/notebooks/``; ``site/index.html`` links both.
Needs the built package importable (scripts/python_tests.sh runs this in .venv).

It fails (exit 1, one line per problem) when
- a public module, class, function, method, property or module-level variable has no
  docstring, or a cross-reference role in a docstring names nothing (the checks of
  ``rgfacl._docs``, where they are tested from: python/tests/test_api_docs.py);
- pdoc or nbconvert warns.
"""

from __future__ import annotations

import argparse
import html
import importlib
import shutil
import sys
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = "rgfacl"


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
    parser = argparse.ArgumentParser(prog="scripts/api_docs.py", description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=ROOT / "site", help="output folder (default: site/)")
    args = parser.parse_args(argv)
    import pdoc
    import pdoc.doc
    import pdoc.render

    out: Path = args.out
    problems: list[str] = []
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        # Imported here, so that a warning on importing the package is one of the problems.
        from rgfacl._docs import check, public_modules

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
