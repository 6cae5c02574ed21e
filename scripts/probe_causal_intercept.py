#!/usr/bin/python3
"""What could a CAUSAL point mass catch of the recorded flights? (docs/PLANNER.md "Ambush probe")

The feasibility bound (docs/METRICS.md) knows the target's future; the
interceptor knows only its estimate. This offline probe sits between them: a
point mass with the carrier's envelope that knows the target's PRESENT state
exactly (no estimator, no latency) and remembers its past, flying one strategy,
the *ambush*:

- loiter under the centre of the last `watch_window` seconds of the target's
  track, `depth` metres below it (velocity law, speed-limited);
- at every replanning (50 Hz) look for the earliest T in [t_min, horizon]
  (every t_step) for which the minimum-energy cubic per axis from the carrier's
  state to the capture state (the ring's plane at the target, rising `rise`
  m/s relative, matched in velocity otherwise) keeps its end-point
  accelerations within the planning limits; the target at T is predicted by
  the track memory's replay of its last lap (docs/PLANNER.md "Strike, track
  memory"), blended into constant acceleration from the observed state below
  `short_s` seconds, or by constant velocity (no memory, or nothing matched:
  then at most `horizon_free` ahead); once striking, the next search starts at
  the strike's own T minus one replanning (it counts down);
- fly the cubic's initial acceleration (optimal-guidance ZEM/ZEV law), clipped
  to the airframe's thrust and tilt, through a first-order lag of `tau`.

Capture, as the net rule: the target's centre passes down through the ring's
plane (0.12 m above the carrier) within 0.32 m, at most 3 m/s relative;
within 0.6 m otherwise (or faster) it is a collision. With `--view` the
upward camera's rule applies as well: the target's angle from the thrust axis
within atan(half_tan) (the SPEC camera's narrower half field, 0.67), lost after
1 s out of view; without it the target is tracked throughout (an idealised
external track, e.g. the cue sensor of docs/CONFIG.md "cue").

The target's truth is flown by the simulator itself: one `rmpcatch run` per
recording with the hover pilot (the target's path does not depend on the
carrier), placed for each cell of config/campaigns/recorded_tuning.yaml (start
offsets every 2 s while 8 s remain, yaw 0/90/180/270, 6 or 10 m above, the
relative start's 200 px offset as 0.17 of the height in a direction drawn from
tuning seed 1000).

Run with Debian's /usr/bin/python3 (numpy) from the repository root, after a build:
  scripts/probe_causal_intercept.py [--rmpcatch build/rmpcatch] [--only 3|5|6] [--set key=value ...]
It prints one markdown table row per variant (docs/PLANNER.md has the output).
"""
import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np

G = 9.81
DT = 0.01  # the simulator's 100 Hz log
RECORDINGS = ((3, 49.4), (5, 19.2), (6, 30.2))

# The carrier's envelope (models/hexacopter.xml: six 6 N rotors, 1.53 kg; the
# controller's 45 deg tilt limit, config/controller.yaml), the interceptor's
# planning margin of 0.9 on thrust and tilt (config/planner.yaml).
THRUST_PER_MASS = 6 * 6.0 / 1.53


def defaults():
    return dict(
        thrust_frac=0.9, tilt_deg=40.5, vmax=13.0, tau=0.12,  # airframe
        view=0, half_tan=0.67,  # camera rule
        replan_dt=0.02,
        memory=1, mem_min_age=3.0, mem_match_m=4.0, mem_match_mps=4.0,  # track memory
        plan_h=11.0, plan_up=10.0, plan_down=8.0,  # cubic end-point acceleration limits
        t_min=0.3, t_final=0.2, t_step=0.05, horizon=2.5, horizon_free=1.5,
        short_s=1.0, rise=1.0,
        noise_m=0.0, noise_mps=0.0,  # white observation noise per replanning, per axis (0: the exact present state)
        filter_q=0.0,  # > 0: observe the position only (noise_m) through a constant-velocity Kalman filter, white-acceleration PSD q, m^2/s^3
        filter_ca=0,  # 1: the filter is constant-acceleration (filter_q then a white-jerk PSD, m^2/s^5)
        noise_frac=0.0,  # position noise grows with range: std = noise_m + noise_frac * range (a camera's)
        coast=0, lost_s=1.0,  # coast: observed only while in the camera's view, else predicted from the last observation; lost after lost_s out of view (with view)
        watch_window=7.0, depth=2.5, loiter_speed=6.0, kv=3.0)


