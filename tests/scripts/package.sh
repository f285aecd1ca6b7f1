#!/usr/bin/env bash
# Install and package: `cmake --install` into a fresh prefix gives a rendu that runs from any folder with no file of
# the source tree; `cpack -G DEB` gives rendu, rendu-dev and python3-rendu, whose contents, Depends (from
# dpkg-shlibdeps) and programs are checked, run from the extracted packages. Usage: package.sh BUILD_DIR [SOURCE_DIR]
set -euo pipefail
build=$(cd "$1" && pwd)
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$t/prefix" > /dev/null
for f in bin/rendu share/man/man1/rendu.1.gz share/doc/rendu/README.md share/doc/rendu/scene.md \
         share/rendu/assets/scenes/textured_checker.json; do
  [ -e "$t/prefix/$f" ] || fail "cmake --install did not install $f"
done
zcat "$t/prefix/share/man/man1/rendu.1.gz" | grep -q 'frame\\-range' || fail "the man page does not list --frame-range"
# From another folder, with nothing of the source tree on any path it is given: the built-in scene, then an
# installed example scene (its texture is made by the scene itself).
mkdir "$t/elsewhere"
(cd "$t/elsewhere" && env -u RENDU_DATA "$t/prefix/bin/rendu" --frames 1 --size 64x48 --out one.png -q)
file "$t/elsewhere/one.png" | grep -q "PNG image data, 64 x 48" || fail "the installed rendu did not write a 64x48 PNG"
(cd "$t/elsewhere" && env -u RENDU_DATA "$t/prefix/bin/rendu" --frames 1 --size 64x48 --out two.png -q \
   "$t/prefix/share/rendu/assets/scenes/textured_checker.json") || fail "the installed example scene did not render"
# The screenshot-test tools from the installed rendu: exact buffers beside a frame, and compare.
(cd "$t/elsewhere" && "$t/prefix/bin/rendu" --frames 1 --size 64x48 --out aov.png -q --aov depth,mesh_id --msaa 4) ||
  fail "the installed rendu did not write --aov buffers"
[ -s "$t/elsewhere/aov.depth.exr" ] && [ -s "$t/elsewhere/aov.mesh_id.exr" ] || fail "the installed rendu wrote no .exr: $(ls "$t/elsewhere")"
(cd "$t/elsewhere" && "$t/prefix/bin/rendu" compare one.png one.png -q) || fail "the installed rendu compare did not find a frame equal to itself"

(cd "$build" && cpack -G DEB -B "$t/pkg" > "$t/cpack.log" 2>&1) || { cat "$t/cpack.log" >&2; fail "cpack -G DEB failed"; }
# Three packages: rendu (the program and librendu.so.0), rendu-dev (header, CMake package, librendu.so) and
# python3-rendu (the module). Each holds its own files and none of the others'.
for name in rendu rendu-dev python3-rendu; do
  ls "$t"/pkg/${name}_*.deb > /dev/null 2>&1 || fail "cpack made no ${name}_*.deb: $(ls "$t/pkg")"
done
deb() { ls "$t"/pkg/"$1"_*.deb; }
for name in rendu rendu-dev python3-rendu; do dpkg-deb -c "$(deb $name)" | awk '{print $6}' > "$t/contents.$name"; done
holds() {  # holds PACKAGE PATH...: each path is in the package
  local package=$1; shift
  for f in "$@"; do grep -qx "$f" "$t/contents.$package" || fail "$package lacks $f"; done
}
holds rendu ./usr/bin/rendu ./usr/share/man/man1/rendu.1.gz ./usr/share/doc/rendu/README.md ./usr/lib/librendu.so.0
holds rendu-dev ./usr/include/rendu/rendu.h ./usr/lib/cmake/rendu/renduConfig.cmake ./usr/lib/librendu.so
python_dir=$(grep -o '^\./usr/lib/python3[^/]*/[a-z-]*packages/' "$t/contents.python3-rendu" | head -1)
holds python3-rendu "${python_dir}rendu.pyi"
grep -q "rendu\.h\|cmake/rendu\|python3" "$t/contents.rendu" && fail "rendu holds the -dev or Python files: $(grep "rendu\.h\|cmake\|python" "$t/contents.rendu")"
grep -q "bin/rendu\|share/" "$t/contents.rendu-dev" "$t/contents.python3-rendu" && fail "rendu-dev or python3-rendu holds the program's files"
depends=$(dpkg-deb -f "$(deb rendu)" Depends)
for lib in libc6 libstdc++6 libtbb12 libspng0 libopenexr-3-1-30 libglfw3 libplplot17 plplot-driver-cairo; do
  grep -q "\b$lib\b" <<< "$depends" || fail "rendu's Depends lacks $lib: $depends"
done
version=$(dpkg-deb -f "$(deb rendu)" Version)
dev_depends=$(dpkg-deb -f "$(deb rendu-dev)" Depends)
grep -qF "rendu (= $version)" <<< "$dev_depends" || fail "rendu-dev does not depend on rendu (= $version): $dev_depends"
python_depends=$(dpkg-deb -f "$(deb python3-rendu)" Depends)
for dep in python3-numpy "python3 (>= " "python3 (<< " libtbb12; do
  grep -qF "$dep" <<< "$python_depends" || fail "python3-rendu's Depends lacks $dep: $python_depends"
done
for name in rendu rendu-dev python3-rendu; do dpkg-deb -x "$(deb $name)" "$t/root"; done
(cd "$t/elsewhere" && "$t/root/usr/bin/rendu" --frames 1 --size 64x48 --out three.png -q)
cmp -s "$t/elsewhere/one.png" "$t/elsewhere/three.png" || fail "the packaged rendu drew another image than the installed one"
# Debian's python3 reads the module's folder under /usr as it is, so the package needs no PYTHONPATH once installed.
/usr/bin/python3 -c "import sys; sys.exit('${python_dir#.}'.rstrip('/') not in sys.path)" ||
  fail "/usr/bin/python3 does not read ${python_dir#.} (sys.path: $(/usr/bin/python3 -c 'import sys; print(sys.path)'))"
(cd "$t/elsewhere" && PYTHONPATH="$t/root${python_dir#.}" /usr/bin/python3 -c 'import rendu; rendu.render(rendu.built_in(), width=8, height=8)') ||
  fail "the packaged Python module does not render"
# A consumer of rendu-dev, built against the extracted packages.
if [ -n "${2:-}" ]; then
  cmake -S "$2/tests/consumer" -B "$t/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$t/root/usr" > "$t/consumer.log" 2>&1 &&
    cmake --build "$t/consumer" >> "$t/consumer.log" 2>&1 || { cat "$t/consumer.log" >&2; fail "a consumer did not build against rendu-dev"; }
  (cd "$t/elsewhere" && LD_LIBRARY_PATH="$t/root/usr/lib" "$t/consumer/depth_and_ids" dev.ppm > /dev/null) || fail "the rendu-dev consumer failed"
fi
echo "installed and packaged: $(cd "$t/pkg" && ls *.deb | tr '\n' ' ')Depends: $depends"
