#!/usr/bin/env bash
# Headless renders under ThreadSanitizer, on 2, 3 and 5 threads: a bunny-sized mesh (the Stanford bunny of
# glmark2-data, 69,666 triangles, or a sphere of the same size where it is missing), a 1M-triangle mesh, textured
# models (the checker scene, trilinear, then bilinear at 4 samples per pixel; and ../shared's Duck.glb where it is
# there) and a fill-heavy stack of 16 full-screen planes. Every render must exit 0 with no report: TSAN_OPTIONS makes
# the first report fail the run.
# Usage: tsan_renders.sh RENDU SCENES_DIR [SHARED]   (RENDU built with -DRENDU_SANITIZE_THREAD=ON)
set -euo pipefail
rendu=$1
scenes=$2
shared=${3:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export TSAN_OPTIONS="halt_on_error=1 exitcode=66 ${TSAN_OPTIONS:-}"

# A UV sphere of stacks x slices quads, two triangles each, as OBJ.
sphere_obj() {
  python3 - "$1" "$2" "$3" <<'PY'
import math, sys
stacks, slices, path = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
with open(path, "w") as f:
    for i in range(stacks + 1):
        t = math.pi * i / stacks
        for j in range(slices + 1):
            p = 2 * math.pi * j / slices
            f.write("v %.6f %.6f %.6f\n" % (math.sin(t) * math.cos(p), math.cos(t), math.sin(t) * math.sin(p)))
    row = slices + 1
    for i in range(stacks):
        for j in range(slices):
            a = i * row + j + 1
            f.write("f %d %d %d\nf %d %d %d\n" % (a, a + row, a + 1, a + 1, a + row, a + row + 1))
PY
}

bunny=/usr/share/glmark2/models/bunny.obj
if [[ ! -r $bunny ]]; then
  echo "note: no $bunny (glmark2-data); a 69,632-triangle sphere stands in for the bunny"
  bunny=$work/bunny_sized.obj
  sphere_obj 128 272 "$bunny"
fi
sphere_obj 500 1000 "$work/sphere_1m.obj"   # 1,000,000 triangles

{
  printf '{"size": [512, 512], "meshes": ['
  for k in $(seq 0 15); do
    ((k > 0)) && printf ', '
    printf '{"builtin": "plane", "scale": 4, "rotate": {"axis": [1, 0, 0], "degrees": 90}, "translate": [0, 0, -%s], "color": [%s, 0.5, 0.5]}' \
      "$(awk "BEGIN{print 0.1 * $k}")" "$(awk "BEGIN{print $k / 16}")"
  done
  printf '], "camera": {"eye": [0, 0, 2], "target": [0, 0, 0]}, "cull": "none", "shading": "gouraud"}\n'
} >"$work/fill_stack.json"

cases=(
  "$bunny --size 512x512 --shading phong"
  "$work/sphere_1m.obj --size 512x512 --shading gouraud"
  "$scenes/textured_checker.json --size 480x360 --filter trilinear"
  "$scenes/textured_checker.json --size 480x360 --filter bilinear --msaa 4"
  "$work/fill_stack.json --view overdraw"
  "$work/fill_stack.json"
)
duck=$shared/models/gltf/Duck/Duck.glb
if [[ -n $shared && -r $duck ]]; then cases+=("$duck --size 480x360 --shading blinn --filter trilinear"); fi
n=0
for threads in 2 3 5; do
  for c in "${cases[@]}"; do
    n=$((n + 1))
    # shellcheck disable=SC2086
    if ! "$rendu" --frames 2 -q --threads "$threads" --out "$work/out_$n" $c 2>"$work/err_$n"; then
      echo "FAIL ($threads threads): $c" >&2
      head -60 "$work/err_$n" >&2
      exit 1
    fi
    if grep -q ThreadSanitizer "$work/err_$n"; then
      echo "FAIL ($threads threads, a report): $c" >&2
      head -60 "$work/err_$n" >&2
      exit 1
    fi
  done
done
echo "$n renders (${#cases[@]} cases on 2, 3 and 5 threads, 2 frames each), no ThreadSanitizer report"
