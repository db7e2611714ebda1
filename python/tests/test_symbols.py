"""The release ``rgfacl`` binary and the Python extension take none of their transcendental
functions from the platform's maths library: every ``exp``, ``sin``, ``cos``, ``tan``,
``atan2``, ``log``, ``pow`` ... behind a result is ``rgfacl_math``'s, the same bits on
every machine. Read off the dynamic symbol table (``nm -D --undefined-only``): a single
``f64::exp`` put back anywhere in the crates' code shows up as an ``exp`` import.

One import is known and allowed, with its reason: the binary's ``pow`` comes from indicatif's
ETA estimate in the progress bar (``indicatif::state::ProgressState::eta``), which reaches no
result file.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import rgfacl._core

ROOT = Path(__file__).resolve().parents[2]
FORBIDDEN = {
    "exp", "exp2", "expm1", "exp10", "log", "log2", "log10", "log1p", "pow", "sin", "cos",
    "tan", "sincos", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "hypot", "cbrt",
    "erf", "lgamma", "tgamma",
}
ALLOWED = {"binary": {"pow": "indicatif's progress-bar ETA (ProgressState::eta), no result file"}}

pytestmark = pytest.mark.skipif(
    not sys.platform.startswith("linux") or shutil.which("nm") is None,
    reason="reads ELF dynamic symbols with nm (Linux)",
)


def imports(path: Path) -> set[str]:
    out = subprocess.run(["nm", "-D", "--undefined-only", str(path)], check=True,
                         capture_output=True, text=True).stdout
    names = set()
    for line in out.splitlines():
        name = line.split()[-1]
        name = re.sub(r"@.*$", "", name)
        names.add(re.sub(r"^__(\w+?)_finite$", r"\1", name))
    return names


def maths_imports(path: Path) -> set[str]:
    names = imports(path)
    return {n for n in names if n in FORBIDDEN or n.rstrip("fl") in FORBIDDEN and n.endswith(("f", "l"))}


def binary() -> Path:
    for c in [os.environ.get("RGFACL_BIN"), str(ROOT / "target" / "release" / "rgfacl")]:
        if c and Path(c).is_file():
            return Path(c)
    pytest.skip("no release rgfacl binary (cargo build --release -p rgfacl-cli --bin rgfacl)")


def test_the_release_binary_imports_no_maths() -> None:
    found = maths_imports(binary()) - set(ALLOWED["binary"])
    assert not found, f"the rgfacl binary imports {sorted(found)} from the platform's libm"


def test_the_extension_imports_no_maths() -> None:
    ext = Path(rgfacl._core.__file__)
    found = maths_imports(ext)
    assert not found, f"{ext.name} imports {sorted(found)} from the platform's libm"


def test_the_check_sees_a_platform_call() -> None:
    """The same reading of a library that does call the platform's exp finds it, so the two
    tests above can fail: CPython's math module (a shared object of its own, or built into
    the interpreter or libpython)."""
    import math

    candidates = [getattr(math, "__file__", None), sys.executable]
    candidates += [str(p) for p in Path(sys.base_prefix, "lib").glob("libpython3*.so*")]
    seen: set[str] = set()
    for c in candidates:
        if c and Path(c).is_file():
            seen |= maths_imports(Path(os.path.realpath(c)))
    assert {"exp", "sin", "atan2"} <= seen, sorted(seen)