def target_truth(rmpcatch, F, workdir):
    out = os.path.join(workdir, "tgt%d" % F)
    sets = {
        "scenario.duration_s": 60, "detector.kind": "analytic", "world.profile": "field",
        "target.path": "recorded", "target.start": "relative", "target.pixel_error_px": 0,
        "target.recorded.attitude_frame": "rdf",
        "target.recorded.file": "data/trajectories/uzh_fpv_indoor_forward_%d.csv" % F,
        "target.distance_min_m": 6, "target.distance_max_m": 6, "pilot.kind": "hover",
        "outcome.lost_after_s": 3600, "planner.switches.catching_enabled": "false"}
    cmd = [rmpcatch, "run", "config/scenarios/catch_stationary.yaml", "--seed", "1000", "--out", out, "--force", "-q"]
    for k, v in sets.items():
        cmd += ["--set", "%s=%s" % (k, v)]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    d = np.genfromtxt(os.path.join(out, "log.csv"), delimiter=",", names=True)
    return np.c_[d["target_x_m"], d["target_y_m"], d["target_z_m"]]


def cells():
    for F, length in RECORDINGS:
        t0 = 0.0
        while length - t0 >= 8.0 - 1e-9:
            for h in (6.0, 10.0):
                for yaw in (0, 90, 180, 270):
                    yield F, t0, yaw, h
            t0 += 2.0


def placed(P, t0, yaw_deg, h, rng):
    i0 = int(round(t0 / DT))
    Q = P[i0:] - P[i0]
    c, s = np.cos(np.radians(yaw_deg)), np.sin(np.radians(yaw_deg))
    Q = Q @ np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]).T
    ang = rng.uniform(0, 2 * np.pi)
    Q = Q + np.array([0.17 * h * np.cos(ang), 0.17 * h * np.sin(ang), h])
    return Q, np.gradient(Q, DT, axis=0)


def clip_thrust(acmd, a):
    """The acceleration the airframe gives for `acmd`: thrust tilt and magnitude limits."""
    tmax = THRUST_PER_MASS * a["thrust_frac"]
    tilt = np.radians(a["tilt_deg"])
    fz = min(max(acmd[2] + G, 0.0), tmax)
    fh = acmd[:2]
    nh = np.linalg.norm(fh)
    maxh = min(fz * np.tan(tilt), np.sqrt(max(tmax ** 2 - fz ** 2, 0.0)))
    if nh > maxh:
        fh = fh * (maxh / nh)
    return np.array([fh[0], fh[1], fz - G])


def in_view(pc, ac, pt, half_tan):
    axis = ac + np.array([0, 0, G])
    axis = axis / np.linalg.norm(axis)
    d = pt - pc
    cosang = d @ axis / np.linalg.norm(d)
    return cosang > 0 and np.sqrt(max(1 - cosang ** 2, 0)) <= half_tan * cosang


class Memory:
    """The target's observed states every 0.1 s; a replay of what followed the best match."""

    def __init__(self, a):
        self.a, self.t, self.p, self.v = a, [], [], []

    def add(self, t, p, v):
        if not self.t or t - self.t[-1] >= 0.1 - 1e-9:
            self.t.append(t)
            self.p.append(p.copy())
            self.v.append(v.copy())

    def replay(self, t, p, v):
        a = self.a
        T, P, V = np.array(self.t), np.array(self.p), np.array(self.v)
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


def predict(model, po, vo, ao, taus, short_s):
    if model is None:
        P, V = po + np.outer(taus, vo), np.tile(vo, (len(taus), 1))
    else:
        ts, ps, vs = model
        P, V = np.empty((len(taus), 3)), np.empty((len(taus), 3))
        for j in range(3):
            P[:, j] = np.interp(taus, ts, ps[:, j]) + np.maximum(taus - ts[-1], 0) * vs[-1, j]
            V[:, j] = np.interp(taus, ts, vs[:, j])
    short = taus < short_s
    if short.any():
        tt = taus[short][:, None]
        w = np.clip(2.0 - 2.0 * taus[short] / short_s, 0, 1)[:, None]
        P[short] = w * (po + vo * tt + 0.5 * ao * tt ** 2) + (1 - w) * P[short]
        V[short] = w * (vo + ao * tt) + (1 - w) * V[short]
    return P, V


class CvFilter:
    """Per axis, a constant-velocity Kalman filter on position measurements
    (std r) every dt, white-acceleration PSD q; starts at rest at the first one."""

    def __init__(self, p0, q, r, dt):
        self.x = np.zeros((3, 2))
        self.x[:, 0] = p0
        self.P = np.array([[r * r, 0.0], [0.0, 25.0]])
        self.F = np.array([[1.0, dt], [0.0, 1.0]])
        self.Q = q * np.array([[dt ** 3 / 3, dt ** 2 / 2], [dt ** 2 / 2, dt]])
        self.R = r * r

    def update(self, z, r=None):
        """One step; z None predicts only (no measurement); r overrides the measurement std."""
        self.x = self.x @ self.F.T
        self.P = self.F @ self.P @ self.F.T + self.Q
        if z is None:
            return self.x[:, 0].copy(), self.x[:, 1].copy()
        R = self.R if r is None else r * r
        k = self.P[:, 0] / (self.P[0, 0] + R)
        self.x = self.x + np.outer(z - self.x[:, 0], k)
        self.P = self.P - np.outer(k, self.P[0, :])
        return self.x[:, 0].copy(), self.x[:, 1].copy()


