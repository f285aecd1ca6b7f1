#!/usr/bin/env bash
# End-to-end checks of the rendu command line (run by ctest as `cli_end_to_end.sh RENDU_BINARY`): help, usage and
# input errors with their exit codes and one-line messages, headless PNG and JPEG output (one file, numbered frames in a
# folder, or a frame pattern), the names --out refuses,
# --trace in 2D and 3D, --trace-pixel.
set -u
source "$(dirname "$0")/end_to_end.sh" cli_end_to_end "$@"

# The issue's minimal scene.
cat >scene.json <<'EOF'
{"size": [40, 25], "background": [1, 1, 1], "draw": [
  {"point": {"p": [20, 10], "c": [1, 1, 0]}},
  {"line": {"p0": [5, 5], "p1": [12, 9], "c0": [1, 0, 0], "c1": [0, 0, 1]}},
  {"wireframe": {"p": [[15, 12], [2, 17], [6, 3]], "c": [0, 0, 0]}},
  {"triangle": {"p": [[15, 12], [2, 17], [6, 3]], "c": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}},
  {"triangle": {"p": [[2, 2], [30, 5], [10, 20]], "c": [0, 0, 1], "z": [0.2, 0.7, -0.5]}}]}
EOF
printf '{"size": [40, 25], "draw": [{"point": {"p": [20.5, 10], "c": [1, 1, 0]}}]}\n' >bad_key.json
printf '{"size": [40, 25],\n' >bad_syntax.json

# --help: exit 0, documents --frames.
"$rendu" --help >help.out 2>help.err
rc=$?
[ $rc -eq 0 ] || fail "--help exited $rc"
grep -q -- '--frames' help.out || fail "--help does not mention --frames"

# Unknown option: usage error, exit 2, exactly one line on stderr, nothing written.
"$rendu" --no-such-option >unknown.out 2>unknown.err
rc=$?
[ $rc -eq 2 ] || fail "unknown option exited $rc, expected 2"
[ "$(lines unknown.err)" = 1 ] || fail "unknown option printed $(lines unknown.err) lines on stderr, expected 1: $(cat unknown.err)"
grep -q -- '--no-such-option' unknown.err || fail "the usage error does not name the option: $(cat unknown.err)"

# An unknown option followed by a value is named as such (CLI11 alone reported the value as a missing scene file),
# with the option it resembles.
"$rendu" --frames 1 --out near_miss.png --rasterizer scanline scene.json >/dev/null 2>near_miss.err
rc=$?
[ $rc -eq 2 ] || fail "--rasterizer scanline exited $rc, expected 2"
grep -q -- "--rasterizer is not an option (did you mean --raster?)" near_miss.err || fail "--rasterizer scanline said: $(cat near_miss.err)"
[ ! -e near_miss.png ] || fail "an unknown option left an output file"
# --depth-out naming the --out file would replace the frame with the z-buffer.
"$rendu" --frames 1 --out same.png --depth-out ./same.png scene.json >/dev/null 2>same.err
rc=$?
[ $rc -eq 2 ] && grep -q "is the --out file too" same.err || fail "--depth-out = --out: exit $rc, $(cat same.err)"
[ ! -e same.png ] || fail "--depth-out = --out left a file"

# A bad choice: exit 2, one line that names the option, the value and the choices, nothing written.
"$rendu" --frames 1 --out bad_choice.png --shading glossy scene.json >/dev/null 2>bad_choice.err
rc=$?
[ $rc -eq 2 ] || fail "--shading glossy exited $rc, expected 2"
[ "$(lines bad_choice.err)" = 1 ] || fail "--shading glossy printed $(lines bad_choice.err) lines on stderr: $(cat bad_choice.err)"
grep -q -- "--shading: 'glossy' is not one of blinn|flat|gouraud|phong|unlit" bad_choice.err ||
  fail "the error does not name the choices: $(cat bad_choice.err)"
[ ! -e bad_choice.png ] || fail "a bad choice left an output file"

# --export-gltf wants a glTF file name, and writes a whole file or none.
"$rendu" --export-gltf scene.txt scene.json >/dev/null 2>export_bad.err
[ $? -eq 2 ] || fail "--export-gltf scene.txt did not exit 2"
[ ! -e scene.txt ] || fail "--export-gltf scene.txt wrote a file"
"$rendu" -q --export-gltf exported.glb >/dev/null 2>export.err || fail "--export-gltf exported.glb failed: $(cat export.err)"
[ "$(head -c 4 exported.glb)" = glTF ] || fail "exported.glb is not a binary glTF"

