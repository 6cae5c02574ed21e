#!/usr/bin/env python3
"""Step throughput of PursuitEvasionEnv (docs/PERFORMANCE.md "Pursuit-evasion env"), beside CatchEnv in the same run.

Each case steps episodes of the evasive campaign's engagement (catch_stationary,
target.path: evader, analytic detector, 20 s episodes, 50 Hz actions) for
--steps steps (auto-resets by hand, seeds 1, 2, ...), --repeats times,
interleaved, and prints the best of each as env steps per wall second and
simulated seconds per wall second (x real time). Cases:
  catch_env         CatchEnv on the same scenario (the evader scripted, flee), zero action
  pe_agents         PursuitEvasionEnv, both agents, constant actions (the env's own cost)
  pe_agents_flee    the same with the example's flee policy for the evader (examples/python/pursuit_evasion.py)
  pe_interceptor    PursuitEvasionEnv, pursuer="interceptor", constant evader action
Timing only, no assertions.

    PYTHONPATH=build/python /usr/bin/python3 scripts/pe_speed.py [--steps 3000] [--repeats 3]
"""

import argparse
import importlib.util
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
if os.path.isdir(os.path.join(ROOT, "build", "python")) and "PYTHONPATH" not in os.environ:
    sys.path.insert(0, os.path.join(ROOT, "build", "python"))

from rmpcatch.env import CatchEnv  # noqa: E402
from rmpcatch.pursuit_evasion import PursuitEvasionEnv  # noqa: E402

SCENARIO = os.path.join(ROOT, "config", "scenarios", "catch_stationary.yaml")
SETS = {"detector.kind": "analytic", "planner.switches.catching_enabled": True, "target.speed_mps": 2.0}
LIMIT_S = 20.0


def example():
    spec = importlib.util.spec_from_file_location("pe_example", os.path.join(ROOT, "examples", "python",
                                                                             "pursuit_evasion.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def run_catch(steps):
    env = CatchEnv(SCENARIO, overrides={**SETS, "target.path": "evader"}, max_episode_s=LIMIT_S)
    seed = 1
    env.reset(seed=seed)
    a = [0.0, 0.0, 0.0]
    t0 = time.perf_counter()
    for _ in range(steps):
        _, _, term, trunc, _ = env.step(a)
        if term or trunc:
            seed += 1
            env.reset(seed=seed)
    return time.perf_counter() - t0, env.dt


def run_pe(steps, pursuer, flee):
    env = PursuitEvasionEnv(SCENARIO, overrides=SETS, pursuer=pursuer, max_episode_s=LIMIT_S)
    policy = example().Flee(env.evader_params) if flee else None
    seed = 1
    obs, _ = env.reset(seed=seed)
    if policy:
        policy.reset(obs["evader"])
    const = {"pursuer": [0.0, 0.0, 0.0], "evader": [1.0, 0.0, 0.5]}
    t0 = time.perf_counter()
    for _ in range(steps):
        actions = {a: const[a] for a in env.agents}
        if policy:
            actions["evader"] = policy(obs["evader"])
        obs, _, _, _, _ = env.step(actions)
        if not env.agents:
            seed += 1
            obs, _ = env.reset(seed=seed)
            if policy:
                policy.reset(obs["evader"])
    return time.perf_counter() - t0, env.dt


CASES = {
    "catch_env": lambda n: run_catch(n),
    "pe_agents": lambda n: run_pe(n, "agent", False),
    "pe_agents_flee": lambda n: run_pe(n, "agent", True),
    "pe_interceptor": lambda n: run_pe(n, "interceptor", False),
}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=3000)
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    best = {k: float("inf") for k in CASES}
    dt = {}
    for _ in range(a.repeats):
        for name, fn in CASES.items():
            wall, dt[name] = fn(a.steps)
            best[name] = min(best[name], wall)
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    print(f"# commit {commit}, load average {os.getloadavg()[0]:.1f}, {a.steps} steps x best of {a.repeats}")
    print("| case | env steps/s | x real time | / catch_env |")
    print("|---|---|---|---|")
    for name in CASES:
        sps = a.steps / best[name]
        print(f"| {name} | {sps:.0f} | {sps * dt[name]:.0f}x | {best['catch_env'] / best[name]:.2f} |")


if __name__ == "__main__":
    main()
