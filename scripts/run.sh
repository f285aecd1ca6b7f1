#!/usr/bin/env bash
# Builds rendu and runs the main job: the viewer on the built-in scene, or, with no display, a headless render.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DRENDU_TESTS=OFF -DRENDU_BENCH=OFF >/dev/null
cmake --build build --target rendu
exec ./build/app/rendu "$@"
