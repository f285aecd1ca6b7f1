#!/usr/bin/env python3
"""What a Python call adds to a frame: rendu.render from Python against rendu::render from C++ (bench_library), the same
frame (the built-in scene with its depth buffer) at 640x480 and 1920x1080, in alternating rounds; medians.

    PYTHONPATH=build/app/python python3 bench/bench_python.py build/bench/bench_library [--rounds 5]
"""
import argparse
import json
import statistics
import subprocess
import time

import rendu

SIZES = [(640, 480), (1920, 1080)]


def cpp_ms(binary):
    out = subprocess.run([binary, "--benchmark_format=json", "--benchmark_min_time=1"], check=True, capture_output=True, text=True).stdout
    return {tuple(int(v) for v in b["name"].split("/")[1:3]): b["real_time"] for b in json.loads(out)["benchmarks"]}


def python_ms(scene, width, height, seconds=1.0):
    rendu.render(scene, width=width, height=height, aovs=["depth"])  # warm, as Google Benchmark warms
    times, start = [], time.perf_counter()
    while time.perf_counter() - start < seconds or len(times) < 5:
        t0 = time.perf_counter()
        rendu.render(scene, width=width, height=height, aovs=["depth"])
        times.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(times)


parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("bench_library")
parser.add_argument("--rounds", type=int, default=5)
args = parser.parse_args()
scene = rendu.built_in()
cpp, py = {s: [] for s in SIZES}, {s: [] for s in SIZES}
for r in range(args.rounds):
    order = [0, 1] if r % 2 == 0 else [1, 0]  # C++ first, then Python first
    for side in order:
        if side == 0:
            for size, ms in cpp_ms(args.bench_library).items():
                cpp[size].append(ms)
        else:
            for size in SIZES:
                py[size].append(python_ms(scene, *size))
print(f"{'frame':>10} {'C++ ms':>8} {'Python ms':>10} {'Python / C++':>13}")
for size in SIZES:
    c, p = statistics.median(cpp[size]), statistics.median(py[size])
    print(f"{size[0]}x{size[1]:<5} {c:8.2f} {p:10.2f} {p / c:13.3f}")
