#!/usr/bin/python3
"""How well does the last lap predict a racing quadrotor? (docs/PLANNER.md "Watch")

An offline probe on the development recordings (data/trajectories/), with the
target's TRUE state: at every sample at least one match old, the past state
matched as the interceptor's track memory matches (position within 1.5 m,
velocity within 2 m/s, cost |dp|^2/1.5^2 + |dv|^2/2^2 + 0.1 age/3 s, at least
3 s old) is replayed with the present offset; the table gives the horizontal
error of that replay, and of constant velocity, h seconds ahead.
Run with Debian's /usr/bin/python3 (numpy):
  scripts/probe_lap_prediction.py data/trajectories/uzh_fpv_indoor_forward_3.csv ...
"""
import sys

import numpy as np

from probe_predictability import passes  # the memory's matching rule, written once

HORIZONS = (0.5, 1.0, 2.0, 3.0)


def probe(path):
    d = np.genfromtxt(path, delimiter=",", names=True)
    t = d["timestamp"] - d["timestamp"][0]
    p = np.c_[d["tx"], d["ty"], d["tz"]]
    v = np.gradient(p, t, axis=0)
    mem = {h: [] for h in HORIZONS}
    cv = {h: [] for h in HORIZONS}
    for i in range(len(t)):
        match = passes(t, p, v, i, match_m=1.5, match_mps=2.0, min_age_s=3.0, limit=1)
        if not match:
            continue
        j = match[0]
        for h in HORIZONS:
            k = np.searchsorted(t, t[i] + h)
            kj = np.searchsorted(t, t[j] + h)
            if k >= len(t) or kj > i:
                continue
            mem[h].append(np.linalg.norm((p[kj] + p[i] - p[j] - p[k])[:2]))
            cv[h].append(np.linalg.norm((p[i] + v[i] * h - p[k])[:2]))
    return mem, cv


def main(paths):
    if not paths:
        sys.exit("usage: probe_lap_prediction.py RECORDING.csv ...")
    print("| recording | h [s] | last lap: median / p90 [m] | constant velocity: median [m] | n |")
    print("|---|---|---|---|---|")
    for path in paths:
        mem, cv = probe(path)
        name = path.rsplit("/", 1)[-1].removesuffix(".csv")
        for h in HORIZONS:
            if not mem[h]:
                continue
            print(f"| {name} | {h:.1f} | {np.median(mem[h]):.2f} / {np.percentile(mem[h], 90):.2f} "
                  f"| {np.median(cv[h]):.2f} | {len(mem[h])} |")


if __name__ == "__main__":
    main(sys.argv[1:])