class CaFilter:
    """Per axis, a constant-acceleration Kalman filter on position measurements
    (std r) every dt, white-jerk PSD q (m^2/s^5); starts at rest at the first one."""

    def __init__(self, p0, q, r, dt):
        self.x = np.zeros((3, 3))
        self.x[:, 0] = p0
        self.P = np.diag([r * r, 25.0, 100.0])
        self.F = np.array([[1.0, dt, dt * dt / 2], [0.0, 1.0, dt], [0.0, 0.0, 1.0]])
        self.Q = q * np.array([[dt ** 5 / 20, dt ** 4 / 8, dt ** 3 / 6], [dt ** 4 / 8, dt ** 3 / 3, dt ** 2 / 2],
                               [dt ** 3 / 6, dt ** 2 / 2, dt]])
        self.R = r * r

    def update(self, z, r=None):
        """One step; z None predicts only; returns position, velocity, acceleration."""
        self.x = self.x @ self.F.T
        self.P = self.F @ self.P @ self.F.T + self.Q
        if z is not None:
            R = self.R if r is None else r * r
            k = self.P[:, 0] / (self.P[0, 0] + R)
            self.x = self.x + np.outer(z - self.x[:, 0], k)
            self.P = self.P - np.outer(k, self.P[0, :])
        return self.x[:, 0].copy(), self.x[:, 1].copy(), self.x[:, 2].copy()


def cubic_end_accels(p0, v0, pf, vf, Ts):
    """Per row of Ts: the accelerations at t = 0 and t = T of the minimum-energy
    (cubic) path from (p0, v0) to (pf[i], vf[i]) in time Ts[i]; the acceleration
    is linear in between."""
    Tc = np.asarray(Ts, float)[:, None]
    A = pf - p0 - Tc * v0
    B = vf - v0
    a0 = (6 * A - 2 * B * Tc) / Tc ** 2
    return a0, a0 + 6 * (B * Tc - 2 * A) / Tc ** 2


