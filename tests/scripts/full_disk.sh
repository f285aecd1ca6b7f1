#!/usr/bin/env bash
# A full disk: frames written into a 300 KB tmpfs until it fills. rendu must stop with exit 1 and one line that names
# the frame and says "No space left on device", keep every frame before it whole, and leave no partial file.
# Mounting needs root and a kernel that allows it here; otherwise the test is skipped (exit 77), saying why.
# Usage: full_disk.sh RENDU
set -euo pipefail
rendu=$(realpath "$1")
work=$(mktemp -d)
disk="$work/disk"
mkdir -p "$disk"
cleanup() {
  mountpoint -q "$disk" && umount "$disk"
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

if [[ $(id -u) -ne 0 ]] || ! mount -t tmpfs -o size=300k tmpfs "$disk" 2>/dev/null; then
  echo "skipped: cannot mount a small tmpfs here (needs root and mount permission)"
  exit 77
fi
set +e
"$rendu" --frames 40 --size 320x240 --compression small --out "$disk/f" -q 2>"$work/err.txt"
rc=$?
set -e
[[ $rc -eq 1 ]] || fail "exit $rc, not 1: $(cat "$work/err.txt")"
[[ $(wc -l <"$work/err.txt") -eq 1 ]] || fail "stderr is not one line: $(cat "$work/err.txt")"
grep -q "^rendu: $disk/f/frame_[0-9]*\.png: .*No space left on device$" "$work/err.txt" ||
  fail "the message does not name the frame and the cause: $(cat "$work/err.txt")"
frames=("$disk"/f/*)
((${#frames[@]} > 0)) || fail "no frame was written before the disk filled"
for f in "${frames[@]}"; do
  [[ $(basename "$f") =~ ^frame_[0-9]{4}\.png$ ]] || fail "a file that is not a whole frame was left: $f"
  file "$f" | grep -q "PNG image data, 320 x 240" || fail "$f is not a whole PNG: $(file "$f")"
done
echo "ok: $(cat "$work/err.txt"); ${#frames[@]} whole frames before it"
