#!/usr/bin/env python3
"""Speed of the Python front end (docs/PYTHON.md "Speed"): writes docs/results/python_speed.md.

(a) a Python pilot at 10 Hz (examples/python/pn_pilot.py) against the C++ pn
    pilot on the same flights (catch_linear_2ms, analytic detector): wall-time
    ratio per simulated second, goal <= 1.10;
(b) CatchEnv.step at 50 Hz: simulated seconds per wall second, goal >= 100;
(c) VecCatchEnv stepping n envs on 1 and on 2 threads: throughput ratio, goal >= 1.8.

Timing only: no assertions (the test suite has none on time). Each figure is
the best of --repeats runs (--vec-repeats short runs, 1- and 2-thread runs
interleaved, for (c)), to take out some of the noise of a shared machine.

    PYTHONPATH=build/python /usr/bin/python3 scripts/python_speed.py [--out docs/results/python_speed.md]
"""

import argparse
import datetime
import importlib.util
import os
import platform
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
if os.path.isdir(os.path.join(ROOT, "build", "python")) and "PYTHONPATH" not in os.environ:
    sys.path.insert(0, os.path.join(ROOT, "build", "python"))

import rmpcatch  # noqa: E402
from rmpcatch.env import CatchEnv, VecCatchEnv  # noqa: E402

SCENARIO = os.path.join(ROOT, "config", "scenarios", "catch_linear_2ms.yaml")
ANALYTIC = {"detector.kind": "analytic"}


