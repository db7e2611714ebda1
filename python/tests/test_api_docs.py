"""The API reference's checks (rgfacl._docs, run by scripts/api_docs.py): a public name without a
docstring and a cross-reference that names nothing are problems; the package itself has none."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from rgfacl import _docs as api

pdoc_doc = pytest.importorskip("pdoc.doc")


def test_checker_flags_missing_docstrings_and_broken_references(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    (tmp_path / "fakemod_api.py").write_text(
        '"""A module: see :func:`good`, :class:`Thing`, :meth:`Thing.run`, :mod:`numpy`\n'
        'and :func:`numpy.linalg.norm`; but :func:`gone` and :class:`numpy.NoSuchThing`."""\n'
        "def good() -> None:\n"
        '    """Documented; :attr:`Thing.size` resolves, :meth:`run` from here does not."""\n'
        "def bare() -> None:\n"
        "    pass\n"
        "class Thing:\n"
        '    """A class; :meth:`run` resolves inside it."""\n'
        "    def __init__(self) -> None:\n"
        "        self.plain = 1\n"
        "    @property\n"
        "    def size(self) -> int:\n"
        "        return 1\n"
        "    def run(self) -> None:\n"
        '        """Runs."""\n'
        "    def _private(self) -> None:\n"
        "        pass\n"
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    problems = api.check({"fakemod_api": pdoc_doc.Module.from_name("fakemod_api")})
    sys.modules.pop("fakemod_api", None)
    assert sorted(problems) == sorted([
        "fakemod_api: broken cross-reference :func:`gone`",
        "fakemod_api: broken cross-reference :class:`numpy.NoSuchThing`",
        "fakemod_api.good: broken cross-reference :meth:`run`",
        "fakemod_api.bare: no docstring (function of the public API)",
        "fakemod_api.Thing.size: no docstring (variable of the public API)",
    ])


def test_package_has_no_problems() -> None:
    names = api.public_modules()
    assert {"rgfacl", "rgfacl.plot", "rgfacl.envs.pursuit_evasion", "rgfacl.agent"} <= set(names)
    assert not any("._" in n for n in names)
    import importlib

    for n in names:
        m = importlib.import_module(n)
        for name in getattr(m, "__all__", []):
            getattr(m, name)
    assert api.check({n: pdoc_doc.Module.from_name(n) for n in names}) == []
