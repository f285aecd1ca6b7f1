#!/usr/bin/env bash
# Builds rendu's benchmarks (Release, in build-bench/) and runs them: Google Benchmark JSON in bench-results/, and a
# summary table of the medians on stdout and in bench-results/summary.md; bench_scaling's fits in
# bench-results/scaling.md and its log-log plot in bench-results/scaling.png. docs/benchmarks.md explains the figures.
# Usage: scripts/bench.sh [--quick | --summary-only] [Google Benchmark flags, e.g. --benchmark_filter=phong]
set -euo pipefail
cd "$(dirname "$0")/.."

repetitions=3
min_time=0.5
run=1
if [[ "${1:-}" == "--quick" ]]; then  # one short repetition each: a smoke run, not figures to quote
  repetitions=1
  min_time=0.1
  shift
elif [[ "${1:-}" == "--summary-only" ]]; then  # the tables again, from the JSON of the last run
  run=0
  shift
fi
build=${RENDU_BENCH_BUILD:-build-bench}
out=bench-results

if ((run)); then
  # libbenchmark-dev; the tests' packages too, for tests/glref's library; glmark2-data (the bunny), matplotlib
  bash scripts/install-deps.sh --bench
  # Tests stay configured because bench_vs_llvmpipe links tests/glref's library; only the benchmarks are built.
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRENDU_VIEWER=OFF -DRENDU_TESTS=ON -DRENDU_BENCH=ON >/dev/null
  targets=(bench_pipeline bench_scaling)
  ninja -C "$build" rendu
  if ninja -C "$build" -t targets all | grep -q '^bench_vs_llvmpipe:'; then targets+=(bench_vs_llvmpipe); fi
  ninja -C "$build" "${targets[@]}"

  mkdir -p "$out"
  {
    if git rev-parse --git-dir >/dev/null 2>&1; then
      echo "commit: $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- raster shaders_cpu app || echo ' (+ uncommitted changes)')"
    else
      echo "commit: ${RENDU_BENCH_COMMIT:-unknown (not a git checkout)}"
    fi
    echo "date: $(date -u +%FT%TZ)"
    echo "cpus: $(nproc)"
    echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
  } >"$out/run.txt"
  for target in "${targets[@]}"; do
    echo "== $target" >&2
    "$build/bench/$target" --benchmark_repetitions="$repetitions" --benchmark_min_time="$min_time" \
      --benchmark_display_aggregates_only=true \
      --benchmark_out="$out/$target.json" --benchmark_out_format=json "$@"
  done
  echo "== headless_output" >&2
  bash bench/headless_output.sh "$build/app/rendu" "$( ((repetitions == 1)) && echo 1 || echo 3)" >"$out/headless_output.md"
  echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)" >>"$out/run.txt"
fi

if ! command -v python3 >/dev/null; then
  echo "bench: no python3, so no summary; the JSON is in $out/" >&2
  exit 0
fi
if [[ -f "$out/bench_scaling.json" ]]; then  # time = c * n^k per series: tables, and the plot
  # Debian's matplotlib is for /usr/bin/python3: use it when the python3 on PATH (a pyenv, a venv) lacks it.
  plot_python=python3
  if ! python3 -c 'import matplotlib' 2>/dev/null && [[ -x /usr/bin/python3 ]]; then plot_python=/usr/bin/python3; fi
  "$plot_python" scripts/bench_scaling_plot.py "$out/bench_scaling.json" --png "$out/scaling.png" >"$out/scaling.md"
fi
python3 - "$out" <<'EOF' | tee "$out/summary.md"
# Medians (or the single run, without repetitions) of every benchmark, as markdown tables.
import json, os, sys

out = sys.argv[1]

def runs(name):
    path = os.path.join(out, name + ".json")
    if not os.path.exists(path):
        return {}
    rows = {}
    for b in json.load(open(path))["benchmarks"]:
        if b.get("error_occurred"):
            continue
        key = b["run_name"]
        if key.endswith("/manual_time"):
            key = key[: -len("/manual_time")]
        if b.get("run_type") == "aggregate":
            if b["aggregate_name"] == "median":
                rows[key] = b
        elif key not in rows or rows[key].get("run_type") != "aggregate":
            rows.setdefault(key, b)
    return rows

print(open(os.path.join(out, "run.txt")).read().strip().replace("\n", "  \n"))
pipeline = runs("bench_pipeline")
draws = {}
for name, b in pipeline.items():
    parts = name.split("/")
    if parts[0] == "draw":  # draw/<shader>/<WxH>/<rasterizer>/threads:<n>
        draws.setdefault((parts[1], parts[2]), {})[(parts[3], parts[4])] = b
if draws:
    print("\n### raster::draw, ns per fragment (fragments per frame, varying floats)\n")
    cols = [("halfspace", "threads:1"), ("halfspace", "threads:2"), ("scanline", "threads:1"), ("scanline", "threads:2")]
    print("| shader | floats | size | fragments | " + " | ".join(f"{r} {t.replace('threads:', 't')}" for r, t in cols) + " |")
    print("|---|---:|---|---:|" + "---:|" * len(cols))
    for (shader, size), c in draws.items():
        any_b = next(iter(c.values()))
        cells = [f"{c[k]['ns_per_fragment']:.2f}" if k in c else "" for k in cols]
        print(f"| {shader} | {any_b['varying_floats']:.0f} | {size} | {any_b['fragments']:.0f} | " + " | ".join(cells) + " |")
frames = {n: b for n, b in pipeline.items() if n.startswith("render_frame/")}
if frames:
    print("\n### app::render_frame, default scene, 1280x720, Phong\n")
    print("| benchmark | ms/frame | fps |")
    print("|---|---:|---:|")
    for name, b in frames.items():
        print(f"| {name} | {b['ms_per_frame']:.2f} | {b['fps']:.1f} |")
vs = runs("bench_vs_llvmpipe")
if vs:
    print("\n### rendu (halfspace, 2 threads unless said) vs llvmpipe (LP_NUM_THREADS=2), ms per frame\n")
    print("| scene | size | shading | rendu threads | triangles | rendu ms | llvmpipe ms | rendu / llvmpipe | same coverage |")
    print("|---|---|---|---:|---:|---:|---:|---:|---|")
    for name, b in vs.items():
        parts = name.split("/")  # rendu_vs_llvmpipe/<scene>/<WxH>/<shading>[/rendu_threads:<n>]
        scene, size, shading = parts[1:4]
        threads = parts[4].split(":")[1] if len(parts) > 4 else "2"
        differ = b.get("px_differ", 0)
        same = ("yes" if b["px_rendu"] == b["px_llvmpipe"] and differ == 0
                else f"no ({b['px_rendu']:.0f} vs {b['px_llvmpipe']:.0f}, {differ:.0f} pixels differ)")
        print(f"| {scene} | {size} | {shading} | {threads} | {b['triangles']:.0f} | {b['rendu_ms']:.2f} | "
              f"{b['llvmpipe_ms']:.2f} | {b['ratio']:.2f} | {same} |")
scaling = os.path.join(out, "scaling.md")
if os.path.exists(scaling):
    print("\n### Scaling (bench_scaling; plot in " + os.path.join(out, "scaling.png") + ")")
    print(open(scaling).read().rstrip())
headless = os.path.join(out, "headless_output.md")
if os.path.exists(headless):
    print("\n### Headless output against the render (bench/headless_output.sh)")
    print(open(headless).read().rstrip())
EOF
