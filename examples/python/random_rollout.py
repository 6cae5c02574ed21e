#!/usr/bin/env python3
"""Random actions in rmpcatch.env.CatchEnv: prints each episode's return.

Each step samples a set point from the action space (seeded): an acceleration,
or with --action body_rate body rates and a collective thrust; it flies it for
one action period (1/50 s) and adds up the reward. Random actions
do not catch anything: the point is the loop, the seeding and the numbers.

    PYTHONPATH=build/python python3 examples/python/random_rollout.py --episodes 3 --steps 200 --seed 1
"""

import argparse
import os

from rmpcatch.env import CatchEnv

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_SCENARIO = os.path.join(HERE, "..", "..", "config", "scenarios", "catch_linear_2ms.yaml")


def rollout(episodes=3, steps=200, seed=1, scenario=DEFAULT_SCENARIO, detector="analytic", action="acceleration"):
    """[(episode return, outcome, steps flown, seed)] of `episodes` random-action episodes."""
    env = CatchEnv(scenario, overrides={"detector.kind": detector}, action=action)
    env.action_space.seed(seed)
    results = []
    for episode in range(episodes):
        obs, info = env.reset(seed=seed + episode)
        total, n = 0.0, 0
        for n in range(1, steps + 1):
            obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
            total += reward
            if terminated or truncated:
                break
        results.append((total, info["outcome"], n, info["seed"]))
    return results


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=3)
    ap.add_argument("--steps", type=int, default=200, help="at most this many steps per episode")
    ap.add_argument("--seed", type=int, default=1, help="episode i is flown with seed + i; actions from this seed")
    ap.add_argument("--scenario", default=DEFAULT_SCENARIO)
    ap.add_argument("--detector", default="analytic", choices=["analytic", "rendered"])
    ap.add_argument("--action", default="acceleration", choices=["acceleration", "body_rate"])
    a = ap.parse_args()
    results = rollout(a.episodes, a.steps, a.seed, a.scenario, a.detector, a.action)
    for i, (ret, outcome, n, seed) in enumerate(results):
        print(f"episode {i} (seed {seed}): return {ret:.3f} after {n} steps, outcome {outcome}")


if __name__ == "__main__":
    main()