def pn_example():
    spec = importlib.util.spec_from_file_location("pn_pilot", os.path.join(ROOT, "examples", "python", "pn_pilot.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def pilot_ratio(seeds, repeats):
    """(C++ pn ms per sim s, Python pn ms per sim s, ratio): per seed the best of `repeats` runs of each, the
    C++ and Python runs interleaved; medians over the seeds."""
    pn = pn_example()
    cpp, py = [], []
    for seed in seeds:
        flights = {"cpp": rmpcatch.Flight(SCENARIO, seed=seed, overrides={**ANALYTIC, "pilot.kind": "pn"}),
                   "python": rmpcatch.Flight(SCENARIO, seed=seed, overrides=ANALYTIC, pilot=pn.PnPilot())}
        best = {"cpp": float("inf"), "python": float("inf")}
        for _ in range(repeats):
            for kind, f in flights.items():
                f.reset(seed)
                t0 = time.perf_counter()
                f.run()
                best[kind] = min(best[kind], (time.perf_counter() - t0) / f.sim_time_s)
        cpp.append(best["cpp"])
        py.append(best["python"])
    c, p = float(np.median(cpp)), float(np.median(py))
    return 1e3 * c, 1e3 * p, p / c


def env_speed(steps, repeats):
    """Simulated seconds per wall second of CatchEnv.step at 50 Hz (zero action, reset when done)."""
    env = CatchEnv(SCENARIO, overrides=ANALYTIC, action_rate_hz=50)
    best = 0.0
    action = np.zeros(3)
    for r in range(repeats):
        env.reset(seed=100 + r)
        t0 = time.perf_counter()
        for _ in range(steps):
            obs, rew, term, trunc, info = env.step(action)
            if term or trunc:
                env.reset()
        best = max(best, steps * env.dt / (time.perf_counter() - t0))
    return best


def vec_throughput(n, steps, repeats):
    """Env steps per wall second of VecCatchEnv(n) on 1 and on 2 threads, runs interleaved (best of repeats each)."""
    envs = {t: VecCatchEnv(n, scenario=SCENARIO, overrides=ANALYTIC, threads=t) for t in (1, 2)}
    actions = np.zeros((n, 3))
    best = {1: 0.0, 2: 0.0}
    cpu = {1: 0.0, 2: 0.0}   # CPU seconds the process got, over all runs (os.times ticks: 10 ms)
    wall = {1: 0.0, 2: 0.0}
    for r in range(repeats):
        for t, v in envs.items():
            v.reset(seed=200 + 10 * r)
            c0, t0 = os.times(), time.perf_counter()
            for _ in range(steps):
                v.step(actions)
            w, c1 = time.perf_counter() - t0, os.times()
            best[t] = max(best[t], n * steps / w)
            cpu[t] += c1.user - c0.user + c1.system - c0.system
            wall[t] += w
    return best[1], best[2], cpu[1] / wall[1], cpu[2] / wall[2]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "results", "python_speed.md"))
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--env-steps", type=int, default=2000, help="CatchEnv steps per run (50 per simulated second)")
    ap.add_argument("--vec-n", type=int, default=8, help="envs of the VecCatchEnv")
    ap.add_argument("--vec-steps", type=int, default=150)
    ap.add_argument("--vec-repeats", type=int, default=20, help="interleaved 1- and 2-thread runs of (c), best of each")
    ap.add_argument("--note", default="", help="a line about the machine's load, written into the file")
    a = ap.parse_args()

    load0 = os.getloadavg()
    seeds = [1000, 1001, 1002, 1003, 1004]
    c_ms, p_ms, ratio = pilot_ratio(seeds, a.repeats)
    print(f"(a) pilot 10 Hz: C++ pn {c_ms:.2f} ms/sim-s, Python pn {p_ms:.2f} ms/sim-s, ratio {ratio:.3f} (goal <= 1.10)")
    rtf = env_speed(a.env_steps, a.repeats)
    print(f"(b) CatchEnv.step at 50 Hz: {rtf:.0f} simulated s per wall s (goal >= 100)")
    t1, t2, c1, c2 = vec_throughput(a.vec_n, a.vec_steps, a.vec_repeats)
    print(f"(c) VecCatchEnv({a.vec_n}): 1 thread {t1:.0f} env steps/s, 2 threads {t2:.0f}, ratio {t2 / t1:.2f} "
          f"(goal >= 1.8); CPU obtained {c1:.2f} and {c2:.2f} cores")
    load1 = os.getloadavg()

    try:
        commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    except OSError:
        commit = "unknown"
    args, skip = [], False
    for x in sys.argv[1:]:  # the note is written below, not in the command
        if skip or x == "--note" or x.startswith("--note="):
            skip = x == "--note"
            continue
        args.append(x)
    cmd = "PYTHONPATH=build/python /usr/bin/python3 scripts/python_speed.py " + " ".join(args)
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    ok = lambda good: "met" if good else "**not met**"
    text = f"""# Python front end: speed

Written by `scripts/python_speed.py` (docs/PYTHON.md "Speed"); every figure is
the best of {a.repeats} runs ({a.vec_repeats} short ones for (c), 1- and 2-thread runs interleaved).

- Command: `{cmd.strip()}`
- Measured: {now}, commit {commit}, {platform.machine()}, {os.cpu_count()} CPUs,
  load average {load0[0]:.1f} before and {load1[0]:.1f} after (1 min).
{('- Note: ' + a.note) if a.note else ''}

| what | measured | goal | |
|---|---|---|---|
| (a) Python pilot at 10 Hz vs the C++ `pn` pilot, `Flight.run()` wall time per simulated second, catch_linear_2ms analytic, seeds {seeds[0]}–{seeds[-1]} (median) | C++ {c_ms:.2f} ms, Python {p_ms:.2f} ms: ratio **{ratio:.3f}** | ≤ 1.10 | {ok(ratio <= 1.10)} |
| (b) `CatchEnv.step` at 50 Hz (zero action, catch_linear_2ms analytic, {a.env_steps} steps) | **{rtf:.0f}x** real time | ≥ 100x | {ok(rtf >= 100)} |
| (c) `VecCatchEnv({a.vec_n})` env steps per second, 1 → 2 threads ({a.vec_steps} steps) | {t1:.0f} → {t2:.0f}: **{t2 / t1:.2f}x** | ≥ 1.8x | {ok(t2 / t1 >= 1.8)} |

CPU the process obtained over all (c) runs: {c1:.2f} cores with 1 thread,
{c2:.2f} with 2 (CPU seconds per wall second, spinning between steps included).
Below ~1.9 cores with 2 threads another process had part of the second core:
(c) then measures the machine's load as well as the scaling.
"""
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out, "w") as f:
        f.write(text.replace("\n\n\n", "\n\n"))
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