# --stats, or the scene key "stats": one JSON line on stdout after the frames, with every counter.
printf '{"size": [48, 32], "meshes": [{"builtin": "sphere"}], "camera": {"orbit": [0, 0, 4]}}\n' >sphere.json
printf '{"size": [48, 32], "meshes": [{"builtin": "sphere"}], "camera": {"orbit": [0, 0, 4]}, "stats": true}\n' >sphere_stats.json
"$rendu" -q --frames 2 --out stats_frames sphere.json --stats >stats.out 2>stats.err || fail "--stats failed: $(cat stats.err)"
"$rendu" -q --frames 2 --out stats_frames2 sphere_stats.json >stats_key.out 2>&1 || fail "\"stats\": true failed"
for out in stats.out stats_key.out; do
  [ "$(lines $out)" = 1 ] || fail "$out: expected one line, got $(cat $out)"
  for key in frames width height ms_median ms_min triangles_in triangles_clipped triangles_culled triangles_drawn fragments_shaded; do
    grep -q "\"$key\": [0-9.]*" $out || fail "$out has no $key: $(cat $out)"
  done
  grep -q '"frames": 2, "width": 48, "height": 32' $out || fail "$out: $(cat $out)"
  grep -q '"triangles_in": 3968' $out || fail "$out: the built-in sphere has 3968 triangles: $(cat $out)"
done

# --data: a scene's relative file is looked up there when it is not beside the scene; SCENE may follow the option.
mkdir -p data_folder
printf 'v -1 -1 -2\nv 1 -1 -2\nv 0 1 -2\nf 1 2 3\n' >data_folder/tri.obj
printf '{"size": [16, 16], "meshes": [{"file": "tri.obj"}], "camera": {"eye": [0, 0, 0], "target": [0, 0, -1]}}\n' >needs_data.json
"$rendu" -q --frames 1 --out with_data.png --data data_folder needs_data.json 2>data.err || fail "--data DIR SCENE failed: $(cat data.err)"
[ -s with_data.png ] || fail "--data DIR SCENE wrote no image"
"$rendu" -q --frames 1 --out without_data.png needs_data.json 2>no_data.err
[ $? -eq 1 ] || fail "a scene whose file is nowhere did not exit 1"
grep -q "needs_data.json: meshes\[0\].file: 'tri.obj' not found beside the scene" no_data.err || fail "no_data: $(cat no_data.err)"
[ ! -e without_data.png ] || fail "a scene whose file is nowhere left an image"

# A crash (here a SIGSEGV sent to a long run) writes the stack to a log file and names it on stderr, as the handout's
# backtrace_log.txt does; the exit status is 128 + the signal.
mkdir -p crash_tmp
TMPDIR="$PWD/crash_tmp" "$rendu" -q --frames 5000 --out crash_frames sphere.json 2>crash.err &
crash_pid=$!
# Once its first frame is written, rendu is past start-up (a sanitizer tree's start-up takes seconds under load) and
# its handler is in place.
for _ in $(seq 200); do [ -e crash_frames/frame_0000.png ] && break; sleep 0.1; done
kill -SEGV "$crash_pid" 2>/dev/null
wait "$crash_pid"
rc=$?
[ $rc -eq 139 ] || fail "a SIGSEGV exited $rc, expected 139"
grep -q "^rendu: crashed (Segmentation fault); stack trace in $PWD/crash_tmp/rendu-backtrace-$crash_pid.txt$" crash.err ||
  fail "the crash message does not name the log: $(cat crash.err)"
log="crash_tmp/rendu-backtrace-$crash_pid.txt"
grep -q "^fatal signal: Segmentation fault" "$log" 2>/dev/null || fail "the crash log does not say the signal"
[ "$(wc -l <"$log" 2>/dev/null || echo 0)" -ge 3 ] || fail "the crash log holds no stack: $(cat "$log" 2>/dev/null)"

