#!/usr/bin/env bash
# The one command that checks everything, for people and CI alike:
#   bash scripts/check.sh
# Rust: fmt check, clippy with warnings denied, every test, docs with warnings denied and their
# maths checked (scripts/check_doc_maths.py).
# Python: a virtual environment in .venv (made here if missing) with maturin and the test
# dependencies, the extension module built from source, pytest, and mypy's stubtest.
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TERM_COLOR=never
step() { printf '\n==> %s\n' "$*"; }

step "cargo fmt --check"
cargo fmt --all -- --check

step "cargo clippy (warnings denied)"
cargo clippy --workspace --all-targets -- -D warnings

step "cargo test"
cargo test --workspace

step "cargo doc (warnings denied; maths rendered by KaTeX)"
# The header is given by absolute path: rustdoc reads it relative to its own working directory.
RUSTDOCFLAGS="-D warnings --html-in-header $PWD/docs/katex-header.html" \
  cargo doc --workspace --no-deps --quiet
python3 scripts/check_doc_maths.py target/doc

if [ -f pyproject.toml ] && [ -d python/tests ]; then
  bash scripts/python_tests.sh
fi
step "all checks passed"
