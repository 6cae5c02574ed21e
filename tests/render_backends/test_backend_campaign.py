#!/usr/bin/env python3
"""render.backend: osmesa and egl give the same detections (issue 27 item 2).

A small rendered campaign grid (three cells of the rendered thesis catch, two
seeds each, 5 s) is flown once per backend: the outcomes and every results.csv
value but the wall-clock columns must be equal. Two rendered flights per backend
must give per-frame detections (log.csv det_u_px, det_v_px) within 0.1 px, with
the same valid frames, and summary.json must name the backend that drew. The
largest pixel difference measured is printed. Exit 77 (skipped) only when no
EGL context can be made on this machine (rmpcatch says so).
Usage: test_backend_campaign.py RMPCATCH_EXE SOURCE_DIR
"""
import csv
import json
import os
import subprocess
import sys
import tempfile
import time

EXE, SRC = sys.argv[1], sys.argv[2]
BACKENDS = ("osmesa", "egl")


def run(args):
    return subprocess.run([EXE] + args, capture_output=True, text=True)


def rows(path):
    with open(path, newline="") as f:
        return {(r["cell"], r["index"]): r for r in csv.DictReader(f)}


def main():
    t0 = time.monotonic()
    tmp = tempfile.mkdtemp(prefix="rmpcatch-backends-")
    probe = run(["run", f"{SRC}/config/scenarios/hover.yaml", "--set", "detector.kind=rendered",
                 "--set", "scenario.duration_s=0.1", "--set", "render.backend=egl", "--no-log", "-q",
                 "--out", f"{tmp}/probe"])
    if probe.returncode != 0 and "no EGL context" in probe.stderr:
        print("SKIPPED: " + probe.stderr.strip())
        return 77
    assert probe.returncode == 0, probe.stderr

    campaign = f"{tmp}/grid.yaml"
    with open(campaign, "w") as f:
        f.write(f"""name: backend_grid
scenario: {SRC}/config/scenarios/catch_stationary.yaml
seed: 2020
seeds_per_cell: 2
success: caught
set:
  planner.profile: thesis
  world.profile: thesis
  scenario.duration_s: 5.0
  detector.kind: rendered
  planner.switches.catching_enabled: true
cells:
  - name: stationary
    set: {{target.path: stationary, target.speed_mps: 0.0}}
  - name: linear_2ms
    set: {{target.path: linear, target.speed_mps: 2.0}}
  - name: random_4ms
    set: {{target.path: random, target.speed_mps: 4.0}}
""")
    results = {}
    for b in BACKENDS:
        r = run(["campaign", campaign, "--set", f"render.backend={b}", "--jobs", "2", "-q", "--no-plots",
                 "--no-html", "--out", f"{tmp}/{b}"])
        assert r.returncode == 0, f"{b}: {r.stderr}"
        results[b] = rows(f"{tmp}/{b}/results.csv")
    a, e = results["osmesa"], results["egl"]
    assert a.keys() == e.keys() and len(a) == 6, (sorted(a), sorted(e))
    differing = []
    for key, ra in a.items():
        re_ = e[key]
        for col, va in ra.items():
            if "wall" in col:
                continue
            if va != re_[col]:
                differing.append((key, col, va, re_[col]))
    outcomes = {k: (a[k]["outcome"], e[k]["outcome"]) for k in a}
    print("grid outcomes (osmesa, egl):", outcomes)
    assert not differing, f"{len(differing)} differing results.csv values, first: {differing[:5]}"

    worst = 0.0
    frames = 0
    for scen in ("catch_linear_2ms", "catch_random_2ms"):
        logs = {}
        for b in BACKENDS:
            out = f"{tmp}/{scen}-{b}"
            r = run(["run", f"{SRC}/config/scenarios/{scen}.yaml", "--set", "detector.kind=rendered",
                     "--set", "scenario.duration_s=4", "--set", f"render.backend={b}", "-q", "--out", out])
            assert r.returncode == 0, f"{scen} {b}: {r.stderr}"
            with open(f"{out}/summary.json") as f:
                s = json.load(f)
            assert s["render"]["backend"] == b, s["render"]
            with open(f"{out}/log.csv", newline="") as f:
                logs[b] = list(csv.DictReader(f))
        la, le = logs["osmesa"], logs["egl"]
        assert len(la) == len(le), (scen, len(la), len(le))
        for x, y in zip(la, le):
            assert x["det_valid"] == y["det_valid"], (scen, x["t_s"])
            if x["det_valid"] == "1":
                frames += 1
                worst = max(worst, abs(float(x["det_u_px"]) - float(y["det_u_px"])),
                            abs(float(x["det_v_px"]) - float(y["det_v_px"])))
    print(f"per-frame detections: {frames} valid log rows compared, largest |u|,|v| difference {worst:.6g} px")
    assert frames > 100, frames
    assert worst <= 0.1, worst
    print(f"ok in {time.monotonic() - t0:.1f} s")
    subprocess.run(["rm", "-rf", tmp])
    return 0


if __name__ == "__main__":
    sys.exit(main())
