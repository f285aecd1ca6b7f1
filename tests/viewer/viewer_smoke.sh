#!/usr/bin/env bash
# The viewer end to end (run by ctest as `viewer_smoke.sh MODE RENDU CHECK_SCREENSHOT`):
#   screenshot  under Xvfb: the default scene and the panels show; a replayed drag, wheel and R key move the camera;
#               resizing and minimising do not crash; the OpenGL view shows the scene, the diff view is black and
#               reports PSNR >= 40 dB; frames are rendered only when something changed; the Handout panel opens
#               the handout's scenes
#   xdotool     under Xvfb: a real X pointer drag (xdotool) orbits the camera, Escape closes the window
#   headless    without a display: --frames never needs one, `rendu` alone falls back to a headless render
# Exit 77 (ctest: skipped) when a tool the mode needs is not installed (scripts/install-deps.sh --test installs them).
set -u

mode=${1:?usage: viewer_smoke.sh screenshot|xdotool|headless RENDU CHECK_SCREENSHOT}
rendu=${2:?missing RENDU}
check=${3:?missing CHECK_SCREENSHOT}
rendu=$(cd "$(dirname "$rendu")" && pwd)/$(basename "$rendu")
check=$(cd "$(dirname "$check")" && pwd)/$(basename "$check")
work=$(mktemp -d "${TMPDIR:-/tmp}/rendu_viewer.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
# The viewer remembers its window layout in $XDG_CONFIG_HOME/rendu/imgui.ini: the test's own, not the user's.
export XDG_CONFIG_HOME=$work/config

failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
need() { command -v "$1" >/dev/null || { echo "SKIP: $1 is not installed (scripts/install-deps.sh --test)"; exit 77; }; }
# One X server per run, 1280x720 like the default window.
xvfb() { timeout 90 xvfb-run -a -s '-screen 0 1280x720x24' "$@"; }
# The "camera azimuth A elevation E distance D ..." line the viewer prints when it closes: field N of it.
camera_field() { grep -o "camera azimuth .*" "$1" | awk -v n="$2" '{print $n}'; }
close_to() { awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; exit !(d < 0.01 && d > -0.01) }'; }
plus() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.4f", a + b }'; }
times() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.4f", a * b }'; }

case "$mode" in
screenshot)
  need xvfb-run
  # The default scene at frame 20: its pixels right of the settings panel, and the panel's title bar.
  xvfb "$rendu" --quit-after 20 --vsync off --screenshot default.png 2>default.err ||
    fail "the viewer did not run: $(cat default.err)"
  cat default.err
  "$check" size default.png 1280 720 || fail "default.png is not 1280 x 720"
  "$check" shows-scene default.png || fail "default.png does not show the scene and the panels"

  # The scene's own camera, which the replays below start from.
  azimuth=$(camera_field default.err 3) elevation=$(camera_field default.err 5) distance=$(camera_field default.err 7)
  [ -n "$azimuth" ] || fail "the viewer printed no camera line"

  # A left drag in the frame orbits the camera: 120 px right and 60 px down at 0.4 degree per pixel.
  cat >drag.replay <<'REPLAY'
