#!/usr/bin/env bash
# The slowest steps of a build, from its .ninja_log: wall seconds each (the last time it was built), slowest first.
# usage: scripts/build-times.sh [build folder, default build] [how many, default 10]
# With a compiler cache the figures are the cache's, not the compiler's: measure without one (docs/build.md).
set -euo pipefail
dir=${1:-build}
count=${2:-10}
log="$dir/.ninja_log"
if [[ ! -f $log ]]; then
  echo "build-times: $log not found (build with -G Ninja first)" >&2
  exit 1
fi
# .ninja_log: "# ninja log v5", then start ms, end ms, mtime, output, command hash per step; a step built again is
# appended, so the last line for an output is its latest build.
awk -F'\t' -v n="$count" '
  NR > 1 && !/^#/ { seconds[$4] = ($2 - $1) / 1000 }
  END {
    for (o in seconds) { total += seconds[o]; printf "%8.1f  %s\n", seconds[o], o | "sort -rn | head -n " n }
    close("sort -rn | head -n " n)
    printf "%8.1f  all %d steps together (CPU seconds, near enough: steps overlap on the cores)\n", total, length(seconds)
  }' "$log"
