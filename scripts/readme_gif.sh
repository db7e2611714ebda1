#!/usr/bin/env bash
# The GIF at the top of README.md, docs/media/game2-rgfacl.gif: one RGFACL pursuer trained with
# the library's defaults (game 2, 200 episodes x 3000 steps) and seed 1, then played noise-free
# against the intelligent evader from (-9, 7) and animated with every 2nd step a frame (real
# time, 10 frames/s; 1 + ceil(steps / 2) frames):
#   bash scripts/readme_gif.sh
# Needs the Rust toolchain and rgfacl importable by $PYTHON (default .venv/bin/python, which
# scripts/python_tests.sh sets up).
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-.venv/bin/python}
RUN=runs/game2
cargo build --release --quiet -p rgfacl-cli --bin rgfacl
rm -rf "$RUN"
target/release/rgfacl train --game 2 --trials 1 --seed 1 --out "$RUN" --quiet
target/release/rgfacl eval --controller "$RUN/controllers/rgfacl_trial00.json" --evader-start=-9,7 \
  --path "$RUN/rgfacl_pursuer_vs_intelligent_evader.csv"
"$PYTHON" -m rgfacl.figures "$RUN" --animate --every 2
mkdir -p docs/media
cp "$RUN/rgfacl_pursuer_vs_intelligent_evader.gif" docs/media/game2-rgfacl.gif
echo "wrote docs/media/game2-rgfacl.gif ($(wc -c <docs/media/game2-rgfacl.gif) bytes)"
