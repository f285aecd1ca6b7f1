#!/usr/bin/env bash
# The headless output path against the render it waits on: the wall time of `rendu --frames 60 --out DIR --size
# 1280x720` over 60 x the median render time that the same run reports in --stats (issue target: at most 2.0), and
# one 8192x8192 frame beside it. Usage: bench/headless_output.sh [path/to/rendu] [rounds, default 3]
set -euo pipefail
rendu=${1:-build/app/rendu}
rounds=${2:-3}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # prints: wall_ms median_ms. With --out -, the frames go to /dev/null and --stats comes on stderr.
  local start end stats
  start=$(date +%s%N)
  if [ "${*: -1}" = "-" ]; then stats=$("$rendu" -q --stats "$@" 2>&1 > /dev/null); else stats=$("$rendu" -q --stats "$@"); fi
  end=$(date +%s%N)
  echo "$(( (end - start) / 1000000 )) $(echo "$stats" | sed -E 's/.*"ms_median": ([0-9.]+).*/\1/')"
}
printf '| case | compression | wall ms | frames | median render ms | wall / (frames x median) |\n|---|---|---:|---:|---:|---:|\n'
for r in $(seq "$rounds"); do
  for c in fast small; do
    rm -rf "$out/frames"
    read -r wall ms < <(run --frames 60 --size 1280x720 --compression $c --out "$out/frames")
    awk -v w="$wall" -v m="$ms" -v c="$c" 'BEGIN { printf "| 60 frames 1280x720 into a folder | %s | %d | 60 | %.2f | %.2f |\n", c, w, m, w / (60 * m) }'
  done
  read -r wall ms < <(run --frames 60 --size 1280x720 --out -)
  awk -v w="$wall" -v m="$ms" 'BEGIN { printf "| 60 frames 1280x720, --out - to /dev/null | - | %d | 60 | %.2f | %.2f |\n", w, m, w / (60 * m) }'
  read -r wall ms < <(run --frames 1 --size 8192x8192 --out "$out/big.png")
  awk -v w="$wall" -v m="$ms" 'BEGIN { printf "| one 8192x8192 frame | fast | %d | 1 | %.2f | %.2f |\n", w, m, w / m }'
done
