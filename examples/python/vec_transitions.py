#!/usr/bin/env python3
"""Transitions from VecCatchEnv as a learner stores them (same-step auto-reset).

VecCatchEnv resets an env within the step its episode ends (Gymnasium 1.x's
AutoresetMode.SAME_STEP): the returned observation of that env is then the
new episode's first, and the transition's next observation is
info["final_obs"][i]. This example collects (obs, action, reward, next_obs,
terminated, truncated) with the chase PD of the tests as the behaviour policy, sent as
normalised [-1, 1] actions, and prints per finished episode its seed,
outcome, return and the sums of its reward terms (docs/PYTHON.md "Reward").

    PYTHONPATH=build/python /usr/bin/python3 examples/python/vec_transitions.py --envs 4 --steps 600
"""

import argparse
import os

import numpy as np

from rmpcatch.env import REWARD_TERMS, VecCatchEnv

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def chase(obs):
    """The chase PD of the tests on the estimate (m/s², world frame), per env; damping without a track."""
    return np.where(obs[:, 19:20] > 0, 2.0 * obs[:, 13:16] + 2.5 * obs[:, 16:19], -2.0 * obs[:, 3:6])


def collect(envs=4, steps=600, seed=1, threads=None):
    """(transitions, episodes): transitions as (obs, action, reward, next_obs, terminated, truncated)
    arrays over the envs; episodes as (seed, outcome, return, {term: sum}) of every episode that ended."""
    env = VecCatchEnv(envs, scenario=os.path.join(ROOT, "config", "scenarios", "catch_linear_2ms.yaml"),
                      overrides={"detector.kind": "analytic"}, normalize_actions=True, threads=threads)
    assert env.metadata["autoreset_mode"].value == "SameStep"
    low, high = env._core.action_low, env._core.action_high  # the physical box [-1, 1] maps onto
    obs, _ = env.reset(seed=seed)
    sums = np.zeros((envs, len(REWARD_TERMS)))
    transitions, episodes = [], []
    for _ in range(steps):
        a = np.clip(2.0 * (chase(obs) - low) / (high - low) - 1.0, -1.0, 1.0)  # physical -> [-1, 1]
        next_obs, reward, terminated, truncated, info = env.step(a)
        stored = next_obs.copy()
        terms = np.stack([info["reward_terms"][k] for k in REWARD_TERMS], axis=1)
        if "final_obs" in info:  # envs that ended: the transition ends in the final observation
            fi = info["final_info"]
            for i in np.flatnonzero(info["_final_obs"]):
                stored[i] = info["final_obs"][i]
                terms[i] = [fi["reward_terms"][k][i] for k in REWARD_TERMS]
        sums += terms
        if "final_obs" in info:
            for i in np.flatnonzero(info["_final_obs"]):
                episodes.append((int(fi["seed"][i]), str(fi["outcome"][i]), float(fi["episode_return"][i]),
                                 dict(zip(REWARD_TERMS, sums[i].tolist()))))
                sums[i] = 0.0
        transitions.append((obs, a, reward, stored, terminated, truncated))
        obs = next_obs
    env.close()
    return transitions, episodes


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--envs", type=int, default=4)
    ap.add_argument("--steps", type=int, default=600)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    transitions, episodes = collect(args.envs, args.steps, args.seed)
    print(f"{len(transitions) * args.envs} transitions, {len(episodes)} finished episodes")
    for seed, outcome, ret, terms in episodes:
        parts = ", ".join(f"{k} {v:+.1f}" for k, v in terms.items())
        print(f"seed {seed}: {outcome}, return {ret:.1f} ({parts})")


if __name__ == "__main__":
    main()
