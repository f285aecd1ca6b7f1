#!/usr/bin/env bash
# Installs the Debian 12 packages rendu needs, only those missing; uses sudo when not root.
# Usage: scripts/install-deps.sh [--test | --bench]
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config git
  libglm-dev libglfw3-dev libimgui-dev libstb-dev libtinygltf-dev libtinyobjloader-dev
  libcli11-dev nlohmann-json3-dev libtbb-dev libspng-dev libopenexr-dev libplplot-dev plplot-driver-cairo
  libgl-dev libegl-dev libopengl-dev libgl1-mesa-dri libegl-mesa0
  help2man pybind11-dev python3-dev python3-numpy
)
# help2man makes the man page that `cmake --install` installs; pybind11, python3-dev and numpy build the Python
# module; PLplot (and its cairo driver, for PNG) draws the figure of `rendu report`. --test: what the tests need
# (dpkg-dev for the .deb test, file to check outputs, python3 to write the limit tests' inputs, GNU time for their
# memory bound, clang with libFuzzer and llvm-symbolizer for the fuzz tree, the Stanford bunny of glmark2-data
# (/usr/share/glmark2/models/bunny.obj) for the ThreadSanitizer renders, pytest for the Python module's tests);
# --bench: that too (bench_vs_llvmpipe links tests/glref's library), plus matplotlib for scripts/bench_scaling_plot.py.
case "${1:-}" in
  --test | --bench)
    packages+=(libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth x11-apps xdotool imagemagick dpkg-dev file python3 time
               clang-14 libclang-rt-14-dev llvm-14 glmark2-data python3-pytest)
    ;;&
  --bench)
    packages+=(python3-matplotlib)
    ;;
esac

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
((${#missing[@]} == 0)) && exit 0

sudo=()
if [[ $(id -u) -ne 0 ]]; then sudo=(sudo); fi
echo "rendu: installing ${missing[*]}" >&2
"${sudo[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
