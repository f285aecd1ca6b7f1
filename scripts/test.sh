#!/usr/bin/env bash
# Builds rendu with its tests and runs the whole suite through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --test
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DRENDU_WERROR=ON >/dev/null
cmake --build build
ctest --test-dir build --output-on-failure -j2
