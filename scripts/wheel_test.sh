#!/usr/bin/env bash
# The wheel as a new user without a Rust toolchain gets it (run by scripts/python_tests.sh):
#   bash scripts/wheel_test.sh [WHEEL]      (without WHEEL: maturin build --release first)
# 1. the wheel holds every file of python/rgfacl and the abi3 extension (scripts/wheel_check.py
#    contents); that check is first shown to fail on copies of the wheel without a module file
#    and without the extension; the sdist (maturin sdist) holds the crates and the package;
# 2. a fresh venv, .venv-wheel (made anew each run), gets the wheel and its dependencies from
#    PyPI with a PATH that has no cargo or rustc on it;
# 3. with that PATH and from an empty folder (so the source tree is not importable), the smoke
#    test: import, play, a 2-trial train, gym.make + check_env, FuzzyActorCritic.
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-python3}
VENV=.venv-wheel
PIP_FLAGS=(--quiet --disable-pip-version-check --no-input)
CHECK="$PWD/scripts/wheel_check.py"
MATURIN=${MATURIN:-$(command -v .venv/bin/maturin || command -v maturin || true)}
if [ $# -ge 1 ]; then
  WHEEL=$1
else  # no wheel given: build one (needs maturin: .venv's, or on the PATH)
  [ -n "$MATURIN" ] || { echo "error: give a wheel, or install maturin to build one" >&2; exit 2; }
  rm -rf target/wheels/wheel-test
  "$MATURIN" build --release --quiet --out target/wheels/wheel-test
  WHEEL=$(ls target/wheels/wheel-test/rgfacl-*.whl)
fi

"$PYTHON" "$CHECK" contents "$WHEEL"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
if [ -n "$MATURIN" ]; then  # the sdist too: maturin makes it in a second, no compiling
  # (cargo package's notes that the crates name no homepage or repository are left out)
  "$MATURIN" sdist --out "$scratch/sdist" >"$scratch/sdist.log" 2>&1 || { cat "$scratch/sdist.log" >&2; exit 1; }
  "$PYTHON" "$CHECK" sdist "$scratch"/sdist/rgfacl-*.tar.gz
fi
"$PYTHON" - "$WHEEL" "$scratch" <<'PY'
import sys, zipfile
from pathlib import Path
wheel, out = Path(sys.argv[1]), Path(sys.argv[2])
for tag, drop in (("no-module", "rgfacl/envs/vector.py"), ("no-extension", "rgfacl/_core.abi3.so")):
    (out / tag).mkdir()
    with zipfile.ZipFile(wheel) as src, zipfile.ZipFile(out / tag / wheel.name, "w") as dst:
        for item in src.infolist():
            if item.filename != drop:
                dst.writestr(item, src.read(item.filename))
PY
for tag in no-module no-extension; do
  if "$PYTHON" "$CHECK" contents "$scratch/$tag/$(basename "$WHEEL")" 2>"$scratch/$tag.err"; then
    echo "error: the contents check passed a wheel with a file taken out ($tag)" >&2
    exit 1
  fi
  echo "  (as it should, the check refuses the $tag copy: $(head -n1 "$scratch/$tag.err"))"
done

# PATH without any folder that holds cargo or rustc.
NO_RUST_PATH=
IFS=: read -r -a dirs <<<"$PATH"
for d in "${dirs[@]}"; do
  [ -n "$d" ] && [ ! -e "$d/cargo" ] && [ ! -e "$d/rustc" ] && NO_RUST_PATH=${NO_RUST_PATH:+$NO_RUST_PATH:}$d
done
no_rust() { env -u CARGO_HOME -u RUSTUP_HOME -u CARGO -u RUSTC PATH="$NO_RUST_PATH" "$@"; }
if no_rust sh -c 'command -v cargo || command -v rustc' >/dev/null; then
  echo "error: could not take cargo and rustc off the PATH" >&2
  exit 1
fi

rm -rf "$VENV"
"$PYTHON" -m venv "$VENV"
VENV_PY="$PWD/$VENV/bin/python"
no_rust "$VENV_PY" -m pip install "${PIP_FLAGS[@]}" "$WHEEL"
(cd "$scratch" && no_rust "$VENV_PY" "$CHECK" smoke)
