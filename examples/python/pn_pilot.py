#!/usr/bin/env python3
"""A proportional-navigation pilot written in Python, flown by the C++ loop.

The law of the C++ baseline (src/flight/pn_pilot.cpp, pilot.kind=pn) on the
flight's target estimate: aim at a point standoff_m below the target (at the
target once horizontally within catch_radius_m), with the line of sight r from
the carrier to the aim point, Omega = (r x r') / |r|^2 and V_c = -r' . r_hat,

    a = N V_c (Omega x r_hat) + k (V_wanted - V_c) r_hat,

returned as an acceleration set point (rmpcatch clamps it into the airframe's
envelope and holds it until the next call, 10 Hz). Without a valid track it
brakes to rest.

    PYTHONPATH=build/python python3 examples/python/pn_pilot.py --seed 1000
"""

import argparse
import math
import os

import rmpcatch


class PnPilot:
    uses_camera = True  # the flight runs the camera; the lost and catch rules apply

    def __init__(self, navigation_constant=3.0, standoff_m=4.0, catch_radius_m=0.5,
                 closing_speed_mps=3.0, closing_gain_per_s=2.0):
        self.n = navigation_constant
        self.standoff_m = standoff_m
        self.catch_radius_m = catch_radius_m
        self.closing_speed_mps = closing_speed_mps
        self.k = closing_gain_per_s
        self.calls = 0

    def reset(self, setup):
        self.calls = 0

    def plan(self, t, carrier, detection, estimate):
        # Three-vectors as plain floats: for vectors this small, numpy's per-call
        # overhead (np.cross ~10 us) would cost more than the physics between calls.
        self.calls += 1
        p, v = carrier.position.tolist(), carrier.velocity.tolist()
        if estimate is None or not estimate.valid:
            return [-2.0 * x for x in v]  # no track: brake to rest
        target, target_v = estimate.position.tolist(), estimate.velocity.tolist()
        close = math.hypot(target[0] - p[0], target[1] - p[1]) < self.catch_radius_m
        aim = [target[0], target[1], target[2] - (0.0 if close else self.standoff_m)]
        r = sub(aim, p)
        r_dot = sub(target_v, v)
        rng = math.sqrt(dot(r, r))
        if rng < 1e-6:
            return [0.0, 0.0, 0.0]
        los = [x / rng for x in r]
        omega = [x / (rng * rng) for x in cross(r, r_dot)]
        v_c = -dot(r_dot, los)
        v_want = min(self.closing_speed_mps, rng * self.k * 0.5)  # stop at the aim point
        turn = cross(omega, los)
        return [self.n * v_c * turn[i] + self.k * (v_want - v_c) * los[i] for i in range(3)]


def sub(a, b):
    return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


SCENARIO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "config", "scenarios",
                        "catch_linear_2ms.yaml")


def fly(seed, overrides=None):
    """One catch_linear_2ms flight with the Python PN pilot: the Flight after run()."""
    flight = rmpcatch.Flight(SCENARIO, seed=seed, overrides=overrides or {"detector.kind": "analytic"},
                             pilot=PnPilot())
    flight.run()
    return flight


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=1000)
    args = ap.parse_args()
    f = fly(args.seed)
    s = f.summary()
    print(f"seed {args.seed}: {f.outcome} after {f.sim_time_s:.2f} s, "
          f"capture relative speed {s['capture']['relative_speed_mps']}, "
          f"{s['replans']} pilot calls, {s['real_time_factor']:.0f}x real time")
