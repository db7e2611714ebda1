#!/usr/bin/env bash
# The Python half of scripts/check.sh; also runnable alone:
#   bash scripts/python_tests.sh
# 1. .venv (made with `python3 -m venv` if missing) gets maturin and the test dependencies: the
#    lines of pyproject.toml's [build-system] requires and extra `test`, as printed by
#    scripts/extras.py (pip installs them into a venv made before as into a new one: it keeps
#    what already satisfies them and installs what a changed pin asks for);
# 2. maturin builds the extension module from source into a wheel (release profile), which is
#    installed into .venv;
#    the wheel (tagged cp39-abi3: one for every CPython >= 3.9) is checked to hold every module
#    file and the extension, then installed into a fresh .venv-wheel with no cargo or rustc on
#    the PATH and smoke-tested there (scripts/wheel_test.sh);
# 3. cargo builds the release `rgfacl` binary, which python/tests/test_train.py runs to check
#    that rgfacl.train and rgfacl.reproduce give its JSON and files (RGFACL_BIN overrides it);
# 4. pytest runs python/tests (the notebook in examples/ included), then mypy's stubtest checks
#    python/rgfacl/_core.pyi against the built module and mypy checks python/rgfacl;
#    then scripts/api_docs.py builds the API reference into site/ (git-ignored), failing on a
#    public name without a docstring, a broken cross-reference or any pdoc/nbconvert warning;
# 5. the fuzzylite cross-check: .venv-fll gets the extras `fll` (pyfuzzylite with numpy<2) and
#    `pytest`, and the same wheel, and
#    runs python/tests/test_fll.py. RGFACL_FLL_CHECK=0 skips it, =1 makes a failure to install
#    pyfuzzylite an error (by default such a failure is reported and the check skipped);
# 6. the Ray backend check: .venv-ray gets the extras `ray` and `pytest`, and the wheel, and runs
#    test_sweep_ray.py
#    (RGFACL_RAY_CHECK=0|1|auto as RGFACL_FLL_CHECK);
# 7. the hj-reachability cross-check of rgfacl.game_value: .venv-hj gets the extra rgfacl[hj]
#    (hj-reachability, jax on the CPU, about 860 MB; a new venv took 201 s with a cold pip
#    cache, 54 s with a warm one) and `pytest`, and the wheel, and runs
#    python/tests/test_hj.py (about 1 minute, 37 s of CPU).
#    RGFACL_HJ_CHECK=0|1|auto as RGFACL_FLL_CHECK.
set -euo pipefail
cd "$(dirname "$0")/.."
step() { printf '\n==> %s   [%ss into the Python tests]\n' "$*" "$SECONDS"; }
PYTHON=${PYTHON:-python3}
VENV=.venv
FLL_VENV=.venv-fll
RAY_VENV=.venv-ray
HJ_VENV=.venv-hj
WHEEL_VENV=.venv-wheel
WHEELS=target/wheels/rgfacl-python-tests
PIP_FLAGS=(--quiet --disable-pip-version-check --no-input)
export PIP_NO_PYTHON_VERSION_WARNING=1 MPLBACKEND=Agg

# REQS: the requirement lines of the named extras of pyproject.toml (scripts/extras.py).
extras() {
  local out
  out=$("$PYTHON" scripts/extras.py "$@") || exit 1
  mapfile -t REQS <<<"$out"
}

make_venv() {
  if [ ! -x "$1/bin/python" ]; then
    step "creating $1"
    "$PYTHON" -m venv "$1"
  fi
}

step "python test environment ($VENV)"
make_venv "$VENV"
extras build-system test
"$VENV/bin/python" -m pip install "${PIP_FLAGS[@]}" "${REQS[@]}"

step "building the extension module (maturin, release)"
rm -rf "$WHEELS"
"$VENV/bin/maturin" build --release --quiet --interpreter "$VENV/bin/python" --out "$WHEELS"
WHEEL=$(ls "$WHEELS"/rgfacl-*.whl)
"$VENV/bin/python" -m pip install "${PIP_FLAGS[@]}" --force-reinstall --no-deps "$WHEEL"
# The wheel's own dependencies (numpy, gymnasium) are test dependencies already.
"$VENV/bin/python" -m pip check >/dev/null || "$VENV/bin/python" -m pip check

step "the wheel in a fresh venv without cargo or rustc ($WHEEL_VENV, scripts/wheel_test.sh)"
bash scripts/wheel_test.sh "$WHEEL"