# A stack overflow is logged too (the handler runs on its own stack), and the log names each rendu frame's function,
# file and line. RENDU_CRASH_TEST makes rendu crash that way on purpose.
for kind in stack-overflow abort; do
  TMPDIR="$PWD/crash_tmp" RENDU_CRASH_TEST=$kind "$rendu" -q --frames 1 --out crash_$kind.png 2>crash_$kind.err &
  crash_pid=$!
  wait "$crash_pid"
  rc=$?
  want=$([ $kind = abort ] && echo 134 || echo 139)
  [ $rc -eq "$want" ] || fail "$kind exited $rc, expected $want: $(cat crash_$kind.err)"
  log="crash_tmp/rendu-backtrace-$crash_pid.txt"
  grep -q "^rendu: crashed (.*); stack trace in $PWD/$log$" crash_$kind.err || fail "$kind: the message does not name the log: $(cat crash_$kind.err)"
  if command -v addr2line >/dev/null; then
    # The overflow's 64 frames are all the recursion; an abort's reach main.
    if [ $kind = stack-overflow ]; then
      grep -q "^fatal signal: Segmentation fault" "$log" || fail "the overflow's log does not say the signal"
      expect=("overflow_stack.* at .*/app/cli/crash_log\.cpp:[0-9]+")
    else
      expect=("crash_on_purpose.* at .*/app/cli/crash_log\.cpp:[0-9]+" "main at .*/app/main\.cpp:[0-9]+")
    fi
    for e in "${expect[@]}"; do
      grep -qE "$e" "$log" || fail "$kind: the log has no frame matching '$e': $(head -c 2000 "$log")"
    done
  fi
done

# --frames without --out is a usage error too.
"$rendu" --frames 1 scene.json >/dev/null 2>frames_no_out.err
rc=$?
[ $rc -eq 2 ] || fail "--frames without --out exited $rc, expected 2"
[ "$(lines frames_no_out.err)" = 1 ] || fail "--frames without --out printed $(lines frames_no_out.err) lines on stderr"

# Bad scenes: exit 1, one line naming the file (and the key path), and no output file.
for bad in bad_key.json bad_syntax.json; do
  "$rendu" --frames 1 --out "out_$bad.png" "$bad" >/dev/null 2>"$bad.err"
  rc=$?
  [ $rc -eq 1 ] || fail "$bad exited $rc, expected 1"
  [ "$(lines "$bad.err")" = 1 ] || fail "$bad printed $(lines "$bad.err") lines on stderr, expected 1: $(cat "$bad.err")"
  grep -q "$bad" "$bad.err" || fail "the error for $bad does not name the file: $(cat "$bad.err")"
  [ ! -e "out_$bad.png" ] || fail "$bad left an output file"
