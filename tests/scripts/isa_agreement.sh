#!/usr/bin/env bash
# The AVX2 and the baseline x86-64 back ends draw the same bytes: every shading, view and rasterizer of the built-in
# scene, a textured scene, odd sizes and multisampling, and the --aov buffers, rendered once with each (RENDU_ISA=baseline forces the portable path).
# On a processor without AVX2, or from a build with the baseline back end alone (--one-isa: RENDU_AVX2=OFF, the
# robustness trees), both runs take the baseline path, and the test says so.
set -euo pipefail
rendu=$1
scenes=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
if [[ ${3:-} == --one-isa ]]; then
  echo "note: this build has the baseline back end alone (RENDU_AVX2=OFF), both runs take it; the Release tree compares the two"
elif ! grep -q avx2 /proc/cpuinfo 2>/dev/null; then
  echo "note: no AVX2 here, both runs take the baseline path"
fi
cases=()
for s in unlit flat gouraud phong blinn; do cases+=("--shading $s" "--shading $s --raster scanline" "--shading $s --cull none"); done
for v in wireframe shaded+wireframe depth normals overdraw; do cases+=("--view $v"); done
cases=("${cases[@]/%/ --size 480x320}")
cases+=("--size 333x257" "--size 1000x701 --fov 120" "$scenes/textured_checker.json --filter trilinear" "$scenes/textured_checker.json --filter nearest")
# The textured shaders each have a lane form of their own, and the texture is sampled in lanes.
for s in unlit flat gouraud phong blinn; do cases+=("$scenes/textured_checker.json --filter bilinear --shading $s --size 400x300"); done
# Multisampling: the one-walk back end at each count, sample shading, a textured draw, an odd size.
cases+=("--msaa 2 --size 480x320" "--msaa 4 --size 333x257" "--msaa 8 --shading gouraud --size 480x320" "--msaa 16 --shading flat --size 301x203"
        "--msaa 4 --sample-shading --size 320x240" "$scenes/textured_checker.json --msaa 4 --filter trilinear --size 400x300")
# The --aov buffers: each .exr beside the frame is compared too.
aov=depth,normal,position,uv,mesh_id,triangle_id
cases+=("--aov $aov --size 333x257" "--aov $aov --msaa 4 --size 333x257" "$scenes/textured_checker.json --aov $aov --msaa 8 --size 301x203")
n=0
for c in "${cases[@]}"; do
  n=$((n + 1))
  # shellcheck disable=SC2086
  RENDU_ISA=baseline "$rendu" --frames 1 -q --out "$out/base_$n.png" $c
  # shellcheck disable=SC2086
  "$rendu" --frames 1 -q --out "$out/best_$n.png" $c
  if ! cmp -s "$out/base_$n.png" "$out/best_$n.png"; then
    echo "FAIL: the two back ends differ on: $c" >&2
    exit 1
  fi
  for base in "$out/base_$n".*.exr; do
    [[ -e $base ]] || continue
    if ! cmp -s "$base" "${base/base_/best_}"; then
      echo "FAIL: the two back ends' ${base#"$out/base_$n".} differ on: $c" >&2
      exit 1
    fi
    exrs=$((${exrs:-0} + 1))
  done
done
if ((${exrs:-0} != 18)); then
  echo "FAIL: ${exrs:-0} .exr buffers compared, want 18 (3 cases of 6)" >&2
  exit 1
fi
echo "$n cases and their $exrs --aov buffers, the same bytes from both back ends"
