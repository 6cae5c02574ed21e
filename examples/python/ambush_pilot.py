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
import numpy as np

G = 9.81


class AmbushPilot:
    uses_camera = True

    def __init__(self, **kw):
        # The probe's defaults (scripts/probe_causal_intercept.py); use_a > 0 takes the
        # estimate's acceleration (times use_a), 0 differences its velocities as the probe does.
        self.a = dict(mem_min_age=3.0, mem_match_m=4.0, mem_match_mps=4.0, plan_h=11.0, plan_up=10.0, plan_down=8.0,
                      t_min=0.3, t_final=0.2, t_step=0.05, horizon=2.5, horizon_free=1.5, short_s=1.0, rise=1.0,
                      watch_window=7.0, depth=2.5, loiter_speed=6.0, kv=3.0, replan_dt=0.02, cap_h=0.12, use_a=1.0)
        self.a.update(kw)

    def reset(self, setup):
        self.mt, self.mp, self.mv = [], [], []
        self.strike_T = None
        self.vprev = None
        self.ao = np.zeros(3)
        self.calls = 0
        self.strikes = 0

    def replay(self, t, p, v):
        a = self.a
        if not self.mt:
            return None
        T, P, V = np.array(self.mt), np.array(self.mp), np.array(self.mv)
        old = T <= t - a["mem_min_age"]
        if not old.any():
            return None
        dp = np.linalg.norm(P[old] - p, axis=1) / a["mem_match_m"]
        dv = np.linalg.norm(V[old] - v, axis=1) / a["mem_match_mps"]
        cost = dp ** 2 + dv ** 2 + 0.1 * (t - T[old]) / a["mem_min_age"]
        cost[(dp > 1) | (dv > 1)] = np.inf
        i = int(np.argmin(cost))
        if not np.isfinite(cost[i]):
            return None
        return T[i:] - T[i], P[i:] + (p - P[i]), V[i:]

    def plan(self, t, carrier, detection, estimate):
        a = self.a
        self.calls += 1
        pc, vc = np.array(carrier.position), np.array(carrier.velocity)
        if estimate is None or not estimate.valid:
            return list(-2.0 * vc)
        po, vo = np.array(estimate.position), np.array(estimate.velocity)
        if a["use_a"] > 0:
            self.ao = a["use_a"] * np.array(estimate.acceleration)
        elif self.vprev is not None:
            self.ao = self.ao + 0.3 * ((vo - self.vprev) / a["replan_dt"] - self.ao)
        self.vprev = vo.copy()
        if not self.mt or t - self.mt[-1] >= 0.1 - 1e-9:
            self.mt.append(t); self.mp.append(po.copy()); self.mv.append(vo.copy())
        model = self.replay(t, po, vo)
        Ts = np.arange(a["t_min"], (a["horizon"] if model is not None else a["horizon_free"]) + 1e-9, a["t_step"])
        if self.strike_T is not None:
            Ts = np.r_[max(self.strike_T - a["replan_dt"], 0.5 * a["t_final"]), Ts]
        PT, VT = self.predict(model, po, vo, self.ao, Ts)
        Tc = Ts[:, None]
        A = PT - np.array([0, 0, a["cap_h"]]) - pc - Tc * vc
        B = VT + np.array([0, 0, a["rise"]]) - vc
        A0 = (6 * A - 2 * B * Tc) / Tc ** 2
        AT = A0 + 6 * (B * Tc - 2 * A) / Tc ** 2
        ok = ((np.maximum(np.linalg.norm(A0[:, :2], axis=1), np.linalg.norm(AT[:, :2], axis=1)) <= a["plan_h"])
              & (np.maximum(A0[:, 2], AT[:, 2]) <= a["plan_up"]) & (np.minimum(A0[:, 2], AT[:, 2]) >= -a["plan_down"]))
        if ok.any():
            j = int(np.argmax(ok))
            if self.strike_T is None:
                self.strikes += 1
            self.strike_T = Ts[j]
            return list(A0[j])
        self.strike_T = None
        recent = np.array([p for tt, p in zip(self.mt, self.mp) if t - tt <= a["watch_window"]])
        goal = recent.mean(axis=0) - np.array([0, 0, a["depth"]])
        e = goal - pc
        ne = np.linalg.norm(e)
        vdes = e / max(ne, 1e-9) * min(ne, a["loiter_speed"]) * min(1.0, ne)
        return list(a["kv"] * (vdes - vc))

    def predict(self, model, po, vo, ao, taus):
        a = self.a
        if model is None:
            P, V = po + np.outer(taus, vo), np.tile(vo, (len(taus), 1))
        else:
            ts, ps, vs = model
            P, V = np.empty((len(taus), 3)), np.empty((len(taus), 3))
            for j in range(3):
                P[:, j] = np.interp(taus, ts, ps[:, j]) + np.maximum(taus - ts[-1], 0) * vs[-1, j]
                V[:, j] = np.interp(taus, ts, vs[:, j])
        short = taus < a["short_s"]
        if short.any():
            tt = taus[short][:, None]
            w = np.clip(2.0 - 2.0 * taus[short] / a["short_s"], 0, 1)[:, None]
            P[short] = w * (po + vo * tt + 0.5 * ao * tt ** 2) + (1 - w) * P[short]
            V[short] = w * (vo + ao * tt) + (1 - w) * V[short]
        return P, V


