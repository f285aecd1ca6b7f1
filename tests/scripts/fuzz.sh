#!/usr/bin/env bash
# Runs every libFuzzer target of the fuzz tree (tests/fuzz, built with -DRENDU_FUZZ=ON): first each file of
# tests/fuzz/regressions/TARGET/, which must pass, then a fixed number of executions from a seed corpus made of
# ../shared's models and images and the repository's own scenes and files, with a fixed seed, two targets at a time.
# A finding stops the run with libFuzzer's report and the input saved in FUZZ_BIN/artifacts/.
# Usage: fuzz.sh FUZZ_BIN REPO [SHARED]     FUZZ_BIN: the folder of the fuzz_* executables
# RENDU_FUZZ_SCALE multiplies every target's executions (default 1; docs/reliability.md has a long campaign).
# RENDU_FUZZ_SEED picks libFuzzer's seed (default 1): other seeds walk other paths from the same corpus.
set -euo pipefail
bin=$(realpath "$1")
repo=$(realpath "$2")
shared=$(realpath -m "${3:-$repo/../shared}")
scale=${RENDU_FUZZ_SCALE:-1}
fuzz_seed=${RENDU_FUZZ_SEED:-1}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
artifacts=$bin/artifacts
mkdir -p "$artifacts"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:symbolize=1 ${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1 ${UBSAN_OPTIONS:-}"
if [[ ! -d $shared/models ]]; then echo "note: no $shared/models; the corpora start from the repository's files only"; fi

# ---- Seed corpora, one folder per target ----
seeds=$work/seeds
for t in obj gltf ppm image scene_json replay cli_values pipeline mesh_arrays; do mkdir -p "$seeds/$t" "$work/corpus/$t"; done
copy_seeds() {  # TARGET FIND-ARGS...: regular files under 1 MiB, named by their path so that none overwrites another
  local target=$1
  shift
  find "$@" -type f -size -1024k 2>/dev/null | while read -r f; do cp "$f" "$seeds/$target/$(echo "${f#/}" | tr '/' '_')"; done
}
copy_seeds gltf "$shared/models" \( -name '*.gltf' -o -name '*.glb' \)
copy_seeds ppm "$shared/seed_data" "$repo/tests" -name '*.ppm'
copy_seeds image "$shared/models" "$repo/tests/golden" "$repo/docs" \( -name '*.png' -o -name '*.jpg' -o -name '*.jpeg' \)
copy_seeds scene_json "$repo/assets/scenes" "$repo/tests" -name '*.json'
python3 - "$shared" "$seeds" <<'PY'
import glob, os, re, sys
shared, seeds = sys.argv[1], sys.argv[2]
# OBJ seeds: the OBJ, a NUL, its MTL (fuzz_obj writes that part as fuzz.mtl, which the mtllib line now names).
for path in glob.glob(shared + '/models/**/*.obj', recursive=True) + glob.glob(shared + '/seed_data/*.obj'):
    if os.path.getsize(path) > 1 << 20: continue
    text = open(path, 'rb').read()
    mtl = b''
    m = re.search(rb'^mtllib\s+(\S+)', text, re.M)
    if m and os.path.exists(os.path.join(os.path.dirname(path), m.group(1).decode())):
        mtl = open(os.path.join(os.path.dirname(path), m.group(1).decode()), 'rb').read()
        text = text.replace(m.group(0), b'mtllib fuzz.mtl')
    open(os.path.join(seeds, 'obj', path.lstrip('/').replace('/', '_')), 'wb').write(text + (b'\0' + mtl if mtl else b''))
open(seeds + '/obj/quad_mtl', 'wb').write(b'mtllib fuzz.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n'
    b'usemtl a\nf 1/1/1 2/2/1 3/3/1 4/1/1\nf -4 -3 -2\n\0newmtl a\nKd 0.5 0.2 0.1\nKs 1 1 1\nNs 32\nmap_Kd missing.png\nd 1\n')
# PPM seeds: both encodings, 8 and 16 bits, and comments.
open(seeds + '/ppm/p3', 'wb').write(b'P3\n# a comment\n2 2\n255\n255 0 0  0 255 0\n0 0 255  255 255 255\n')
open(seeds + '/ppm/p6', 'wb').write(b'P6 2 1 255\n' + bytes([1, 2, 3, 250, 251, 252]))
open(seeds + '/ppm/p6_16', 'wb').write(b'P6 1 1 65535\n' + bytes([1, 2, 3, 4, 5, 6]))
# Replay scripts: every command of docs/viewer.md.
open(seeds + '/replay/all', 'w').write('''# every command
3   move 700 400
4   press left
5   release left
6   drag left 700 400 820 460 10
20  scroll 2
21  key r
22  resize 640 360
23  iconify
24  restore
25  drop scene.json
30  screenshot after.png
40  quit
''')
# Command-line values: the first byte of a line picks the option (fuzz_cli_values.cpp's table), the rest is its value.
options = ['--frames', '--out', '--frame-range', '--size', '--trace-pixel', '--depth-out', '--depth-map', '--ppm',
           '--compression', '--quit-after', '--vsync', '--scale', '--window', '--view-source', '--shading', '--view',
           '--raster', '--cull', '--threads', '--camera', '--file-camera', '--fov', '--near', '--far', '--light', '--ka',
           '--kd', '--ks', '--shininess', '--fit', '--filter', '--srgb', '--msaa', '--depth', '--trace', '--sample-shading',
           '--infinite-far', '--export-gltf', '--aov', '--aov-png']
values = {'--frames': '36', '--out': 'out.png', '--frame-range': '0:10', '--size': '640x480', '--trace-pixel': '10,20',
          '--camera': '30,20,4', '--light': '1,2,3', '--window': '800x600', '--msaa': '4', '--fov': '60', '--near': '0.1',
          '--far': '1e30', '--shading': 'phong', '--view': 'shaded+wireframe', '--depth': 'reversed', '--scale': '0.5',
          '--aov': 'depth,mesh_id'}
for i, o in enumerate(options):
    open('%s/cli_values/%02d' % (seeds, i), 'wb').write(bytes([i]) + values.get(o, '1').encode() + b'\n')
open(seeds + '/cli_values/several', 'wb').write(b'\x00' + b'3\n' + bytes([2]) + b'1:3\n' + bytes([3]) + b'64x48\n')
# The pipeline: a closed sphere (flags 8) and a free draw.
open(seeds + '/pipeline/closed', 'wb').write(bytes([8, 2, 90, 70, 0, 3, 4, 128, 128, 200] + list(range(0, 250, 3))))
open(seeds + '/pipeline/free', 'wb').write(bytes([0, 1, 120, 100, 0, 5] + list(range(64, 256)) * 2))
# Mesh arrays: a unit triangle with every stream (lengths that fit, then the floats and indices), and one of wrong lengths.
import struct
tri = struct.pack('<9f', 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack('<9f', 0, 0, 1, 0, 0, 1, 0, 0, 1) + struct.pack('<6f', 0, 0, 1, 0, 0, 1)
open(seeds + '/mesh_arrays/triangle', 'wb').write(bytes([3, 0, 0, 1, 1, 0, 1, 0, 1, 0, 0]) + tri + struct.pack('<9f', *[0.5] * 9) + struct.pack('<3I', 0, 1, 2))
open(seeds + '/mesh_arrays/lengths', 'wb').write(bytes([4, 201, 202, 1, 1, 203, 1, 204, 0, 0, 1]) + bytes(range(256)))
PY

# ---- Executions per target: about 3 minutes in all on a 2-core machine (docs/reliability.md) ----
run_target() {  # TARGET EXECUTIONS MAX-LEN
  local t=$1 runs=$2 max_len=$3 log=$work/log_$1
  local regressions=$repo/tests/fuzz/regressions/$t
  if compgen -G "$regressions/*" >/dev/null; then
    if ! "$bin/fuzz_$t" -rss_limit_mb=2048 -malloc_limit_mb=1024 -timeout=20 "$regressions"/* >"$log" 2>&1; then
      echo "FAIL: fuzz_$t: a regression input fails again" >&2
      tail -n 40 "$log" >&2
      return 1
    fi
  fi
  local n=$((runs * scale)) start=$SECONDS
  if ! (cd "$work" && "$bin/fuzz_$t" -seed="$fuzz_seed" -runs="$n" -max_len="$max_len" -rss_limit_mb=2048 -malloc_limit_mb=1024 \
          -timeout=20 -artifact_prefix="$artifacts/${t}_" "$work/corpus/$t" "$seeds/$t" >"$log" 2>&1); then
    echo "FAIL: fuzz_$t found a crash, a leak, a hang or an allocation over 1 GiB; the input is in $artifacts/" >&2
    grep -E "^(==|SUMMARY|fuzz_|.*runtime error)" "$log" | head -n 20 >&2
    tail -n 40 "$log" >&2
    return 1
  fi
  local cov rss
  cov=$(grep -oE "cov: [0-9]+" "$log" | tail -n 1)
  rss=$(grep -oE "rss: [0-9]+Mb" "$log" | tail -n 1)
  echo "ok: fuzz_$t: $n executions in $((SECONDS - start)) s, $(ls "$seeds/$t" | wc -l) seeds, $(ls "$work/corpus/$t" | wc -l) inputs added, ${cov#cov: } edges, peak ${rss#rss: }"
}
export -f run_target
export bin repo work seeds artifacts scale fuzz_seed
status=0
# Target, executions, largest input in bytes; the longest first, so that the other core takes the rest meanwhile.
xargs -P 2 -L 1 bash -c 'run_target "$@"' run_target <<'TARGETS' || status=1
pipeline 30000 2048
cli_values 30000 512
gltf 30000 262144
obj 40000 65536
image 100000 65536
scene_json 60000 16384
ppm 200000 16384
replay 200000 4096
mesh_arrays 100000 4096
TARGETS
exit $status
