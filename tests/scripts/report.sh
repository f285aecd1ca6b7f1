#!/usr/bin/env bash
# End-to-end checks of `rendu report` (run by ctest as `report.sh RENDU_BINARY`): a quick run at a small size writes
# report.csv (the exact header, one row per scene and variant), report.md, error_vs_time.png (a PNG of at least
# 1024 x 768) and one heat map per row; the figures say what they must on the thin-features scene; bad arguments fail
# with one line and write nothing.
set -u
source "$(dirname "$0")/end_to_end.sh" report "$@"

"$rendu" report --help >help.out 2>&1 || fail "report --help exited $?"
for word in ground truth 8 x 8 report.csv error_vs_time.png --quick --size --out msaa4_sample_shading half_res; do
  grep -q -- "$word" help.out || fail "report --help does not mention $word"
done
"$rendu" --help | grep -q 'rendu report' || fail "rendu --help does not mention the report command"

start=$(date +%s)
"$rendu" report --quick --size 64x48 --out out 2>progress.err || fail "report --quick exited $?: $(tail -3 progress.err)"
echo "report --quick --size 64x48 took $(($(date +%s) - start)) s" >&2
grep -q '^rendu report: [0-9]*/[0-9]* done, .* s, ETA [0-9]* s; thin_features: ground truth$' progress.err ||
  fail "no progress line with done/total, ETA and the scene on stderr: $(head -3 progress.err)"
# Each scene's first step is always said; later steps name the variant (at most a line a second in a log).
grep -q '^rendu report: [0-9]*/[0-9]* done in .* s; wrote out/report.md' progress.err || fail "no closing progress line: $(tail -1 progress.err)"
# On a terminal the line is updated at every step (util-linux's script gives the run one).
if command -v script >/dev/null; then
  script -qec "'$rendu' report --quick --size 32x24 --out tty_out" /dev/null >tty.out 2>&1
  tr '\r' '\n' <tty.out | grep -q '^rendu report: [0-9]*/[0-9]* done, .* s, ETA [0-9]* s; thin_features: msaa4, timing round 2/3' ||
    fail "no in-place progress naming the variant on a terminal: $(tr '\r' '\n' <tty.out | tail -2)"
fi

header='scene,variant,samples,ms_median,rmse,psnr_db,max_abs,pct_over_2'
[ "$(head -c ${#header} out/report.csv)" = "$header" ] || fail "report.csv header: $(head -1 out/report.csv)"
scenes=$(tail -n +2 out/report.csv | cut -d, -f1 | sort -u | wc -l)
variants=$(tail -n +2 out/report.csv | cut -d, -f2 | sort -u | wc -l)
rows=$(($(lines out/report.csv) - 1))
[ "$scenes" = 5 ] || fail "report.csv has $scenes scenes, expected 5"
[ "$variants" -ge 12 ] || fail "report.csv has $variants variants, expected at least 12"
[ "$rows" = $((scenes * variants)) ] || fail "report.csv has $rows rows for $scenes scenes x $variants variants"
[ "$(tail -n +2 out/report.csv | cut -d, -f1,2 | sort -u | wc -l)" = "$rows" ] || fail "report.csv repeats a scene and variant"
for v in default flat gouraud blinn affine scanline nearest bilinear trilinear msaa2 msaa4 msaa8 msaa16 msaa4_sample_shading half_res depth_reversed; do
  grep -q "^thin_features,$v," out/report.csv || fail "report.csv has no thin_features,$v row"
done

field() { awk -F, -v s="$1" -v v="$2" -v c="$3" '$1 == s && $2 == v { print $c }' out/report.csv; }
default_rmse=$(field thin_features default 5)
half_rmse=$(field thin_features half_res 5)
awk -v d="$default_rmse" 'BEGIN { exit !(d > 0) }' || fail "default's rmse on thin_features is $default_rmse, expected > 0"
awk -v d="$default_rmse" -v h="$half_rmse" 'BEGIN { exit !(h > d) }' ||
  fail "half_res's rmse on thin_features ($half_rmse) is not above default's ($default_rmse)"