step "building the rgfacl binary (cargo, release) for the comparisons in test_train.py"
cargo build --release --quiet -p rgfacl-cli --bin rgfacl

step "pytest"
"$VENV/bin/python" -m pytest python/tests -q -p no:cacheprovider

step "stubtest (python/rgfacl/_core.pyi against the built module) and mypy (python/rgfacl)"
"$VENV/bin/python" -m mypy.stubtest rgfacl._core
"$VENV/bin/python" -m mypy --config-file pyproject.toml

step "API reference (pdoc, notebooks by nbconvert) into site/, warnings as errors"
"$VENV/bin/python" scripts/api_docs.py --out site

case "${RGFACL_FLL_CHECK:-auto}" in
  0) step "fuzzylite cross-check skipped (RGFACL_FLL_CHECK=0)" ;;
  *)
    step "fuzzylite cross-check ($FLL_VENV: pyfuzzylite, numpy<2)"
    make_venv "$FLL_VENV"
    extras fll pytest
    if "$FLL_VENV/bin/python" -m pip install "${PIP_FLAGS[@]}" "${REQS[@]}"; then
      "$FLL_VENV/bin/python" -m pip install "${PIP_FLAGS[@]}" --force-reinstall --no-deps "$WHEEL"
      RGFACL_REQUIRE_FUZZYLITE=1 "$FLL_VENV/bin/python" -m pytest python/tests/test_fll.py -q -p no:cacheprovider
    elif [ "${RGFACL_FLL_CHECK:-auto}" = 1 ]; then
      echo "error: could not install pyfuzzylite into $FLL_VENV (RGFACL_FLL_CHECK=1)" >&2
      exit 1
    else
      echo "note: pyfuzzylite could not be installed; fuzzylite cross-check skipped"
    fi
    ;;
esac
case "${RGFACL_RAY_CHECK:-auto}" in
  0) step "Ray backend check skipped (RGFACL_RAY_CHECK=0)" ;;
  *)
    step "Ray backend check ($RAY_VENV: ray, the wheel, test_sweep_ray.py)"
    make_venv "$RAY_VENV"
    extras ray pytest
    if "$RAY_VENV/bin/python" -m pip install "${PIP_FLAGS[@]}" "${REQS[@]}"; then
      # The wheel's dependencies (numpy, gymnasium) first, then the wheel itself afresh.
      "$RAY_VENV/bin/python" -m pip install "${PIP_FLAGS[@]}" "$WHEEL"
      "$RAY_VENV/bin/python" -m pip install "${PIP_FLAGS[@]}" --force-reinstall --no-deps "$WHEEL"
      RGFACL_REQUIRE_RAY=1 RAY_ADDRESS= "$RAY_VENV/bin/python" -m pytest python/tests/test_sweep_ray.py -q -p no:cacheprovider
    elif [ "${RGFACL_RAY_CHECK:-auto}" = 1 ]; then
      echo "error: could not install Ray into $RAY_VENV (RGFACL_RAY_CHECK=1)" >&2
      exit 1
    else
      echo "note: Ray could not be installed; Ray backend check skipped"
    fi
    ;;
esac
case "${RGFACL_HJ_CHECK:-auto}" in
  0) step "hj-reachability cross-check skipped (RGFACL_HJ_CHECK=0)" ;;
  *)
    step "hj-reachability cross-check ($HJ_VENV: hj-reachability, jax, the wheel, test_hj.py)"
    make_venv "$HJ_VENV"
    extras hj pytest
    if "$HJ_VENV/bin/python" -m pip install "${PIP_FLAGS[@]}" "${REQS[@]}"; then
      # The wheel's dependencies (numpy, gymnasium) first, then the wheel itself afresh.
      "$HJ_VENV/bin/python" -m pip install "${PIP_FLAGS[@]}" "$WHEEL"
      "$HJ_VENV/bin/python" -m pip install "${PIP_FLAGS[@]}" --force-reinstall --no-deps "$WHEEL"
      RGFACL_REQUIRE_HJ=1 "$HJ_VENV/bin/python" -m pytest python/tests/test_hj.py -q -p no:cacheprovider
    elif [ "${RGFACL_HJ_CHECK:-auto}" = 1 ]; then
      echo "error: could not install hj-reachability into $HJ_VENV (RGFACL_HJ_CHECK=1)" >&2
      exit 1
    else
      echo "note: hj-reachability could not be installed; hj-reachability cross-check skipped"
    fi
    ;;
esac
step "python tests passed"
