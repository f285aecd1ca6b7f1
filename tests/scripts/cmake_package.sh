#!/usr/bin/env bash
# The library as a CMake package: `cmake --install` into a fresh prefix, then tests/consumer (a program outside the
# tree, find_package(rendu) and rendu::rendu) configured, built and run from another folder. Its frame must be the
# one the command line draws, byte for byte, and its buffers must hold the built-in scene's meshes. The Python module
# installed beside it imports from another folder and renders.
# Usage: cmake_package.sh BUILD_DIR SOURCE_DIR RENDU
set -euo pipefail
build=$(cd "$1" && pwd)
source=$(cd "$2" && pwd)
rendu=$3
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$t/prefix" > /dev/null
for f in include/rendu/rendu.h lib/cmake/rendu/renduConfig.cmake lib/cmake/rendu/renduConfigVersion.cmake lib/cmake/rendu/renduTargets.cmake; do
  [ -e "$t/prefix/$f" ] || fail "cmake --install did not install $f"
done
ls "$t"/prefix/lib*/librendu.so* > /dev/null 2>&1 || ls "$t"/prefix/lib/*/librendu.so* > /dev/null 2>&1 || fail "cmake --install did not install librendu.so"
cmake -S "$source/tests/consumer" -B "$t/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$t/prefix" > "$t/configure.log" 2>&1 ||
  { cat "$t/configure.log" >&2; fail "the consumer did not configure against the installed package"; }
start=$(date +%s%N)
cmake --build "$t/consumer" > "$t/build.log" 2>&1 || { cat "$t/build.log" >&2; fail "the consumer did not build"; }
ms=$((($(date +%s%N) - start) / 1000000))
mkdir "$t/elsewhere"
out=$(cd "$t/elsewhere" && "$t/consumer/depth_and_ids" consumer.ppm) || fail "the consumer failed: $out"
[ "$out" = "4 meshes, 5 ids, nearest 2.860" ] || fail "the consumer printed: $out"
(cd "$t/elsewhere" && "$rendu" -q --frames 1 --size 64x48 --ppm binary --out cli.ppm)
cmp -s "$t/elsewhere/consumer.ppm" "$t/elsewhere/cli.ppm" || fail "the library drew another frame than the command line"
(cd "$t/elsewhere" && ! "$t/consumer/depth_and_ids" /nonexistent.glb x.ppm 2> err.txt) || fail "a missing model did not fail"
grep -qx "depth_and_ids: scene: File does not exist: /nonexistent.glb" "$t/elsewhere/err.txt" || fail "a missing model: $(cat "$t/elsewhere/err.txt")"
# The Python module from the same prefix, from a folder with nothing of the tree, through the interpreter it was built for.
python=${RENDU_PYTHON:-/usr/bin/python3}
module_dir=$(dirname "$(ls "$t"/prefix/lib/python3*/*-packages/rendu.pyi 2> /dev/null | head -1)")
[ -e "$module_dir/rendu.pyi" ] || fail "cmake --install did not install the Python module (rendu.pyi) in lib/python3.X/: $(ls -R "$t/prefix/lib")"
# Under the default prefix, /usr/local, the interpreter reads that folder with no PYTHONPATH.
"$python" -c "import sys; sys.exit('/usr/local${module_dir#$t/prefix}' not in sys.path)" ||
  fail "$python does not read /usr/local${module_dir#$t/prefix} (sys.path: $("$python" -c 'import sys; print(sys.path)'))"
py_out=$(cd "$t/elsewhere" && PYTHONPATH="$module_dir" "$python" -c '
import rendu, numpy as np
out = rendu.render(rendu.built_in(), width=64, height=48, aovs=["mesh_id"])
print(rendu.__file__.startswith("'"$t/prefix"'"), out["color"].shape, len(np.unique(out["mesh_id"])))') || fail "the installed module: $py_out"
[ "$py_out" = "True (48, 64, 3) 5" ] || fail "the installed module printed: $py_out"
echo "the installed package builds a consumer in $ms ms; it draws the command line's frame"
