"""The checks of the Python API reference (``scripts/api_docs.py`` builds it): a public name
without a docstring and a cross-reference role that names nothing are problems. Private; needs
pdoc (imported on use), which is not a dependency of the package.

- a public module, class, function, method, property or module-level variable has no
  docstring (plain attributes of a class, ``self.x = ...``, are left to the class's docstring);
- a cross-reference role in a docstring (:class:`X`, :func:`X`, :meth:`X`, :mod:`X`, :attr:`X`,
  ...) names nothing: not a documented object seen from the docstring's module and class (as
  pdoc resolves links), nor, for another package (numpy, gymnasium, ...), an importable one.
"""

from __future__ import annotations

import importlib
import re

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
