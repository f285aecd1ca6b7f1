#!/usr/bin/env bash
# `rendu compare` end to end (run by ctest as `compare_end_to_end.sh RENDU_BINARY`): equal frames pass, frames drawn
# another way differ with the figures and exit 1, tolerances let them pass, each kind of trouble exits 2 with one
# line naming the file, --heat writes maps of the pairs that differ only, --json and --junit parse.
set -u
source "$(dirname "$0")/end_to_end.sh" compare_end_to_end "$@"
expect_status() {  # STATUS ARGS...: rendu compare ARGS must exit STATUS; its stdout and stderr are left in out, err
  local want=$1
  shift
  "$rendu" compare "$@" >out 2>err
  local rc=$?
  [ $rc -eq "$want" ] || fail "rendu compare $* exited $rc, expected $want: $(cat out err)"
}

# The same orbit twice, and once with Gouraud shading: equal pairs, and pairs that differ near the highlights.
"$rendu" -q --frames 3 --size 96x72 --out golden/ || fail "rendering golden/ failed"
"$rendu" -q --frames 3 --size 96x72 --out same/ || fail "rendering same/ failed"
"$rendu" -q --frames 3 --size 96x72 --shading gouraud --out other/ || fail "rendering other/ failed"

expect_status 0 golden/frame_0000.png same/frame_0000.png
grep -q '^frame_0000.png: ok: max 0, rmse 0, PSNR inf dB, 0% off, SSIM 1.000000$' out || fail "equal images: $(cat out)"
grep -q '^rendu compare: 1 pair, 1 within tolerance, 0 different, 0 in trouble$' out || fail "summary of one pair: $(cat out)"
expect_status 0 golden same
[ "$(grep -c ': ok: ' out)" = 3 ] || fail "three equal frames: $(cat out)"

expect_status 1 golden other --heat heat --junit report.xml
[ "$(grep -c ': different: max ' out)" = 3 ] || fail "three frames drawn with Gouraud should differ: $(cat out)"
for f in frame_0000 frame_0001 frame_0002; do
  [ "$(od -An -tx1 -N8 "heat/$f.png" | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "--heat did not write heat/$f.png"
done
python3 - report.xml <<'EOF' || fail "report.xml is not the JUnit report expected"
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
suite = root.find("testsuite")
cases = suite.findall("testcase")
assert root.get("tests") == "3" and root.get("failures") == "3" and root.get("errors") == "0", root.attrib
assert [c.get("name") for c in cases] == ["frame_0000.png", "frame_0001.png", "frame_0002.png"]
assert all(c.find("failure") is not None and "SSIM" in c.find("failure").get("message") for c in cases)
EOF
# A tolerance the smallest difference meets, by each criterion, and one none meets.
max0=$(sed -n 's/^frame_0000.png: different: max \([0-9]*\),.*/\1/p' out)
[ -n "$max0" ] && [ "$max0" -gt 0 ] || fail "no max difference for frame_0000: $(cat out)"
expect_status 1 golden/frame_0000.png other/frame_0000.png --threshold $((max0 - 1))
expect_status 0 golden/frame_0000.png other/frame_0000.png --threshold "$max0"
expect_status 0 golden/frame_0000.png other/frame_0000.png --max-pct 100
expect_status 0 golden/frame_0000.png other/frame_0000.png --max-rmse 255
expect_status 1 golden/frame_0000.png other/frame_0000.png --min-ssim 1
expect_status 0 golden/frame_0000.png other/frame_0000.png --min-ssim 0.5
# Equal pairs write no heat map.
rm -rf heat
expect_status 0 golden same --heat heat
[ -z "$(ls heat)" ] || fail "--heat wrote maps of equal pairs: $(ls heat)"

# --json: one object a pair and a summary, with the same figures.
expect_status 1 golden other --json
python3 - out <<'EOF' || fail "--json output is not one object a pair and a summary: $(cat out)"
import json, sys
rows = [json.loads(line) for line in open(sys.argv[1])]
pairs, summary = rows[:-1], rows[-1]["summary"]
assert [p["name"] for p in pairs] == ["frame_0000.png", "frame_0001.png", "frame_0002.png"]
assert all(p["status"] == "different" and p["max_abs"] > 0 and 0 < p["ssim"] < 1 for p in pairs), pairs
assert summary == {"pairs": 3, "ok": 0, "different": 3, "trouble": 0}, summary
EOF

# Trouble: exit 2, one line naming the file, and the other pairs still compared.
cp -r same partial
rm partial/frame_0002.png
expect_status 2 golden partial
[ "$(lines err)" = 1 ] && grep -q 'partial/frame_0002.png: missing (golden/frame_0002.png is there)' err || fail "a frame on one side: $(cat err)"
[ "$(grep -c ': ok: ' out)" = 2 ] || fail "the two frames on both sides are compared too: $(cat out)"
expect_status 2 golden/frame_0000.png nowhere.png
[ "$(lines err)" = 1 ] && grep -q 'nowhere.png: no such file or folder' err || fail "a missing file: $(cat err)"
"$rendu" -q --frames 1 --size 48x36 --out small.png
expect_status 2 golden/frame_0000.png small.png
grep -q 'small.png: 48x36, but golden/frame_0000.png is 96x72' err || fail "sizes that differ: $(cat err)"
printf 'P6\n4 4\n255\nshort' >broken.ppm
expect_status 2 golden/frame_0000.png broken.ppm
[ "$(lines err)" = 1 ] && grep -q 'broken.ppm' err || fail "an unreadable file: $(cat err)"
expect_status 2 golden small.png
grep -q 'is a folder and small.png a file' err || fail "a folder against a file: $(cat err)"
mkdir empty1 empty2
expect_status 2 empty1 empty2
grep -q 'no .png, .jpg or .ppm image in either' err || fail "two empty folders: $(cat err)"
expect_status 2 golden
grep -q 'actual is required' err || fail "one argument: $(cat err)"
expect_status 2 golden same --threshold -1
expect_status 2 golden same --min-ssim 2

finish
