#!/usr/bin/env python3
"""The offline ambush probe's law (scripts/probe_causal_intercept.py) as a Python
pilot, to fly it in the simulator itself (docs/PLANNER.md "The probe's law in the
flight").

It keeps the target's estimated states every 0.1 s (a track memory), loiters
`depth` m under the centre of the last `watch_window` s of them, and at every
call looks for the earliest T in [t_min, horizon] for which the minimum-energy
cubic per axis from the carrier's state to the capture state (the net's ring,
`cap_h` m above the carrier's origin, at the predicted target, matched in
velocity and rising `rise` m/s relative) keeps its end accelerations within
the planning limits; the target at T is the memory's replay of what followed
its best match (the last lap), blended into constant acceleration below
`short_s`. It returns the cubic's initial acceleration as the set point (the
ZEM/ZEV law); once striking, the next search starts at the strike's own T
minus one call. Fly it at 50 Hz (`sim.planner_rate_hz=50`), e.g. on the
recorded tuning set (Debian's /usr/bin/python3):

    PYTHONPATH=build/python:examples/python /usr/bin/python3 -m rmpcatch campaign \\
      config/campaigns/recorded_tuning.yaml --jobs 2 --no-plots --out /tmp/amb \\
      --set pilot.kind=python --set pilot.python=ambush_pilot:AmbushPilot \\
      --set sim.planner_rate_hz=50 --set camera.gimbal.enabled=true \\
      --set camera.gimbal.max_angle_deg=90 [--set estimator.oracle=true]
"""
import importlib.util
import os

import numpy as np

# The probe's own parts (scripts/probe_causal_intercept.py): its track memory,
# prediction and cubic, so that the pilot and the probe fly the same law.
_PROBE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "probe_causal_intercept.py")
_spec = importlib.util.spec_from_file_location("probe_causal_intercept", _PROBE)
probe = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(probe)


class AmbushPilot:
    uses_camera = True

    def __init__(self, **kw):
        # The probe's defaults; use_a > 0 takes the estimate's acceleration (times
        # use_a), 0 differences its velocities as the probe does.
        self.a = dict(probe.defaults(), cap_h=0.12, use_a=1.0)
        self.a.update(kw)

    def reset(self, setup):
        self.mem = probe.Memory(self.a)
        self.strike_T = None
        self.vprev = None
        self.ao = np.zeros(3)
        self.calls = 0
        self.strikes = 0

    def plan(self, t, carrier, detection, estimate):
        a = self.a
        self.calls += 1
        pc, vc = np.array(carrier.position), np.array(carrier.velocity)
        if estimate is None or not estimate.valid:
            return list(-2.0 * vc)  # no track: brake to rest
        po, vo = np.array(estimate.position), np.array(estimate.velocity)
        if a["use_a"] > 0:
            self.ao = a["use_a"] * np.array(estimate.acceleration)
        elif self.vprev is not None:
            self.ao = self.ao + 0.3 * ((vo - self.vprev) / a["replan_dt"] - self.ao)
        self.vprev = vo.copy()
        self.mem.add(t, po, vo)
        model = self.mem.replay(t, po, vo)
        Ts = np.arange(a["t_min"], (a["horizon"] if model is not None else a["horizon_free"]) + 1e-9, a["t_step"])
        if self.strike_T is not None:  # a strike counts its T down
            Ts = np.r_[max(self.strike_T - a["replan_dt"], 0.5 * a["t_final"]), Ts]
        PT, VT = probe.predict(model, po, vo, self.ao, Ts, a["short_s"])
        A0, AT = probe.cubic_end_accels(pc, vc, PT - np.array([0, 0, a["cap_h"]]), VT + np.array([0, 0, a["rise"]]), Ts)
        ok = ((np.maximum(np.linalg.norm(A0[:, :2], axis=1), np.linalg.norm(AT[:, :2], axis=1)) <= a["plan_h"])
              & (np.maximum(A0[:, 2], AT[:, 2]) <= a["plan_up"]) & (np.minimum(A0[:, 2], AT[:, 2]) >= -a["plan_down"]))
        if ok.any():
            j = int(np.argmax(ok))
            if self.strike_T is None:
                self.strikes += 1
            self.strike_T = Ts[j]
            return list(A0[j])
        self.strike_T = None  # no strike fits: loiter under the recent track's centre
        recent = np.array([p for tt, p in zip(self.mem.t, self.mem.p) if t - tt <= a["watch_window"]])
        goal = recent.mean(axis=0) - np.array([0, 0, a["depth"]])
        e = goal - pc
        ne = np.linalg.norm(e)
        vdes = e / max(ne, 1e-9) * min(ne, a["loiter_speed"]) * min(1.0, ne)
        return list(a["kv"] * (vdes - vc))
