#!/usr/bin/env bash
# Builds rendu with its tests and runs the whole suite through ctest; then the robustness trees (docs/reliability.md):
# the suite again under AddressSanitizer and UndefinedBehaviorSanitizer, the pipeline's tests and headless renders under
# ThreadSanitizer, and every libFuzzer target for a fixed number of executions.
# RENDU_TEST_TREES picks the trees, a space-separated list of release asan tsan fuzz (default: all four).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --test
trees=${RENDU_TEST_TREES:-release asan tsan fuzz}
wants() { [[ " $trees " == *" $1 "* ]]; }
started=$SECONDS
step() { echo "== rendu tests: $* (at $((SECONDS - started)) s)" >&2; }

if wants release; then
  step "Release build"
  # Every option named: build/ is also scripts/run.sh's folder, whose cache holds RENDU_TESTS=OFF.
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DRENDU_WERROR=ON -DRENDU_TESTS=ON -DRENDU_BENCH=ON -DRENDU_VIEWER=ON >/dev/null
  cmake --build build
  step "Release suite"
  ctest --test-dir build --output-on-failure -j2 --no-tests=error
fi

# The robustness trees: -O1 with line tables and without the flattened back end (raster/isa.h), no benchmarks, no
# viewer (its tests run in the Release tree). Warnings are the Release tree's to hold to -Werror.
checked=(-G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" -DRENDU_BENCH=OFF -DRENDU_VIEWER=OFF)

if wants asan; then
  step "AddressSanitizer + UBSan build"
  cmake -S . -B build-asan "${checked[@]}" -DRENDU_SANITIZE=ON >/dev/null
  cmake --build build-asan
  step "AddressSanitizer + UBSan suite"
  # LeakSanitizer's suppressions: leaks inside system libraries that rendu loads (tests/sanitizers/lsan.supp says which).
  ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:check_initialization_order=1" \
    UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0" \
    ctest --test-dir build-asan --output-on-failure -j2 --no-tests=error
fi

if wants tsan; then
  step "ThreadSanitizer build"
  cmake -S . -B build-tsan "${checked[@]}" -DRENDU_SANITIZE_THREAD=ON >/dev/null
  cmake --build build-tsan --target rendu test_raster test_pipeline test_thread_determinism
  step "ThreadSanitizer: the pipeline's tests, the determinism matrix and headless renders"
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
  build-tsan/tests/raster/test_raster --gtest_brief=1
  build-tsan/tests/pipeline/test_pipeline --gtest_brief=1
  build-tsan/tests/pipeline/test_thread_determinism --gtest_brief=1
  bash tests/scripts/tsan_renders.sh build-tsan/app/rendu assets/scenes ../shared
  unset TSAN_OPTIONS
fi

if wants fuzz; then
  step "Fuzz tree build (clang, libFuzzer)"
  CXX=clang++-14 cmake -S . -B build-fuzz "${checked[@]}" -DRENDU_FUZZ=ON -DRENDU_TESTS=OFF >/dev/null
  cmake --build build-fuzz --target fuzzers
  step "Fuzzers"
  bash tests/scripts/fuzz.sh build-fuzz/tests/fuzz . ../shared
fi
step "all passed"
