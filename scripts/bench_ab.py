#!/usr/bin/env python3
"""Before against after: one benchmark binary from two build folders, run in alternating rounds on the same machine.

Each round runs A then B (B then A on odd rounds, so that neither always runs on a warmer machine), each with one
repetition of every benchmark the filter picks; the table gives the median time of each side over the rounds and the
median of the per-round ratios B / A. Below 1 is B faster.

  scripts/bench_ab.py /tmp/before/build build bench/bench_pipeline --filter 'draw/textured' --rounds 5
"""
import argparse
import json
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path


def run(binary, bench_filter, min_time, extra):
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        cmd = [str(binary), f"--benchmark_filter={bench_filter}", f"--benchmark_min_time={min_time}",
               f"--benchmark_out={out.name}", "--benchmark_out_format=json", *extra]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        report = json.load(open(out.name))
    return {b["name"]: b["real_time"] for b in report["benchmarks"] if b.get("run_type", "iteration") == "iteration"}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("a", help="build folder A (before)")
    p.add_argument("b", help="build folder B (after)")
    p.add_argument("binary", help="path of the benchmark inside a build folder, e.g. bench/bench_pipeline")
    p.add_argument("--filter", default=".", help="Google Benchmark filter (a regular expression)")
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--min-time", default="0.3", help="--benchmark_min_time of each run, in seconds")
    p.add_argument("extra", nargs="*", help="more flags for the benchmark, after --")
    args = p.parse_args()
    binaries = {side: Path(folder) / args.binary for side, folder in (("A", args.a), ("B", args.b))}
    for side, binary in binaries.items():
        if not binary.is_file():
            sys.exit(f"bench_ab: {binary} not found (build folder {side})")
    times = {"A": {}, "B": {}}
    for r in range(args.rounds):
        order = ("A", "B") if r % 2 == 0 else ("B", "A")
        for side in order:
            for name, t in run(binaries[side], args.filter, args.min_time, args.extra).items():
                times[side].setdefault(name, []).append(t)
        print(f"round {r + 1} of {args.rounds} done", file=sys.stderr)
    print(f"| benchmark | A median | B median | B / A (median of {args.rounds} rounds) |")
    print("| --- | ---: | ---: | ---: |")
    for name in times["A"]:
        a, b = times["A"][name], times["B"].get(name)
        if not b:
            continue
        ratios = [y / x for x, y in zip(a, b)]
        print(f"| {name.removesuffix('/manual_time')} | {statistics.median(a):.3f} | {statistics.median(b):.3f} | "
              f"{statistics.median(ratios):.3f} |")


if __name__ == "__main__":
    main()