5 screenshot before.png
6 drag left 700 400 820 460 10
25 screenshot after.png
REPLAY
  xvfb "$rendu" --quit-after 26 --vsync off --replay drag.replay 2>drag.err ||
    fail "the drag replay did not run: $(cat drag.err)"
  "$check" differ before.png after.png 460 240 1280 720 50 || fail "the drag did not change the view"
  close_to "$(camera_field drag.err 3)" "$(plus "$azimuth" -48)" ||
    fail "azimuth after the drag: $(camera_field drag.err 3), expected $azimuth - 48"
  close_to "$(camera_field drag.err 5)" "$(plus "$elevation" 24)" ||
    fail "elevation after the drag: $(camera_field drag.err 5), expected $elevation + 24"

  # A drag that starts on the panel belongs to ImGui: the camera does not move.
  echo "5 drag left 200 690 200 640 10" >panel.replay
  xvfb "$rendu" --quit-after 20 --vsync off --replay panel.replay 2>panel.err ||
    fail "the panel drag replay did not run: $(cat panel.err)"
  close_to "$(camera_field panel.err 3)" "$azimuth" && close_to "$(camera_field panel.err 5)" "$elevation" ||
    fail "a drag on the panel moved the camera: $(grep camera panel.err)"

  # Wheel zoom, then R resets; a right drag pans.
  printf '%s\n' "3 move 800 400" "5 scroll 2" "8 key r" "10 drag right 800 400 850 400 5" >zoom.replay
  xvfb "$rendu" --quit-after 20 --vsync off --replay zoom.replay 2>zoom.err ||
    fail "the zoom replay did not run: $(cat zoom.err)"
  close_to "$(camera_field zoom.err 7)" "$distance" ||
    fail "distance after zoom and reset: $(camera_field zoom.err 7), expected $distance"
  case "$(camera_field zoom.err 9)" in
    "(-"*) ;;
    *) fail "the right drag did not move the target left: $(grep camera zoom.err)" ;;
  esac
  printf '%s\n' "3 scroll 2" >wheel.replay
  xvfb "$rendu" --quit-after 8 --vsync off --replay wheel.replay 2>wheel.err ||
    fail "the wheel replay did not run: $(cat wheel.err)"
  close_to "$(camera_field wheel.err 7)" "$(times "$distance" 0.81)" ||
    fail "distance after two wheel notches: $(camera_field wheel.err 7), expected $distance * 0.81"

  # Files dropped on the window go through the app's loader; its warnings are shown (and logged), a bad file is
  # reported and the viewer carries on.
  printf '%s\n' "mtllib missing.mtl" "v -1 -1 0" "v 1 -1 0" "v 0 1 0" "v 0 0 1" "f 1 2 3" "f 1 2 4" "f 2 3 4" "f 3 1 4" >model.obj
  echo '{"size": [' >broken.json
  printf '%s\n' "4 screenshot scene.png" "5 drop model.obj" "10 screenshot model.png" "11 drop broken.json" "14 drop nowhere.obj" >drop.replay
  xvfb "$rendu" --quit-after 16 --vsync off --replay drop.replay 2>drop.err || fail "the drop replay failed: $(cat drop.err)"
  grep -q "^rendu: opened model.obj" drop.err || fail "model.obj was not opened: $(cat drop.err)"
  grep -q "^rendu: warning: .*missing.mtl" drop.err || fail "the loader's warning about missing.mtl was not shown: $(cat drop.err)"
  grep -q "^rendu: broken.json" drop.err || fail "the broken scene was not reported: $(cat drop.err)"
  grep -q "^rendu: nowhere.obj" drop.err || fail "the missing file was not reported: $(cat drop.err)"
  "$check" differ scene.png model.png 460 240 1280 720 1000 || fail "the dropped model did not replace the scene"

  # The OpenGL reference view shows the scene; the diff view against the CPU frame is black but for a few pixels one
  # step apart (and the axes overlay), and the comparison printed on exit says PSNR >= 40 dB. Nothing changes after
  # the first frame, so only one frame is rendered.
  xvfb "$rendu" --quit-after 10 --vsync off --view-source diff --print-stats --screenshot diff.png >diff.out 2>diff.err ||
    fail "the diff view did not run: $(cat diff.err)"
  cat diff.out
  psnr=$(awk '/^gl_diff/ { for (i = 1; i < NF; ++i) if ($i == "psnr_db") print $(i + 1) }' diff.out)
  [ -n "$psnr" ] && awk -v p="$psnr" 'BEGIN { exit !(p >= 40) }' || fail "CPU vs GL PSNR is '$psnr', expected >= 40 dB"
  grep -q "^gl_diff .* coverage_mismatch 0 " diff.out || fail "CPU and GL coverage differ: $(cat diff.out)"
  grep -q "^frames 10 renders 1 " diff.out || fail "with no input, expected one render in 10 frames: $(head -1 diff.out)"
  "$check" mostly-black diff.png 460 240 1280 720 3 || fail "the diff heatmap is not mostly black"
  # Textures too: a checker plane and cube, bilinear, Phong. GL samples the same texels (at most 2 steps apart: llvmpipe
  # weighs bilinear taps in 8 bits), so an untextured GL side, 60 steps and more off, fails.
  cat >textured.json <<'SCENE'
{"size": [320, 240], "filter": "bilinear", "shading": "phong",
 "meshes": [{"builtin": "plane", "scale": 8, "translate": [0, -1, 0],
             "texture": {"checker": 32, "size": 512, "colors": [[0.9, 0.9, 0.9], [0.1, 0.15, 0.4]]}},
            {"builtin": "cube", "scale": 0.8, "rotate": {"axis": [0, 1, 0], "degrees": 30},
             "texture": {"checker": 4, "size": 64, "colors": [[0.95, 0.55, 0.1], [0.2, 0.05, 0.0]]}}],
 "camera": {"eye": [0, 1.2, 4], "target": [0, -0.4, 0]}, "light": {"position": [-3, 4, 3], "space": "world"}}
