#!/usr/bin/env python3
"""Two agents in rmpcatch.pursuit_evasion.PursuitEvasionEnv: prints each episode's outcome and returns.

--pursuer interceptor (the default): the carrier is the built-in interceptor
pilot and the evader agent is a hand-written policy on the evader's own
observation: "flee" (the scripted flee strategy of target.path: evader,
re-written as a policy: straight away from the sensed carrier, tilted up,
at top speed; it cruises until it senses the carrier) or "random" (a random
desired velocity each step). --pursuer agent: the carrier is an agent too,
here a clipped chase PD on its observation (CatchEnv's layout).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/pursuit_evasion.py --episodes 3 --seed 1
    PYTHONPATH=build/python /usr/bin/python3 examples/python/pursuit_evasion.py --pursuer agent --evader random
"""

import argparse
import math
import os

import numpy as np

from rmpcatch.pursuit_evasion import EVADER_OBSERVATION_NAMES, PursuitEvasionEnv

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_SCENARIO = os.path.join(HERE, "..", "..", "config", "scenarios", "catch_stationary.yaml")
# The evasive campaign's engagement (config/campaigns/evasive.yaml), analytic detector.
OVERRIDES = {"detector.kind": "analytic", "planner.switches.catching_enabled": True, "target.speed_mps": 2.0}
E = {name: i for i, name in enumerate(EVADER_OBSERVATION_NAMES)}


class Flee:
    """The flee strategy as a policy: away from the sensed carrier + up_weight x up, at top speed."""

    def __init__(self, params):
        self.vmax = params["speed_max_mps"]
        self.up = params["flee_up_weight"]
        self.cruise = None

    def reset(self, obs):
        self.cruise = list(obs[E["evader_vx"]:E["evader_vz"] + 1])  # it cruises as it started

    def __call__(self, obs):
        if obs[E["carrier_sensed"]] == 0.0:
            return self.cruise
        rx, ry, rz = -obs[E["carrier_rel_x"]], -obs[E["carrier_rel_y"]], -obs[E["carrier_rel_z"]]
        n = math.sqrt(rx * rx + ry * ry + rz * rz) or 1.0
        dx, dy, dz = rx / n, ry / n, rz / n + self.up
        if obs[E["ceiling_room_m"]] < 1.0:
            dz = min(dz, 0.0)  # no climbing under the ceiling
        n = math.sqrt(dx * dx + dy * dy + dz * dz) or 1.0
        return [dx / n * self.vmax, dy / n * self.vmax, dz / n * self.vmax]


def chase(obs, gain=1.5, damping=2.0, limit=6.0):
    """The pursuer agent: a clipped PD toward the estimated target (observation elements 13-18)."""
    a = gain * np.asarray(obs[13:16]) + damping * np.asarray(obs[16:19])
    n = np.linalg.norm(a)
    return a * (limit / n) if n > limit else a


def play(episodes=3, seed=1, pursuer="interceptor", evader="flee", scenario=DEFAULT_SCENARIO, max_episode_s=20.0):
    """[(seed, outcome, time_s, {agent: return})] of `episodes` episodes."""
    env = PursuitEvasionEnv(scenario, overrides=OVERRIDES, pursuer=pursuer, max_episode_s=max_episode_s)
    env.action_space("evader").seed(seed)
    flee = Flee(env.evader_params)
    results = []
    for episode in range(episodes):
        obs, infos = env.reset(seed=seed + episode)
        flee.reset(obs["evader"])
        returns = {a: 0.0 for a in env.agents}
        while env.agents:
            actions = {"evader": flee(obs["evader"]) if evader == "flee" else env.action_space("evader").sample()}
            if "pursuer" in env.agents:
                actions["pursuer"] = chase(obs["pursuer"])
            obs, rewards, terminations, truncations, infos = env.step(actions)
            for a, r in rewards.items():
                returns[a] += r
        info = infos["evader"]
        results.append((int(info["seed"]), info["outcome"], info["time_s"], returns))
    return results


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=3)
    ap.add_argument("--seed", type=int, default=1, help="episode i is flown with seed + i")
    ap.add_argument("--pursuer", default="interceptor", help="'agent' or a C++ pilot kind (interceptor, pn, ...)")
    ap.add_argument("--evader", default="flee", choices=["flee", "random"])
    ap.add_argument("--max-episode-s", type=float, default=20.0)
    a = ap.parse_args()
    for seed, outcome, t, returns in play(a.episodes, a.seed, a.pursuer, a.evader, max_episode_s=a.max_episode_s):
        rets = ", ".join(f"{k} {v:.2f}" for k, v in returns.items())
        print(f"seed {seed}: {outcome} at {t:.2f} s; returns: {rets}")


if __name__ == "__main__":
    main()
