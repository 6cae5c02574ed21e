#!/usr/bin/python3
"""How well can a racing quadrotor's own past predict it 0.5-1 s ahead?
(docs/PLANNER.md "How far the target's past can predict it")

An offline probe on the development recordings (data/trajectories/) with the
target's TRUE state, on a 0.02 s grid (Catmull-Rom through the 10 Hz samples).
At every 0.1 s, once the track memory's rule finds a match (a past state at
least 3 s old within 4 m and 4 m/s, the pilot's pilot.ambush.memory_* values),
it gives the horizontal error h seconds ahead of:
  last lap      the memory's replay (the best match, the present offset added);
  best pass     the best of one replay per earlier pass, chosen in hindsight
                (a lower bound for any predictor that replays one earlier pass);
  mean of passes  the replays of every earlier pass averaged;
  const. accel. the true present position, velocity and acceleration;
  truth 0.5 s + CV  the truth 0.5 s ahead, then constant velocity: the
                prediction of pilot.ambush.prediction=truth truth_horizon_s=0.5,
                with which the ambush law catches 11 of forward_6's 96 tuning
                starts (with truth_horizon_s=0.75: 95 of 96).
The statistics are median / 90th percentile in metres, over the same instants.
A second table gives each recording's horizontal speed and acceleration on the
same grid, and the share of the time its acceleration exceeds the ambush law's
horizontal planning limit (pilot.ambush.accel_h_mps2, 11 m/s^2).
Run with Debian's /usr/bin/python3 (numpy):
  scripts/probe_predictability.py data/trajectories/uzh_fpv_indoor_forward_3.csv ...
"""
import sys

import numpy as np

HORIZONS = (0.5, 0.75, 1.0)
DT = 0.02
MATCH_M, MATCH_MPS, MIN_AGE_S = 4.0, 4.0, 3.0


def catmull_rom(t, p, grid):
    """C1 interpolation of samples p(t) (uniform or not) at the grid times."""
    m = np.gradient(p, t, axis=0)  # tangents by central differences
    i = np.clip(np.searchsorted(t, grid, side="right") - 1, 0, len(t) - 2)
    h = (t[i + 1] - t[i])[:, None]
    s = ((grid - t[i]) / h[:, 0])[:, None]
    h00, h10, h01, h11 = 2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s, -2 * s**3 + 3 * s**2, s**3 - s**2
    return h00 * p[i] + h10 * h * m[i] + h01 * p[i + 1] + h11 * h * m[i + 1]


def load(path):
    d = np.genfromtxt(path, delimiter=",", names=True)
    t = d["timestamp"] - d["timestamp"][0]
    p = np.c_[d["tx"], d["ty"], d["tz"]]
    grid = np.arange(0.0, t[-1], DT)
    P = catmull_rom(t, p, grid)
    V = np.gradient(P, grid, axis=0)
    A = np.gradient(V, grid, axis=0)
    return grid, P, V, A


def passes(t, P, V, i, match_m=MATCH_M, match_mps=MATCH_MPS, min_age_s=MIN_AGE_S, limit=None):
    """The past states matching state i as TrackMemory matches them (within both
    radii, at least min_age_s old, cost |dp|²/r² + |dv|²/w² + 0.1 age/min_age_s):
    one per earlier pass (at least min_age_s apart), best first, at most `limit`;
    an index list (scripts/probe_lap_prediction.py takes the first)."""
    old = np.arange(0, np.searchsorted(t, t[i] - min_age_s, side="right"))
    if len(old) == 0:
        return []
    dp = np.sum((P[old] - P[i]) ** 2, 1) / match_m**2
    dv = np.sum((V[old] - V[i]) ** 2, 1) / match_mps**2
    cost = np.where((dp <= 1) & (dv <= 1), dp + dv + 0.1 * (t[i] - t[old]) / min_age_s, np.inf)
    out = []
    for j in old[np.argsort(cost, kind="stable")]:
        if not np.isfinite(cost[j]) or (limit is not None and len(out) >= limit):
            break
        if all(abs(t[j] - t[k]) >= min_age_s for k in out):
            out.append(j)
    return out


def probe(path):
    t, P, V, A = load(path)
    err = {}
    step = int(round(0.1 / DT))
    for i in range(0, len(t), step):
        ks = {h: int(round(h / DT)) for h in HORIZONS}
        if i + max(ks.values()) >= len(t):
            break
        js = passes(t, P, V, i)
        if not js:
            continue
        for h, k in ks.items():
            truth = P[i + k, :2]
            replay = [P[min(j + k, i), :2] + P[i, :2] - P[j, :2] for j in js]
            ca = P[i, :2] + V[i, :2] * h + 0.5 * A[i, :2] * h * h
            k5 = int(round(0.5 / DT))
            tcv = P[i + min(k, k5), :2] + V[i + min(k, k5), :2] * max(0.0, h - 0.5)
            for name, pred in (("last lap", replay[0]), ("mean of passes", np.mean(replay, 0)),
                               ("const. accel.", ca), ("truth 0.5 s + CV", tcv)):
                err.setdefault((name, h), []).append(np.linalg.norm(pred - truth))
            err.setdefault(("best pass", h), []).append(min(np.linalg.norm(r - truth) for r in replay))
    return err


ACCEL_LIMIT = 11.0  # pilot.ambush.accel_h_mps2's default


def motion(path):
    t, P, V, A = load(path)
    s, a = np.linalg.norm(V[:, :2], axis=1), np.linalg.norm(A[:, :2], axis=1)
    return s, a


NAMES = ("last lap", "best pass", "mean of passes", "const. accel.", "truth 0.5 s + CV")


def main(paths):
    if not paths:
        sys.exit("usage: probe_predictability.py RECORDING.csv ...")
    print("| recording | h [s] | " + " | ".join(NAMES) + " | instants |")
    print("|---|---|" + "---|" * len(NAMES) + "---|")
    for path in paths:
        err = probe(path)
        name = path.rsplit("/", 1)[-1].removesuffix(".csv").removeprefix("uzh_fpv_indoor_")
        for h in HORIZONS:
            if (NAMES[0], h) not in err:
                continue
            cells = [f"{np.median(err[(n, h)]):.2f} / {np.percentile(err[(n, h)], 90):.2f}" for n in NAMES]
            print(f"| {name} | {h:.2f} | " + " | ".join(cells) + f" | {len(err[(NAMES[0], h)])} |")
    print()
    print("| recording | speed median / p90 [m/s] | acceleration median / p90 / max [m/s²] "
          f"| time above {ACCEL_LIMIT:g} m/s² |")
    print("|---|---|---|---|")
    for path in paths:
        s, a = motion(path)
        name = path.rsplit("/", 1)[-1].removesuffix(".csv").removeprefix("uzh_fpv_indoor_")
        print(f"| {name} | {np.median(s):.1f} / {np.percentile(s, 90):.1f} | {np.median(a):.1f} / "
              f"{np.percentile(a, 90):.1f} / {a.max():.1f} | {100 * np.mean(a > ACCEL_LIMIT):.0f} % |")


if __name__ == "__main__":
    main(sys.argv[1:])