def fly(Q, V, a, rng=None):
    pc, vc, ac, cmd = np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3)
    rng = rng if rng is not None else np.random.default_rng(0)
    mem = Memory(a)
    last_seen, strike_T, prev_rel, vprev, ao = 0.0, None, None, None, np.zeros(3)
    kf, last_obs = None, None
    every = int(round(a["replan_dt"] / DT))
    limits = np.array([a["plan_h"], a["plan_up"], a["plan_down"]])
    for k in range(len(Q)):
        t, pt, vt = k * DT, Q[k], V[k]
        if in_view(pc, ac, pt, a["half_tan"]):
            last_seen = t
        elif a["view"] and t - last_seen > a["lost_s"]:
            return "lost"
        rel = pt - (pc + np.array([0, 0, 0.12]))
        if prev_rel is not None and prev_rel[2] > 0 >= rel[2]:
            w = prev_rel[2] / (prev_rel[2] - rel[2])
            miss = np.linalg.norm(prev_rel[:2] * (1 - w) + rel[:2] * w)
            if miss <= 0.32:
                return "caught" if np.linalg.norm(vt - vc) <= 3.0 else "collision"
            if miss < 0.6:
                return "collision"
        prev_rel = rel
        if k % every == 0:
            seen = last_seen == t or not a["coast"]
            sd = a["noise_m"] + a["noise_frac"] * np.linalg.norm(pt - pc)
            po = pt + rng.normal(0, sd, 3) if sd > 0 else pt
            vo = vt + rng.normal(0, a["noise_mps"], 3) if a["noise_mps"] > 0 else vt
            af = None
            if a["filter_q"] > 0 and a["filter_ca"]:
                kf = kf if kf is not None else CaFilter(po, a["filter_q"], max(sd, 1e-3), a["replan_dt"])
                po, vo, af = kf.update(po if seen else None, max(sd, 1e-3))
            elif a["filter_q"] > 0:
                kf = kf if kf is not None else CvFilter(po, a["filter_q"], max(sd, 1e-3), a["replan_dt"])
                po, vo = kf.update(po if seen else None, max(sd, 1e-3))
            elif not seen:
                if last_obs is not None:  # (None only before the first look: every start is in view)
                    tl, pl, vl, ml = last_obs
                    PP, VV = predict(ml, pl, vl, np.zeros(3), np.array([t - tl]), 0.0)
                    po, vo = PP[0], VV[0]
            if seen and a["filter_q"] <= 0:
                last_obs = (t, po.copy(), vo.copy(), mem.replay(t, po, vo) if a["memory"] else None)
            mem.add(t, po, vo)
            if af is not None:
                ao = af
            elif vprev is not None:
                ao = ao + 0.3 * ((vo - vprev) / a["replan_dt"] - ao)
            vprev = vo.copy()
            model = mem.replay(t, po, vo) if a["memory"] else None
            Ts = np.arange(a["t_min"], (a["horizon"] if model is not None else a["horizon_free"]) + 1e-9, a["t_step"])
            if strike_T is not None:
                Ts = np.r_[max(strike_T - a["replan_dt"], 0.5 * a["t_final"]), Ts]
            PT, VT = predict(model, po, vo, ao, Ts, a["short_s"])
            A0, AT = cubic_end_accels(pc, vc, PT - np.array([0, 0, 0.12]), VT + np.array([0, 0, a["rise"]]), Ts)
            ok = ((np.maximum(np.linalg.norm(A0[:, :2], axis=1), np.linalg.norm(AT[:, :2], axis=1)) <= limits[0])
                  & (np.maximum(A0[:, 2], AT[:, 2]) <= limits[1]) & (np.minimum(A0[:, 2], AT[:, 2]) >= -limits[2]))
            if ok.any():
                j = int(np.argmax(ok))
                strike_T, cmd = Ts[j], A0[j]
            else:
                strike_T = None
                recent = np.array([p for tt, p in zip(mem.t, mem.p) if t - tt <= a["watch_window"]])
                goal = recent.mean(axis=0) - np.array([0, 0, a["depth"]])
                e = goal - pc
                ne = np.linalg.norm(e)
                vdes = e / max(ne, 1e-9) * min(ne, a["loiter_speed"]) * min(1.0, ne)
                cmd = a["kv"] * (vdes - vc)
        ac = ac + (clip_thrust(cmd, a) - ac) * min(1.0, DT / a["tau"])
        vc = vc + ac * DT
        sp = np.linalg.norm(vc[:2])
        if sp > a["vmax"]:
            vc[:2] *= a["vmax"] / sp
        pc = pc + vc * DT
    return "escaped"


def run_variant(truth, a, only):
    rng = np.random.default_rng(1000)
    noise = np.random.default_rng(2000)  # its own stream: the placements are the same in every variant
    res = {}
    for F, t0, yaw, h in cells():
        Q, V = placed(truth[F], t0, yaw, h, rng)  # the draw happens for every cell: --only keeps placements
        if only and F != only:
            continue
        res.setdefault(F, []).append(fly(Q, V, a, noise))
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--rmpcatch", default="build/rmpcatch")
    ap.add_argument("--only", type=int, default=0, choices=(0, 3, 5, 6))
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="one variant's parameter (default: the table's variants); keys: " + ", ".join(defaults()))
    args = ap.parse_args()
    base = defaults()
    if args.set:
        v = dict(base)
        for kv in args.set:
            k, _, val = kv.partition("=")
            if k not in base:
                sys.exit("probe_causal_intercept.py: --set %s: unknown key (keys: %s)" % (k, ", ".join(base)))
            v[k] = float(val)
        variants = [(" ".join(args.set), v)]
    else:
        variants = [
            ("ambush, track memory, tracked throughout", {}),
            ("the same, no track memory (constant velocity / acceleration)", {"memory": 0}),
            ("the same with memory, loitering 6 m below", {"depth": 6.0}),
            ("ambush, track memory, camera view rule (lost after 1 s)", {"view": 1}),
        ]
        variants = [(name, dict(base, **over)) for name, over in variants]
    with tempfile.TemporaryDirectory() as work:
        truth = {F: target_truth(args.rmpcatch, F, work) for F, _ in RECORDINGS}
        print("| variant | caught of n | fwd3 / fwd5 / fwd6 | outcomes |")
        print("|---|---|---|---|")
        for name, a in variants:
            res = run_variant(truth, a, args.only)
            allr = [o for F in sorted(res) for o in res[F]]
            per = ", ".join("%d/%d" % (res[F].count("caught"), len(res[F])) for F in sorted(res))
            outs = ", ".join("%s %d" % (k, allr.count(k)) for k in ("caught", "escaped", "collision", "lost") if allr.count(k))
            print("| %s | %d/%d | %s | %s |" % (name, allr.count("caught"), len(allr), per, outs))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