SCENE
  xvfb "$rendu" textured.json --quit-after 4 --vsync off --view-source diff --print-stats >textured.out 2>textured.err ||
    fail "the diff view of a textured scene did not run: $(cat textured.err)"
  cat textured.out
  max=$(awk '/^gl_diff/ { for (i = 1; i < NF; ++i) if ($i == "max") print $(i + 1) }' textured.out)
  [ -n "$max" ] && [ "$max" -le 2 ] || fail "CPU vs GL on a textured scene: max difference '$max', expected <= 2"
  grep -q "^gl_diff .* coverage_mismatch 0 " textured.out || fail "CPU and GL coverage differ on the textured scene"
  # Overdraw: GL adds one 8-bit step per fragment with culling and depth test off; the counts must be identical.
  xvfb "$rendu" --view overdraw --quit-after 4 --vsync off --view-source diff --print-stats >overdraw.out 2>overdraw.err ||
    fail "the overdraw diff view did not run: $(cat overdraw.err)"
  grep -q "^gl_diff max 0 " overdraw.out || fail "CPU and GL overdraw counts differ: $(grep gl_diff overdraw.out)"
  # (The screenshot comes before the drag: a click in the frame takes the focus off the panel and its title bar.)
  printf '%s\n' "4 screenshot gl.png" "6 drag left 700 400 760 400 6" >gl.replay
  xvfb "$rendu" --quit-after 16 --vsync off --view-source gl --print-stats --replay gl.replay >gl.out 2>gl.err ||
    fail "the GL view did not run: $(cat gl.err)"
  cat gl.out
  "$check" shows-scene gl.png || fail "the OpenGL view does not show the scene"
  # The drag moves the camera on 6 frames: those are rendered again, and the GL view still agrees.
  renders=$(awk '/^frames/ { print $4 }' gl.out)
  [ -n "$renders" ] && [ "$renders" -ge 5 ] && [ "$renders" -le 10 ] || fail "a 6-move drag gave $renders renders, expected 5 to 10"
  psnr=$(awk '/^gl_diff/ { for (i = 1; i < NF; ++i) if ($i == "psnr_db") print $(i + 1) }' gl.out)
  [ -n "$psnr" ] && awk -v p="$psnr" 'BEGIN { exit !(p >= 40) }' || fail "CPU vs GL PSNR after the drag is '$psnr'"

  # The Stats panel's "Measure error" button (below the triangle table, top right): the frame against its converged
  # image, printed by --print-stats. At --scale 0.5 the ground truth is 5120 x 2880 samples.
  printf '%s\n' "5 move 928 197" "6 press left" "7 release left" >measure.replay
  xvfb "$rendu" --quit-after 10 --vsync off --scale 0.5 --print-stats --replay measure.replay >measure.out 2>measure.err ||
    fail "the measure-error replay did not run: $(cat measure.err)"
  grep -q "^truth_error rmse [0-9.]* psnr_db [0-9.]* max_abs [0-9.]* pct_over_2 [0-9.]* grid 8 size 640x360 truth_ms [0-9.]*$" measure.out ||
    fail "Measure error printed no truth_error line: $(cat measure.out)"
  awk '/^truth_error/ { exit !($3 > 0 && $5 > 30 && $5 < 80) }' measure.out || fail "implausible figures: $(grep truth_error measure.out)"

  # The Handout panel: open it, then §3 Lines, then its first picture, Bresenham's line of the handout.
  printf '%s\n' "3 move 65 171" "4 press left" "5 release left" "7 move 70 207" "8 press left" "9 release left" \
    "11 move 120 224" "12 press left" "13 release left" >handout.replay
  xvfb "$rendu" --quit-after 16 --vsync off --replay handout.replay 2>handout.err ||
    fail "the Handout replay did not run: $(cat handout.err)"
  grep -q "^rendu: opened .*/assets/scenes/line_handout.json$" handout.err ||
    fail "a click in the Handout panel did not open line_handout.json: $(cat handout.err)"

  # Resizing and minimising: the frame follows the window, a minimised window draws nothing and does not crash.
  printf '%s\n' "3 resize 640 360" "8 screenshot small.png" "10 iconify" "14 restore" "18 screenshot restored.png" >window.replay
  xvfb "$rendu" --quit-after 20 --vsync off --scale 0.5 --replay window.replay 2>window.err ||
    fail "the resize/minimise replay failed: $(cat window.err)"
  "$check" size small.png 640 360 || fail "small.png is not 640 x 360"
  # Scripted runs (replays, screenshots, --quit-after) start from the same layout: they do not write one.
  [[ ! -e config/rendu/imgui.ini ]] || fail "a scripted run wrote the window layout"
  ;;
