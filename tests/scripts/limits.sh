#!/usr/bin/env bash
# The limits, kept: inputs that declare sizes rendu must refuse before allocating them each end in exit 1, one line on
# stderr that names the file, no output file, within a time and a memory bound; and a short soak keeps memory flat.
# The bounds are generous (3 s, 1 GiB) so that a loaded CI machine passes; a regression that trusts a declared size
# allocates gigabytes, or reads them for a minute, and fails either.
# Usage: limits.sh RENDU [--no-soak]   (--no-soak: the AddressSanitizer tree, whose quarantine holds freed memory back
# on purpose, so that peak RSS grows with the run's length)
set -euo pipefail
rendu=$(realpath "$1")
soak=${2:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

python3 - <<'EOF'
import base64, json, struct, zlib

def png(name, width, height):
    def chunk(kind, data):
        return struct.pack('>I', len(data)) + kind + data + struct.pack('>I', zlib.crc32(kind + data))
    header = struct.pack('>IIBBBBB', width, height, 8, 6, 0, 0, 0)
    with open(name, 'wb') as f:
        f.write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', header) + chunk(b'IDAT', zlib.compress(b'\0' * 16)) + chunk(b'IEND', b''))

png('png_60000x60000.png', 60000, 60000)
png('png_2p31x1.png', 2**31, 1)
png('png_30000x20000.png', 30000, 20000)  # over rendu's 2^28 pixels, refused before stb is asked to decode
with open('ppm_65535x65535.ppm', 'wb') as f:
    f.write(b'P6 65535 65535 255\n' + b'\0' * 100)
for image in ['png_60000x60000.png', 'png_2p31x1.png', 'png_30000x20000.png', 'ppm_65535x65535.ppm']:
    with open('scene_' + image + '.json', 'w') as f:
        json.dump({'meshes': [{'builtin': 'plane', 'texture': image}]}, f)

triangle = struct.pack('<9f', 0, 0, 0, 1, 0, 0, 0, 1, 0)
def gltf(name, count='3', buffer=None):
    buffer = buffer or {'byteLength': len(triangle), 'uri': 'data:application/octet-stream;base64,' + base64.b64encode(triangle).decode()}
    doc = {'asset': {'version': '2.0'}, 'buffers': [buffer], 'bufferViews': [{'buffer': 0, 'byteLength': len(triangle)}],
           'accessors': [{'bufferView': 0, 'componentType': 5126, 'count': 0, 'type': 'VEC3', 'max': [1, 1, 0], 'min': [0, 0, 0]}],
           'meshes': [{'primitives': [{'attributes': {'POSITION': 0}}]}], 'nodes': [{'mesh': 0}], 'scenes': [{'nodes': [0]}], 'scene': 0}
    with open(name, 'w') as f:
        f.write(json.dumps(doc).replace('"count": 0', '"count": ' + count))

gltf('gltf_count_2p31.gltf', count=str(2**31))
gltf('gltf_count_2p64.gltf', count=str(2**64))
gltf('gltf_buffer_4g.gltf', buffer={'byteLength': 4 * 2**30, 'uri': 'buffer_4g.bin'})
for name, index in [('obj_index_2p31.obj', 2**31), ('obj_index_minus_2p31.obj', -2**31), ('obj_index_minus_2p31_1.obj', -2**31 - 1)]:
    with open(name, 'w') as f:
        f.write('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 %d\n' % index)
EOF
# Sparse files: their size on disk, no blocks used.
truncate -s 4G buffer_4g.bin
truncate -s 5G model_5g.glb

# What the message must name, and the input given to rendu.
cases=(
  "png_60000x60000.png scene_png_60000x60000.png.json"
  "png_2p31x1.png scene_png_2p31x1.png.json"
  "png_30000x20000.png scene_png_30000x20000.png.json"
  "ppm_65535x65535.ppm scene_ppm_65535x65535.ppm.json"
  "gltf_count_2p31.gltf gltf_count_2p31.gltf"
  "gltf_count_2p64.gltf gltf_count_2p64.gltf"
  "buffer_4g.bin gltf_buffer_4g.gltf"
  "model_5g.glb model_5g.glb"
  "obj_index_2p31.obj obj_index_2p31.obj"
  "obj_index_minus_2p31.obj obj_index_minus_2p31.obj"
  "obj_index_minus_2p31_1.obj obj_index_minus_2p31_1.obj"
)
for c in "${cases[@]}"; do
  read -r named input <<<"$c"
  rm -rf out && mkdir out
  set +e
  /usr/bin/time -f "%e %M" -o time.txt "$rendu" "$input" --frames 1 --out out/frame.png -q 2>err.txt
  rc=$?
  set -e
  [[ $rc -eq 1 ]] || fail "$input: exit $rc, not 1: $(cat err.txt)"
  [[ $(wc -l <err.txt) -eq 1 ]] || fail "$input: stderr is not one line: $(cat err.txt)"
  grep -q "^rendu: .*$named" err.txt || fail "$input: the message does not name $named: $(cat err.txt)"
  [[ -z $(ls out) ]] || fail "$input: left output files: $(ls out)"
  read -r seconds kilobytes < <(tail -n 1 time.txt)  # after "Command exited with non-zero status 1"
  awk -v s="$seconds" 'BEGIN { exit !(s < 3.0) }' || fail "$input: took $seconds s (bound 3 s)"
  ((kilobytes < 1048576)) || fail "$input: peak RSS $kilobytes KB (bound 1 GiB)"
  echo "ok: $input: $(cat err.txt) ($seconds s, $((kilobytes / 1024)) MiB)"
done

# Soak: 1000 headless frames peak within 10% of 100 frames' RSS.
if [[ $soak == --no-soak ]]; then
  echo "soak skipped (--no-soak)"
  exit 0
fi
peak() {
  rm -rf soak && /usr/bin/time -f "%M" -o time.txt "$rendu" --frames "$1" --size 96x64 --out soak -q
  cat time.txt
}
rss_100=$(peak 100)
rss_1000=$(peak 1000)
[[ $(ls soak | wc -l) -eq 1000 ]] || fail "the soak run wrote $(ls soak | wc -l) frames, not 1000"
((rss_1000 * 10 <= rss_100 * 11)) || fail "1000 frames peak at $rss_1000 KB, 100 frames at $rss_100 KB: more than 10% apart"
echo "ok: soak: 100 frames peak at $rss_100 KB, 1000 frames at $rss_1000 KB"
