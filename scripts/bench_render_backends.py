#!/usr/bin/env python3
"""Rendered frames/s for each render.backend, as ratios measured in one run.

One backend per process (docs/PERCEPTION.md "Render backends"), so each round
runs build/bench_render once per backend, alternating (osmesa, egl, osmesa,
egl, ...) to spread the machine's load over both; per benchmark it prints the
median fps of each backend and the median of the per-round ratios egl/osmesa.
Usage: /usr/bin/python3 scripts/bench_render_backends.py [BENCH_EXE] [ROUNDS] [MIN_TIME_S]
  defaults: build/bench_render, 3 rounds, 1 s per benchmark
"""
import json
import statistics
import subprocess
import sys

EXE = sys.argv[1] if len(sys.argv) > 1 else "build/bench_render"
ROUNDS = int(sys.argv[2]) if len(sys.argv) > 2 else 3
MIN_TIME = sys.argv[3] if len(sys.argv) > 3 else "1"
FILTER = "BM_BareRenderReadback|BM_RenderedDetectionRoi|BM_FullSceneRenderReadback"
BACKENDS = ("osmesa", "egl")


def run(backend):
    out = subprocess.run([EXE, f"--backend={backend}", f"--benchmark_filter={FILTER}",
                          f"--benchmark_min_time={MIN_TIME}", "--benchmark_format=json"],
                         capture_output=True, text=True, check=True).stdout
    doc = json.loads(out)
    return doc["context"].get("render_device", "?"), {b["name"]: b["fps"] for b in doc["benchmarks"]}


def main():
    fps = {b: [] for b in BACKENDS}
    devices = {}
    for _ in range(ROUNDS):
        for b in BACKENDS:
            devices[b], r = run(b)
            fps[b].append(r)
    for b in BACKENDS:
        print(f"{b}: {devices[b]}")
    names = list(fps["osmesa"][0])
    print(f"{'benchmark':48s} {'osmesa fps':>11s} {'egl fps':>9s} {'egl/osmesa':>10s}  per round")
    for n in names:
        o = [r[n] for r in fps["osmesa"]]
        e = [r[n] for r in fps["egl"]]
        ratios = [y / x for x, y in zip(o, e)]
        print(f"{n:48s} {statistics.median(o):11.1f} {statistics.median(e):9.1f} {statistics.median(ratios):10.2f}  "
              + " ".join(f"{q:.2f}" for q in ratios))


if __name__ == "__main__":
    main()
