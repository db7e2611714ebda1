"""The requirement lines of extras of pyproject.toml, one a line, for pip:

    python3 scripts/extras.py EXTRA [EXTRA ...]

pyproject.toml's [project.optional-dependencies] is the one place where the dependencies of
the test environments are pinned (scripts/python_tests.sh installs them with
``pip install $(python3 scripts/extras.py test)`` before the package can be built, so
``pip install -e '.[test]'`` is no option there). An extra that names the package itself
(``rgfacl[plot,docs]``) is expanded to those extras' lines; ``build-system`` gives
[build-system] requires (maturin). Lines come out in order, each once.

Reads the file with tomllib (Python >= 3.11), else tomli, else a small reader of the two
tables that knows only what this pyproject.toml uses (arrays of one-line strings, comments;
RGFACL_EXTRAS_READER=fallback makes it use that reader, as python/tests/test_structure.py
checks). Exit 2 with a message on an unknown extra.
"""

from __future__ import annotations

import os
import re
import sys
from pathlib import Path

PYPROJECT = Path(__file__).resolve().parents[1] / "pyproject.toml"
SELF = re.compile(r"^\s*([A-Za-z0-9][A-Za-z0-9._-]*)\s*\[([^\]]*)\]\s*$")


def _load(text: str) -> dict:
    if os.environ.get("RGFACL_EXTRAS_READER") == "fallback":  # to test the fallback
        return _fallback(text)
    try:
        import tomllib  # type: ignore[import-not-found]
    except ImportError:
        try:
            import tomli as tomllib  # type: ignore[import-not-found,no-redef]
        except ImportError:
            return _fallback(text)
    return tomllib.loads(text)


def _fallback(text: str) -> dict:
    """[project] name, [project.optional-dependencies] and [build-system] requires, read from
    ``key = [ "a", "b" ]`` arrays (over several lines or one) of double-quoted strings."""
    data: dict = {"project": {"optional-dependencies": {}}, "build-system": {}}
    table, key, items = None, None, []
    for raw in text.splitlines():
        line = _strip_comment(raw).strip()
        if key is None:
            m = re.match(r"^\[([^\]]+)\]$", line)
            if m:
                table = m.group(1).strip()
                continue
            m = re.match(r'^([A-Za-z0-9_.-]+|"[^"]+")\s*=\s*(.*)$', line)
            if not m:
                continue
            name, value = m.group(1).strip('"'), m.group(2)
            if table == "project" and name == "name":
                data["project"]["name"] = value.strip().strip('"')
                continue
            wanted = (table == "project.optional-dependencies"
                      or (table == "build-system" and name == "requires"))
            if not wanted or not value.startswith("["):
                continue
            key, items, line = name, [], value[1:]
        items += re.findall(r'"([^"]*)"', line)
        if line.rstrip().endswith("]"):
            if table == "build-system":
                data["build-system"]["requires"] = items
            else:
                data["project"]["optional-dependencies"][key] = items
            key = None
    return data


def _strip_comment(line: str) -> str:
    """The line without a trailing ``# comment`` outside a string."""
    in_string = False
    for i, ch in enumerate(line):
        if ch == '"':
            in_string = not in_string
        elif ch == "#" and not in_string:
            return line[:i]
    return line


def requirements(extras: list[str], data: dict) -> list[str]:
    """The requirement lines of the extras, self-references expanded, each line once."""
    project = data.get("project", {})
    name = project.get("name", "")
    table = project.get("optional-dependencies", {})
    out: list[str] = []
    seen: set[str] = set()

    def add(extra: str) -> None:
        if extra in seen:
            return
        seen.add(extra)
        if extra == "build-system":
            lines = data.get("build-system", {}).get("requires", [])
        elif extra in table:
            lines = table[extra]
        else:
            raise KeyError(extra)
        for line in lines:
            m = SELF.match(line)
            if m and m.group(1).lower().replace("_", "-") == name.lower().replace("_", "-"):
                for sub in m.group(2).split(","):
                    add(sub.strip())
            elif line not in out:
                out.append(line)

    for extra in extras:
        add(extra)
    return out


def main(argv: list[str]) -> int:
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if argv else 2
    data = _load(PYPROJECT.read_text(encoding="utf-8"))
    try:
        lines = requirements(argv, data)
    except KeyError as e:
        known = ", ".join(sorted(data.get("project", {}).get("optional-dependencies", {})))
        print(f"error: no extra {e.args[0]!r} in {PYPROJECT} (known: {known}, build-system)",
              file=sys.stderr)
        return 2
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