done
grep -q 'draw\[0\]\.point\.p\[0\]' bad_key.json.err || fail "the error does not name the key path: $(cat bad_key.json.err)"
"$rendu" --frames 3 --out bad_frames bad_key.json >/dev/null 2>&1
[ ! -e bad_frames ] || fail "a bad scene created the output folder"
ls ./*.tmp* >/dev/null 2>&1 && fail "a temporary file was left behind"

# One frame to one PNG file, of the scene's size.
"$rendu" --frames 1 --out one.png scene.json >one.out 2>one.err
rc=$?
[ $rc -eq 0 ] || fail "--frames 1 --out one.png exited $rc: $(cat one.err)"
[ "$(png_size one.png)" = "40 25" ] || fail "one.png is not a 40 x 25 PNG"

# --size overrides the scene's size; --ppm binary writes P6.
"$rendu" --frames 1 --size 64x48 --out sized.png scene.json 2>/dev/null || fail "--size 64x48 failed"
[ "$(png_size sized.png)" = "64 48" ] || fail "sized.png is not 64 x 48"
"$rendu" --frames 1 --ppm binary --out binary.ppm scene.json 2>/dev/null || fail "--ppm binary failed"
[ "$(head -c 2 binary.ppm)" = "P6" ] || fail "--ppm binary did not write P6"
"$rendu" --frames 1 --out ascii.ppm scene.json 2>/dev/null || fail ".ppm output failed"
[ "$(head -c 2 ascii.ppm)" = "P3" ] || fail "the default PPM is not P3"

# Three frames into a folder: frame_0000..0002.png and nothing else.
"$rendu" --frames 3 --out frames scene.json >frames.out 2>frames.err
rc=$?
[ $rc -eq 0 ] || fail "--frames 3 exited $rc: $(cat frames.err)"
for i in 0000 0001 0002; do
  [ "$(png_size "frames/frame_$i.png")" = "40 25" ] || fail "frames/frame_$i.png is missing or not a 40 x 25 PNG"
done
[ "$(ls frames | wc -l | tr -d ' ')" = 3 ] || fail "frames/ holds $(ls frames | tr '\n' ' ')"

# Output names (app/cli/frame_output.h). A frame pattern is filled with each frame's index, its folder created, and
# no folder is named after the pattern.
"$rendu" -q --frames 3 --out 'orbit/f_%04d.png' scene.json 2>pattern.err || fail "--out orbit/f_%04d.png failed: $(cat pattern.err)"
[ "$(ls orbit | tr '\n' ' ')" = "f_0000.png f_0001.png f_0002.png " ] || fail "the pattern wrote: $(ls -R orbit | tr '\n' ' ')"
cmp -s orbit/f_0001.png frames/frame_0001.png || fail "orbit/f_0001.png differs from frames/frame_0001.png"
"$rendu" -q --frames 2 --out 'plain_%d_%%.png' scene.json 2>/dev/null || fail "--out plain_%d_%%.png failed"
[ -e plain_0_%.png ] && [ -e plain_1_%.png ] || fail "%d and %% gave: $(ls plain_* 2>&1 | tr '\n' ' ')"
"$rendu" -q --frames 1 --out 'single_%03d.jpg' scene.json 2>/dev/null || fail "one frame through a pattern failed"
[ -e single_000.jpg ] || fail "one frame through a pattern gave: $(ls single_* 2>&1)"
# An existing folder is a folder, whatever its name; a name ending in / is one too.
mkdir dotted.png
"$rendu" -q --frames 1 --out dotted.png scene.json 2>/dev/null || fail "--out into an existing folder dotted.png failed"
[ -e dotted.png/frame_0000.png ] || fail "the existing folder dotted.png did not get frame_0000.png"
"$rendu" -q --frames 1 --out run.1/ scene.json 2>/dev/null || fail "--out run.1/ failed"
[ -e run.1/frame_0000.png ] || fail "--out run.1/ did not write run.1/frame_0000.png"
"$rendu" -q --frames 2 --out bunny.obj_frames scene.json 2>/dev/null || fail "--out bunny.obj_frames failed"
[ -e bunny.obj_frames/frame_0001.png ] || fail "a dotted name that is no image format is not a folder"
# Names that cannot hold what was asked: exit 2, one line that says what to write instead, nothing left behind.
check_out_error() {  # FRAMES NAME WORDS: the error must contain WORDS
  "$rendu" --frames "$1" --out "$2" scene.json >/dev/null 2>out_name.err
  local rc=$?
  [ $rc -eq 2 ] || fail "--frames $1 --out $2 exited $rc, expected 2"
  [ "$(lines out_name.err)" = 1 ] || fail "--frames $1 --out $2 printed $(lines out_name.err) lines: $(cat out_name.err)"
  grep -q -- "$3" out_name.err || fail "--frames $1 --out $2: the error does not say '$3': $(cat out_name.err)"
  [ ! -e "$2" ] || fail "--frames $1 --out $2 left $2 behind"
}
check_out_error 1 picture.gif ".gif is not an image format rendu writes"
check_out_error 1 picture.gif "frame pattern such as"
check_out_error 2 '100%%.png' "one file for 2 frames"
check_out_error 2 x.png "one file for 2 frames: name a folder"
check_out_error 24 orbit.mp4 ".mp4 is not an image format rendu writes"
check_out_error 3 'bad_%s.png' "a frame pattern takes %d"
check_out_error 3 'two_%d_%d.png' "one %d"
check_out_error 3 'no_ext_%d' "must end in .png, .jpg, .ppm, .bmp or .tga"
check_out_error 3 '50%.png' "write %% for a percent sign"

# Without a conversion, %% is a percent sign of the name: 100%%.png is the file 100%.png.
"$rendu" -q --frames 1 --out '100%%.png' scene.json 2>/dev/null || fail "--out 100%%.png failed"
[ "$(png_size '100%.png')" = "40 25" ] || fail "--out 100%%.png did not write the file 100%.png: $(ls -d 100* 2>&1)"
# BMP (24-bit) and TGA (run-length encoded) through stb_image_write; test_image_io reads their pixels back.
"$rendu" -q --frames 1 --out picture.bmp scene.json 2>/dev/null || fail "--out picture.bmp failed"
[ "$(head -c 2 picture.bmp)" = "BM" ] || fail "picture.bmp is not a BMP"
"$rendu" -q --frames 2 --out 'orbit_%d.tga' scene.json 2>/dev/null || fail "--out orbit_%d.tga failed"
[ "$(od -An -tu1 -j2 -N1 orbit_1.tga | tr -d ' ')" = 10 ] || fail "orbit_1.tga is not a run-length encoded true-colour TGA"

# Options that shape something this run does not do: exit 2, one line, nothing written.
check_usage_error() {  # WORDS ARGS...: rendu ARGS must fail with exit 2 and one line containing WORDS
  local words=$1
  shift
  rm -rf unwritten
  "$rendu" "$@" >/dev/null 2>usage.err
  local rc=$?
  [ $rc -eq 2 ] || fail "rendu $* exited $rc, expected 2"
  [ "$(lines usage.err)" = 1 ] || fail "rendu $* printed $(lines usage.err) lines: $(cat usage.err)"
  grep -q -- "$words" usage.err || fail "rendu $*: the error does not say '$words': $(cat usage.err)"
  [ ! -e unwritten ] && [ ! -e unwritten.png ] || fail "rendu $* left a file behind"
}
check_usage_error "--ppm shapes .ppm files" --frames 1 --out unwritten.png --ppm binary scene.json
check_usage_error "drop --ppm ascii" --frames 1 --out - --ppm ascii scene.json
check_usage_error "--compression shapes .png files" --frames 1 --out unwritten.ppm --compression small scene.json
check_usage_error "--compression shapes .png files" --frames 1 --out - --compression fast scene.json
check_usage_error "is outside the 40x25 image" --frames 1 --out unwritten.png --trace-pixel 40,0 scene.json
check_usage_error "add --frames 1 --out FILE" --trace scene.json
check_usage_error "add --frames 1 --out FILE" --trace-pixel 1,1 scene.json
# Each is fine where its format is written.
"$rendu" -q --frames 1 --out - --ppm binary scene.json | head -c 2 | grep -q P6 || fail "--out - --ppm binary failed"
"$rendu" -q --frames 1 --out small.ppm --depth-out small_depth.png --compression small scene.json 2>/dev/null ||
  fail "--compression with a .png --depth-out failed"

# --depth-out writes the z-buffer image; with the handout's mapping gray = 255 (z + 1) / 2, so the vertices of the
# depth-tested triangle (z 0.2, 0.7, -0.5) are 153, 217 and 64, and an empty pixel (z = +1) is white.
"$rendu" --frames 1 --out d.png --depth-out depth.png --depth-map handout scene.json 2>/dev/null || fail "--depth-out failed"
[ "$(png_size depth.png)" = "40 25" ] || fail "depth.png is not a 40 x 25 PNG"
"$rendu" --frames 1 --out d.png --depth-out depth.ppm --depth-map handout scene.json 2>/dev/null || fail "--depth-out .ppm failed"
# Red sample of pixel (x, y) in a P3 file with one header token per field (as rendu writes it).
p3_red() { tr -s ' \n' '\n\n' <"$1" | awk -v i=$((4 + 3 * ($2 + 40 * $3))) 'NR == i + 1 { print; exit }'; }
depths="$(p3_red depth.ppm 2 2) $(p3_red depth.ppm 30 5) $(p3_red depth.ppm 10 20) $(p3_red depth.ppm 39 24)"
[ "$depths" = "153 217 64 255" ] || fail "--depth-map handout gives '$depths' at the triangle's vertices and a corner"

# --trace prints the scanline table of the handout triangle: rows y=3..17 in order.
"$rendu" --frames 1 --trace --out traced.png scene.json >trace.out 2>trace.err || fail "--trace failed: $(cat trace.err)"
rows=$(awk '/^draw\[3\] triangle/ {on = 1; next} /^draw\[/ {on = 0} on && /^  y=/ {sub(/^  y=/, ""); print $1}' trace.out | tr '\n' ' ')
[ "$rows" = "3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 " ] || fail "--trace scanline rows of the handout triangle are '$rows'"
grep -q '^  y=12 .*right (15,12)' trace.out || fail "--trace row 12 does not end at the vertex (15,12)"
grep -q '^draw\[1\] line (5,5) -> (12,9)' trace.out || fail "--trace does not list the line"
grep -q '(12,9) alpha=1 c=(0,0,1)$' trace.out || fail "--trace does not give the last pixel of the line with alpha=1 and c1"

# A .jpg output is a JPEG (SOI marker FF D8 FF) of the scene.
"$rendu" --frames 1 --out picture.jpg scene.json 2>jpg.err || fail "--out picture.jpg failed: $(cat jpg.err)"
[ "$(od -An -tx1 -N3 picture.jpg | tr -d ' \n')" = "ffd8ff" ] || fail "picture.jpg is not a JPEG"

# --trace on a one-triangle 3D scene prints each vertex's way to the screen and the frame's lighting constants;
# --trace-pixel prints one fragment; a malformed pixel is a usage error.
cat >tri3d.json <<'EOF'
{"size": [64, 64], "meshes": [{"triangles": {"positions": [[-1, -1, -2], [1, -1, -2], [0, 1, -2]]}, "color": [1, 0.5, 0.25]}],
 "camera": {"eye": [0, 0, 0], "target": [0, 0, -1]}, "projection": {"fov": 60, "near": 0.1, "far": 20}, "shading": "gouraud"}
EOF
"$rendu" --frames 1 --trace --trace-pixel 32,32 --out tri3d.png tri3d.json >trace3d.out 2>trace3d.err ||
  fail "--trace on 3D failed: $(cat trace3d.err)"
[ "$(grep -c '^  vertex ' trace3d.out)" = 3 ] || fail "--trace lists $(grep -c '^  vertex ' trace3d.out) vertices, expected 3"
grep -q '^    clip  (-1.73205, -1.73205, 1.8191, 2)$' trace3d.out || fail "--trace vertex 0 clip: $(grep -m1 'clip' trace3d.out)"
grep -q '^frame 64x64, shading gouraud, Ka 0.2 Kd 0.8 Ks 0.6 es 128' trace3d.out || fail "--trace frame line: $(head -1 trace3d.out)"
grep -q '^fragment (32, 32): mesh\[0\] triangle\[0\]' trace3d.out || fail "--trace-pixel 32,32: $(grep fragment trace3d.out)"
"$rendu" --frames 1 --trace-pixel 32 --out tri3d.png tri3d.json >/dev/null 2>pixel.err
[ $? -eq 2 ] || fail "--trace-pixel 32 did not exit 2"
grep -q -- "--trace-pixel: expected X,Y" pixel.err || fail "--trace-pixel 32: $(cat pixel.err)"

# Calibrated cameras: a pose file gives frame i pose i; its first pose given alone draws the same frame 0; a file
# shorter than --frames, or with a pose that is not rigid, is one line naming it, exit 1, nothing written.
cat >poses.txt <<'EOF'
# camera-to-world, OpenCV axes: at (0, 0, 3) looking down -z, then at (3, 0, 0) looking down -x
1 0 0 0   0 -1 0 0   0 0 -1 3   0 0 0 1
0 0 -1 3  0 -1 0 0  -1 0 0 0
EOF
"$rendu" -q --frames 2 --size 64x48 --intrinsics 60,60,31.5,23.5 --pose poses.txt --out posed/ tri3d.json 2>pose.err ||
  fail "--pose poses.txt failed: $(cat pose.err)"
"$rendu" -q --frames 1 --size 64x48 --intrinsics 60,60,31.5,23.5 --pose "1 0 0 0 0 -1 0 0 0 0 -1 3 0 0 0 1" --out posed_0.png tri3d.json ||
  fail "--pose with 16 numbers failed"
cmp -s posed/frame_0000.png posed_0.png || fail "frame 0 of the pose file differs from its first pose given alone"
cmp -s posed/frame_0000.png posed/frame_0001.png && fail "the two poses drew the same frame"
"$rendu" --frames 3 --intrinsics 60,60,31.5,23.5 --pose poses.txt --out unposed/ tri3d.json >/dev/null 2>pose.err
[ $? -eq 1 ] && [ "$(lines pose.err)" = 1 ] && grep -q '2 camera poses for 3 frames' pose.err && [ ! -e unposed ] ||
  fail "a pose file shorter than --frames: $(cat pose.err)"
printf '1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n2 0 0 0 0 1 0 0 0 0 1 0\n' >scaled.txt
"$rendu" --frames 2 --pose scaled.txt --out unposed/ tri3d.json >/dev/null 2>pose.err
[ $? -eq 1 ] && grep -q 'scaled.txt:2: not a rigid camera-to-world transform: axis 0 has length' pose.err ||
  fail "a scaled pose in a file: $(cat pose.err)"
"$rendu" --frames 1 --intrinsics 60,-1,31.5,23.5 --out unposed.png tri3d.json >/dev/null 2>pose.err
[ $? -eq 2 ] && grep -q 'focal lengths FX and FY must be positive' pose.err || fail "a negative focal length: $(cat pose.err)"

# --aov: the buffers beside each frame, named after it; the scene key does the same; bad names and options that
# would write nothing are one line, exit 2, nothing written.
"$rendu" -q --frames 2 --aov depth,mesh_id --aov-png --out aov/ tri3d.json 2>aov.err || fail "--aov failed: $(cat aov.err)"
for f in frame_0000.png frame_0000.depth.exr frame_0000.depth.png frame_0000.mesh_id.exr frame_0000.mesh_id.png frame_0001.depth.exr; do
  [ -s "aov/$f" ] || fail "--aov did not write aov/$f: $(ls aov)"
done
[ "$(ls aov | wc -l)" = 10 ] || fail "--aov wrote $(ls aov | wc -l) files, want 10: $(ls aov)"
[ "$(head -c 4 aov/frame_0000.depth.exr | od -An -tx1 | tr -d ' ')" = 762f3101 ] || fail "frame_0000.depth.exr is not an OpenEXR file"
file aov/frame_0000.depth.png | grep -q '16-bit grayscale' || fail "the depth preview: $(file aov/frame_0000.depth.png)"
sed 's/"shading": "gouraud"}/"shading": "gouraud", "aov": ["normal"]}/' tri3d.json >tri3d_aov.json
"$rendu" -q --frames 1 --out keyed.png tri3d_aov.json || fail "the scene key aov failed"
[ -s keyed.normal.exr ] && [ ! -e keyed.depth.exr ] || fail "the scene key aov [\"normal\"] wrote: $(ls keyed.*)"
check_usage_error "--aov: unknown buffer 'colour'; the buffers are depth, normal" --frames 1 --aov depth,colour --out unwritten.png tri3d.json
check_usage_error "add --frames N --out FILE" --aov depth tri3d.json
check_usage_error "--out - writes none" --frames 1 --aov depth --out - tri3d.json
check_usage_error "--out - writes none" --frames 1 --out - tri3d_aov.json
check_usage_error "none is asked for: add --aov LIST" --frames 1 --aov-png --out unwritten.png tri3d.json
check_usage_error "--view wireframe fills none" --frames 1 --aov depth --view wireframe --out unwritten.png tri3d.json
check_usage_error "--view overdraw tests no depth" --frames 1 --aov mesh_id --view overdraw --out unwritten.png tri3d.json
# A buffer that cannot be written takes the frame's other files with it: exit 1, one line, nothing left.
mkdir -p held && mkdir held/f.mesh_id.exr
"$rendu" --frames 1 --aov depth,mesh_id,uv --out held/f.png tri3d.json >/dev/null 2>aov.err
[ $? -eq 1 ] && [ "$(lines aov.err)" = 1 ] && grep -q 'held/f.mesh_id.exr' aov.err || fail "an unwritable buffer: $(cat aov.err)"
[ "$(ls held)" = f.mesh_id.exr ] || fail "an unwritable buffer left files behind: $(ls held)"
sed 's/"aov": \["normal"\]/"aov": ["normal", "albedo"]/' tri3d_aov.json >tri3d_bad_aov.json
"$rendu" --frames 1 --out unwritten.png tri3d_bad_aov.json >/dev/null 2>aov.err
[ $? -eq 1 ] && [ "$(lines aov.err)" = 1 ] && grep -q 'tri3d_bad_aov.json: aov\[1\]: expected one of depth, normal' aov.err && [ ! -e unwritten.png ] ||
  fail "an unknown buffer in the scene: $(cat aov.err)"

finish
