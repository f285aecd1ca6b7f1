#!/usr/bin/env python3
"""Fits time = c * n^k to bench_scaling's series and plots them.

Reads bench_scaling's Google Benchmark JSON (--benchmark_out=... --benchmark_out_format=json), takes for each
benchmark the median of its repetitions (or the mean of its runs when there are no aggregates), and for each series
(triangles: n = triangles submitted at 1024x1024; pixels: n = pixels of the image, one 20k-triangle sphere), on 1
and on 2 threads, fits log(ms) = log(c) + k log(n) by least squares. Writes markdown tables (n, ms per frame, ns per
unit, the fitted k on the last line) and the cold-against-warm line to stdout, and a log-log plot of both series
and their fits to the PNG named by --png (needs matplotlib: python3-matplotlib, scripts/install-deps.sh --bench).

Usage: scripts/bench_scaling_plot.py bench-results/bench_scaling.json [--png bench-results/scaling.png]
"""
import argparse
import json
import math
import re
import sys
from collections import defaultdict

NAME = re.compile(r"^scaling/(triangles|pixels|cold_warm)/.*threads:(\d+)$")
UNIT = {"triangles": "triangle", "pixels": "pixel"}


def medians(path):
    """run_name -> counters: the median aggregate where there is one, else the mean of the iteration runs."""
    with open(path) as f:
        benchmarks = json.load(f)["benchmarks"]
    runs, aggregate = defaultdict(list), {}
    for b in benchmarks:
        if b.get("error_occurred"):
            continue
        name = b["run_name"]
        if name.endswith("/manual_time"):
            name = name[: -len("/manual_time")]
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                aggregate[name] = b
        else:
            runs[name].append(b)
    out = {}
    for name, rs in runs.items():
        if name in aggregate:
            out[name] = aggregate[name]
        else:
            keys = [k for k, v in rs[0].items() if isinstance(v, (int, float))]
            out[name] = {k: sum(r[k] for r in rs) / len(rs) for k in keys}
    for name, b in aggregate.items():
        out.setdefault(name, b)
    return out


def fit(points):
    """Least squares of log(y) = a + k log(x): returns (k, c) with y = c * x^k, or None with fewer than 2 points."""
    if len(points) < 2:
        return None
    xs = [math.log(x) for x, _ in points]
    ys = [math.log(y) for _, y in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    if sxx == 0:
        return None
    k = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    return k, math.exp(my - k * mx)


def count(n):
    for div, suffix in ((1 << 20, "Mi"), (1 << 10, "ki")):
        if n >= div and n % div == 0:
            return f"{n // div}{suffix} ({n:,})"
    return f"{n:,}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("json", help="bench_scaling's --benchmark_out JSON")
    parser.add_argument("--png", help="write the log-log plot here")
    args = parser.parse_args()

    series = defaultdict(dict)  # (kind, threads) -> n -> counters
    cold = []
    for name, b in medians(args.json).items():
        m = NAME.match(name)
        if not m:
            continue
        kind, threads = m.group(1), int(m.group(2))
        if kind == "cold_warm":
            cold.append((name, b))
        else:
            n = int(round(b["triangles" if kind == "triangles" else "pixels"]))
            series[(kind, threads)][n] = b
    if not series and not cold:
        sys.exit(f"bench_scaling_plot: no scaling/ benchmarks in {args.json}")

    fits = {}
    for kind, title in (("triangles", "Time against triangles submitted (UV spheres, 1024x1024, Phong)"),
                        ("pixels", "Time against pixels (a 20,480-triangle sphere filling the view, Phong)")):
        threads = sorted(t for k, t in series if k == kind)
        if not threads:
            continue
        ns = sorted(set().union(*(series[(kind, t)].keys() for t in threads)))
        print(f"\n### {title}\n")
        unit = UNIT[kind]
        print(f"| {kind} | " + " | ".join(f"ms t{t} | ns/{unit} t{t}" for t in threads) + " |")
        print("|---:|" + "---:|---:|" * len(threads))
        for n in ns:
            cells = []
            for t in threads:
                b = series[(kind, t)].get(n)
                cells += [f"{b['ms_per_frame']:.2f}", f"{b['ns_per_' + unit]:.2f}"] if b else ["", ""]
            label = f"{n:,}" if kind == "triangles" else f"{int(math.isqrt(n))}² ({n:,})"
            print(f"| {label} | " + " | ".join(cells) + " |")
        cells = []
        for t in threads:
            f = fit([(n, b["ms_per_frame"]) for n, b in sorted(series[(kind, t)].items())])
            fits[(kind, t)] = f
            cells += [f"k = {f[0]:.3f}" if f else "", ""]
        print("| fitted exponent (time = c n^k) | " + " | ".join(cells) + " |")
    for name, b in cold:
        print(f"\n### Cold against warm: {name}\n")
        print("| cold ms (alloc + clear + draw) | alloc ms | cold draw ms | warm ms (clear + draw) | warm draw ms | cold_over_warm |")
        print("|---:|---:|---:|---:|---:|---:|")
        print(f"| {b['cold_ms']:.1f} | {b['alloc_ms']:.1f} | {b['cold_draw_ms']:.1f} | {b['warm_ms']:.1f} | "
              f"{b['warm_draw_ms']:.1f} | {b['cold_over_warm']:.3f} |")

    if args.png:
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            print("bench_scaling_plot: no matplotlib (python3-matplotlib), no plot", file=sys.stderr)
            return
        fig, ax = plt.subplots(figsize=(8, 5.5))
        styles = {("triangles", 1): ("tab:blue", "o"), ("triangles", 2): ("tab:cyan", "s"),
                  ("pixels", 1): ("tab:red", "o"), ("pixels", 2): ("tab:orange", "s")}
        for key in sorted(series, key=lambda k: (k[0] != "triangles", k[1])):
            kind, t = key
            pts = sorted((n, b["ms_per_frame"]) for n, b in series[key].items())
            color, marker = styles.get(key, (None, "o"))
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker=marker, linestyle="none", color=color,
                    label=f"{kind}, {t} thread{'s' if t > 1 else ''}")
            f = fits.get(key)
            if f:
                k, c = f
                lo, hi = pts[0][0], pts[-1][0]
                xs = [lo * (hi / lo) ** (i / 50) for i in range(51)]
                ax.plot(xs, [c * x ** k for x in xs], linestyle="--", color=color, linewidth=1,
                        label=f"fit: k = {k:.2f}")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("n: triangles submitted (at 1024x1024) or pixels (20,480 triangles)")
        ax.set_ylabel("ms per frame (raster::draw, Phong)")
        ax.set_title("rendu: frame time = c * n^k")
        ax.grid(True, which="both", linewidth=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.png, dpi=120)


if __name__ == "__main__":
    main()
