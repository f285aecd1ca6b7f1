#!/usr/bin/env bash
# Install and package: `cmake --install` into a fresh prefix gives a rendu that runs from any folder with no file of
# the source tree; `cpack -G DEB` gives a .deb whose contents, Depends (from dpkg-shlibdeps) and binary are checked,
# the binary run from the extracted package. Usage: package.sh BUILD_DIR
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
deb=$(ls "$t"/pkg/rendu_*.deb)
dpkg-deb -c "$deb" > "$t/contents"
for f in ./usr/bin/rendu ./usr/share/man/man1/rendu.1.gz ./usr/share/doc/rendu/README.md ./usr/include/rendu/rendu.h \
         ./usr/lib/cmake/rendu/renduConfig.cmake ./usr/lib/python3/dist-packages/rendu.pyi; do
  grep -q " $f\$" "$t/contents" || fail "the .deb lacks $f"
done
depends=$(dpkg-deb -f "$deb" Depends)
for lib in libc6 libstdc++6 libtbb12 libspng0 libopenexr-3-1-30 libglfw3 libplplot17 plplot-driver-cairo; do
  grep -q "\b$lib\b" <<< "$depends" || fail "Depends lacks $lib: $depends"
done
dpkg-deb -x "$deb" "$t/root"
(cd "$t/elsewhere" && "$t/root/usr/bin/rendu" --frames 1 --size 64x48 --out three.png -q)
cmp -s "$t/elsewhere/one.png" "$t/elsewhere/three.png" || fail "the packaged rendu drew another image than the installed one"
grep -q "librendu.so" "$t/contents" || fail "the .deb lacks librendu.so"
(cd "$t/elsewhere" && PYTHONPATH="$t/root/usr/lib/python3/dist-packages" /usr/bin/python3 -c 'import rendu; rendu.render(rendu.built_in(), width=8, height=8)') ||
  fail "the packaged Python module does not render"
echo "installed and packaged: $(basename "$deb"), Depends: $depends"
