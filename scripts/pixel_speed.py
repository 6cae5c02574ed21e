#!/usr/bin/env python3
"""Speed of CatchEnv's pixels (docs/PERFORMANCE.md "Pixels"), against the plain analytic step in the same run.

Simulated seconds per wall second (x real time) of CatchEnv.step at 50 Hz on
catch_linear_2ms with the analytic detector: (a) the state vector alone, (b)
image_observation=S for each --sizes S (render::SmallPicture: the upward
camera in its own small context at 2S x 2S, coarse tessellation, box-filtered,
the sky painted on the CPU; and the same with image_sky=False), (c) the state vector plus render() of each view after every
step. Runs of the cases are interleaved and each figure is the best of
--repeats, to take out some of a shared machine's noise; the ratio to (a) is
the number to read. The actions follow the target (a chase PD on the
observation), so the target stays in view. Timing only: nothing is asserted.

    PYTHONPATH=build/python /usr/bin/python3 scripts/pixel_speed.py [--steps 500] [--repeats 3] [--sizes 64 32]
"""

import argparse
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
if os.path.isdir(os.path.join(ROOT, "build", "python")) and "PYTHONPATH" not in os.environ:
    sys.path.insert(0, os.path.join(ROOT, "build", "python"))

from rmpcatch.env import CatchEnv  # noqa: E402

SCENARIO = os.path.join(ROOT, "config", "scenarios", "catch_linear_2ms.yaml")
ANALYTIC = {"detector.kind": "analytic", "planner.switches.catching_enabled": False}


def action(state):
    rel, rel_v = state[13:16] + [0.0, 0.0, -4.0], state[16:19]
    return np.clip(1.5 * rel + 1.2 * rel_v, -5.0, 5.0) if state[19] > 0 else -state[3:6]


def speed(env, steps, render):
    """Simulated s per wall s over `steps` steps (episodes restarted as they end)."""
    obs, _ = env.reset(seed=1)
    sim = 0.0
    t0 = time.perf_counter()
    for _ in range(steps):
        state = obs["state"] if isinstance(obs, dict) else obs
        obs, _, term, trunc, _ = env.step(action(state))
        if render:
            env.render()
        sim += env.dt
        if term or trunc:
            obs, _ = env.reset()
    return sim / (time.perf_counter() - t0)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=500, help="steps per run (50 per simulated second)")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--sizes", type=int, nargs="+", default=[64, 32])
    args = ap.parse_args()
    cases = {"state vector (analytic step)": (CatchEnv(SCENARIO, overrides=ANALYTIC), False)}
    for s in args.sizes:
        cases[f"image_observation={s}"] = (CatchEnv(SCENARIO, overrides=ANALYTIC, image_observation=s), False)
        try:
            cases[f"image_observation={s}, image_sky=False"] = (
                CatchEnv(SCENARIO, overrides=ANALYTIC, image_observation=s, image_sky=False), False)
        except TypeError:  # a module from before image_sky (comparing builds)
            pass
    for view in ("camera", "chase"):
        env = CatchEnv(SCENARIO, overrides=ANALYTIC, render_mode="rgb_array", render_view=view)
        cases[f"render() {view} {env.render_size[0]}x{env.render_size[1]} every step"] = (env, True)
    best = {k: 0.0 for k in cases}
    for _ in range(args.repeats):
        for k, (env, render) in cases.items():
            best[k] = max(best[k], speed(env, args.steps, render))
    base = best["state vector (analytic step)"]
    print(f"| CatchEnv.step at 50 Hz, catch_linear_2ms, analytic detector ({args.steps} steps, best of "
          f"{args.repeats}) | x real time | vs the analytic step |")
    print("|---|---|---|")
    for k, v in best.items():
        print(f"| {k} | {v:.0f} | {v / base:.3f} |")


if __name__ == "__main__":
    main()