[ "$(field thin_features msaa16 3)" = 16 ] || fail "msaa16's samples column is $(field thin_features msaa16 3)"
[ "$(field thin_features half_res 3)" = 0.25 ] || fail "half_res's samples column is $(field thin_features half_res 3)"
awk -F, 'NR > 1 && !($4 > 0) { bad = 1 } END { exit bad }' out/report.csv || fail "a row has no time"
awk -F, 'NR > 1 { n[$1] += $14 } END { for (s in n) if (n[s] < 1) exit 1 }' out/report.csv || fail "a scene has no Pareto front"

[ -s out/report.md ] || fail "no report.md"
for s in builtin checker_horizon thin_features phong_sphere dense_torus; do
  grep -q "^## $s" out/report.md || fail "report.md has no section $s"
done
grep -q '^## How to read it' out/report.md || fail "report.md has no 'How to read it'"
grep -q '| thin_features\|| half_res |' out/report.md || fail "report.md has no table rows"

size=$(png_size out/error_vs_time.png) || fail "error_vs_time.png is not a PNG"
read -r w h <<<"${size:-0 0}"
[ "$w" -ge 1024 ] && [ "$h" -ge 768 ] || fail "error_vs_time.png is $w x $h, expected at least 1024 x 768"

heat=$(find out/heat -name '*.png' | wc -l)
[ "$heat" = "$rows" ] || fail "$heat heat maps for $rows rows"
[ "$(png_size out/heat/thin_features_half_res.png)" = "64 48" ] || fail "heat map size: $(png_size out/heat/thin_features_half_res.png)"
[ -z "$(find out -name '*.tmp*')" ] || fail "temporary files left: $(find out -name '*.tmp*')"

# A scene file replaces the built-in scenes and is named by its stem; -q silences the progress.
printf '{"size": [20, 20], "meshes": [{"builtin": "sphere"}], "camera": {"orbit": [0, 0, 4]}}\n' >my_ball.json
"$rendu" report -q --quick --size 32x24 --out one my_ball.json >one.out 2>one.err || fail "report SCENE exited $?: $(cat one.err)"
[ ! -s one.err ] || fail "-q still printed: $(cat one.err)"
[ "$(tail -n +2 one/report.csv | cut -d, -f1 | sort -u)" = my_ball ] || fail "SCENE rows: $(cut -d, -f1 one/report.csv | sort -u | tr '\n' ' ')"

# Bad arguments: one line naming the problem, a non-zero exit, no output folder.
check_bad() {  # NAME EXPECTED_STATUS PATTERN ARGS...
  local name=$1 status=$2 pattern=$3
  shift 3
  "$rendu" report --quick --size 16x16 --out "bad_$name" "$@" >"$name.out" 2>"$name.err"
  local rc=$?
  [ $rc -eq "$status" ] || fail "$name: exited $rc, expected $status: $(cat "$name.err")"
  [ "$(lines "$name.err")" = 1 ] || fail "$name: $(lines "$name.err") lines on stderr: $(cat "$name.err")"
  grep -q -- "$pattern" "$name.err" || fail "$name: the error does not say '$pattern': $(cat "$name.err")"
  [ ! -e "bad_$name" ] || fail "$name: left an output folder"
}
printf '{"size": [20, 20], "meshes": [{"builtin": "sphere"}],\n' >broken.json
printf '{"size": [20, 20], "meshes": [{"builtin": "teapot"}]}\n' >bad_key.json
printf '{"size": [20, 20], "draw": [{"point": {"p": [2, 2], "c": [1, 1, 0]}}]}\n' >flat.json
check_bad unknown_option 2 '--no-such-option' --no-such-option
check_bad missing_scene 2 'nope.json' nope.json
check_bad broken_scene 1 'broken.json' broken.json
check_bad bad_key 1 'bad_key.json' bad_key.json
check_bad flat_scene 1 'flat.json' flat.json
check_bad bad_size 2 '--size' --size 4x4
check_bad bad_size_text 2 '--size' --size big
echo not a folder >a_file
"$rendu" report --quick --size 16x16 --out a_file/sub >out_bad.out 2>out_bad.err
rc=$?
[ $rc -eq 1 ] || fail "--out a_file/sub exited $rc, expected 1"
[ "$(lines out_bad.err)" = 1 ] || fail "--out a_file/sub: $(cat out_bad.err)"
grep -q 'a_file/sub: cannot create the output folder' out_bad.err || fail "--out a_file/sub: $(cat out_bad.err)"

finish
