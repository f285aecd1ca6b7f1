#!/usr/bin/env bash
# --frame-range and --out - end to end: a range writes exactly its frames, under their index in the whole orbit and
# byte-identical to a full run's (into a folder or through a frame pattern); the P6 stream holds the same frames back to back, its first one the same bytes as a
# one-frame .ppm; bad ranges are usage errors (exit 2, one line); progress lines on stderr have their form, and -q prints none.
set -euo pipefail
rendu=$1
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

size=96x64
"$rendu" --frames 6 --size $size --out "$d/full" -q
"$rendu" --frames 6 --frame-range 2:5 --size $size --out "$d/part" -q
[ "$(ls "$d/part" | tr '\n' ' ')" = "frame_0002.png frame_0003.png frame_0004.png " ] || fail "range 2:5 wrote: $(ls "$d/part")"
for i in 2 3 4; do cmp -s "$d/full/frame_000$i.png" "$d/part/frame_000$i.png" || fail "frame $i of the range differs from the full run"; done
# The frames differ from each other (the camera orbits), so equal files above are not a coincidence of a still scene.
! cmp -s "$d/full/frame_0002.png" "$d/full/frame_0003.png" || fail "frames 2 and 3 are the same image"

# A frame pattern keeps each frame's index in the whole orbit too, with the same bytes.
"$rendu" --frames 6 --frame-range 2:5 --size $size --out "$d/pattern/f%02d.png" -q
[ "$(ls "$d/pattern" | tr '\n' ' ')" = "f02.png f03.png f04.png " ] || fail "range 2:5 through a pattern wrote: $(ls "$d/pattern")"
for i in 2 3 4; do cmp -s "$d/full/frame_000$i.png" "$d/pattern/f0$i.png" || fail "frame $i through the pattern differs from the full run"; done
# One frame of a range names one file.
"$rendu" --frames 6 --frame-range 3:4 --size $size --out "$d/three.png" -q
cmp -s "$d/full/frame_0003.png" "$d/three.png" || fail "--frame-range 3:4 --out three.png differs from frame 3"

"$rendu" --frames 6 --size $size --out - -q > "$d/all.ppm"
frame_bytes=$(( $(printf 'P6\n96 64\n255\n' | wc -c) + 96 * 64 * 3 ))
[ "$(stat -c %s "$d/all.ppm")" -eq $((6 * frame_bytes)) ] || fail "the stream of 6 frames has $(stat -c %s "$d/all.ppm") bytes, not $((6 * frame_bytes))"
"$rendu" --frames 1 --size $size --out "$d/one.ppm" --ppm binary -q
cmp -s "$d/one.ppm" <(head -c $frame_bytes "$d/all.ppm") || fail "the stream's frame 0 differs from a one-frame P6 file"
"$rendu" --frames 6 --frame-range 2:5 --size $size --out - -q > "$d/part.ppm"
cmp -s "$d/part.ppm" <(tail -c +$((2 * frame_bytes + 1)) "$d/all.ppm" | head -c $((3 * frame_bytes))) || fail "the streamed range 2:5 differs from frames 2-4 of the whole stream"

for bad in "5:5" "4:2" "3:7" "a:b" "3" "-1:2"; do
  set +e
  "$rendu" --frames 6 --frame-range="$bad" --size $size --out "$d/bad" 2> "$d/err"
  rc=$?
  set -e
  [ $rc -eq 2 ] || fail "--frame-range $bad exited $rc, not 2"
  [ "$(wc -l < "$d/err")" -eq 1 ] || fail "--frame-range $bad printed $(wc -l < "$d/err") lines on stderr"
  grep -q -- "--frame-range" "$d/err" || fail "--frame-range $bad: the error does not name the option: $(cat "$d/err")"
done
[ ! -e "$d/bad" ] || fail "a bad range left an output folder"
set +e; "$rendu" --frame-range 0:1 2> "$d/err"; rc=$?; set -e
[ $rc -eq 2 ] && grep -q "needs --frames" "$d/err" || fail "--frame-range without --frames: exit $rc, $(cat "$d/err")"

# A reader that stops early: a clean error naming stdout, exit 1, not a silent SIGPIPE death.
set +e; "$rendu" --frames 50 --size $size --out - -q 2> "$d/err" | head -c 10 > /dev/null; rc=${PIPESTATUS[0]}; set -e
[ $rc -eq 1 ] && grep -q "cannot write frame" "$d/err" || fail "a closed pipe gave exit $rc and: $(cat "$d/err")"

# Progress: its rule (nothing in the first second, a line per tenth into a file) is test_app's Progress.*, with the
# clock given. Here, on a run of over a second, what does reach stderr has that form; -q prints nothing.
"$rendu" --frames 10 --size 1600x1200 --compression small --out "$d/long" 2> "$d/progress"
if grep -v -Eq '^rendu: frame [0-9]+/10 \([0-9]+%\), [0-9.]+ fps, ETA [0-9.]+ s$' "$d/progress"; then
  fail "stderr holds other lines than progress: $(cat "$d/progress")"
fi
"$rendu" --frames 10 --size 1600x1200 --compression small --out "$d/long" -q 2> "$d/quiet"
[ ! -s "$d/quiet" ] || fail "-q still printed: $(cat "$d/quiet")"
echo "frame ranges, the P6 stream, range errors and progress: all as expected"