xdotool)
  need xvfb-run
  need xdotool
  need xwd
  need convert
  cat >drag.sh <<'SCRIPT'
"$1" --vsync off 2>viewer.err &
viewer=$!
timeout 20 xdotool search --sync --name '^rendu' >/dev/null || { echo "no rendu window" >&2; kill "$viewer"; exit 1; }
sleep 1
xwd -root -silent | convert xwd:- before.png
xdotool mousemove 700 400 sleep 0.2 mousedown 1 sleep 0.2 mousemove 760 430 sleep 0.2 mousemove 820 460 sleep 0.2 mouseup 1
sleep 0.5
xwd -root -silent | convert xwd:- after.png
xdotool mousemove 800 300 sleep 0.2 key Escape
for _ in $(seq 50); do kill -0 "$viewer" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$viewer" 2>/dev/null; then echo "Escape did not close the viewer" >&2; kill "$viewer"; exit 1; fi
wait "$viewer"
SCRIPT
  xvfb bash drag.sh "$rendu" || fail "the xdotool session failed"
  cat viewer.err
  # An interactive session remembers where its windows were.
  grep -q '^\[Window\]\[rendu\]' config/rendu/imgui.ini 2>/dev/null ||
    fail "the interactive session did not save its window layout in config/rendu/imgui.ini"
  "$check" differ before.png after.png 460 240 1280 720 50 || fail "the X pointer drag did not change the view"
  # The X server's pointer motion is not replayed exactly, so only the direction is checked: dragging right lowers
  # the azimuth. The scene's own azimuth comes from a run without input.
  xvfb "$rendu" --quit-after 2 --vsync off 2>still.err || fail "the viewer did not run: $(cat still.err)"
  awk -v a="$(camera_field viewer.err 3)" -v b="$(camera_field still.err 3)" 'BEGIN { exit !(a < b - 1) }' ||
    fail "the X pointer drag did not orbit: $(grep camera viewer.err) vs $(grep camera still.err)"
  ;;
headless)
  env -u DISPLAY -u WAYLAND_DISPLAY "$rendu" --frames 2 --out frames 2>frames.err || fail "--frames without a display: $(cat frames.err)"
  [ -s frames/frame_0001.png ] || fail "--frames 2 wrote no frame_0001.png"
  env -u DISPLAY -u WAYLAND_DISPLAY "$rendu" 2>main.err || fail "rendu without a display failed: $(cat main.err)"
  [ -s rendu-out.png ] || fail "rendu without a display wrote no rendu-out.png"
  [ "$(wc -l <main.err)" -eq 1 ] && grep -q "rendered the built-in scene headless to rendu-out.png" main.err ||
    fail "expected one note line, got: $(cat main.err)"
  rm -f rendu-out.png
  # A display that does not answer: the same fallback, saying why.
  DISPLAY=:54321 "$rendu" 2>gone.err || fail "rendu with an unreachable display failed: $(cat gone.err)"
  [ -s rendu-out.png ] || fail "rendu with an unreachable display wrote no rendu-out.png"
  # The viewer's own options ask for a window: without one they fail (1), with --frames they are a usage error (2).
  env -u DISPLAY -u WAYLAND_DISPLAY "$rendu" --quit-after 2 --screenshot x.png 2>noview.err
  [ $? -eq 1 ] && grep -q "cannot open the viewer" noview.err || fail "--screenshot without a display: $(cat noview.err)"
  "$rendu" --frames 1 --out y.png --screenshot x.png 2>mixed.err
  [ $? -eq 2 ] || fail "--frames with --screenshot should be a usage error: $(cat mixed.err)"
  "$rendu" --scale 5 2>scale.err
  [ $? -eq 2 ] || fail "--scale 5 should be a usage error: $(cat scale.err)"
  ;;
*) echo "unknown mode $mode" >&2; exit 2 ;;
esac

if [ "$failures" -gt 0 ]; then
  echo "$failures viewer check(s) failed" >&2
  exit 1
fi
echo "viewer $mode checks passed"
