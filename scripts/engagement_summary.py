#!/usr/bin/python3
"""The engagement campaign's results against issue 24's goals, per cell.

Usage: /usr/bin/python3 scripts/engagement_summary.py DIR   (a campaign folder whose
results.csv has the engagement columns: docs/CAMPAIGNS.md "Engagement columns")

Per cell (flights that ended in error are left out of n): landed k/n with the 95 %
Wilson interval; feasible flights (the feasibility bound) and landed of feasible;
the outcome counts (the bound is unknown for an evader, which reacts to the carrier); net entries and how many of them were retained (the flight
did not end `bounced`); of the flights caught (held in the net): altitude loss
<= 1.5 m and peak tilt <= 35 deg after the entry; of the landed: touchdown speed
<= 1 m/s and its largest value; the flights `released` (caught, too heavy, let go,
the carrier landed alone: no success, counted apart) with the carrier's touchdown; with the cue: the designated track the target at
the camera's hand-over (cue_target_at_handover) and the mean designated-target
fraction; the median time from the cue to the capture and to touchdown. Markdown
on stdout. Only the Python standard library is used.
"""
import csv
import math
import os
import statistics
import sys
from collections import Counter, OrderedDict


def wilson(k, n, z=1.959964):
    if n == 0:
        return (float("nan"), float("nan"))
    p = k / n
    d = 1 + z * z / n
    c = p + z * z / (2 * n)
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return ((c - h) / d, (c + h) / d)


def num(x):
    try:
        v = float(x)
    except (TypeError, ValueError):
        return float("nan")
    return v


def frac(k, n):
    if n == 0:
        return "–"
    lo, hi = wilson(k, n)
    return f"{k}/{n} ({100 * k / n:.0f} %, {100 * lo:.0f}–{100 * hi:.0f})"


def median(xs):
    xs = [x for x in xs if not math.isnan(x)]
    return f"{statistics.median(xs):.1f}" if xs else "–"


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    path = argv[1]
    if os.path.isdir(path):
        path = os.path.join(path, "results.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or "engagement_phase" not in rows[0]:
        print(f"{path}: no engagement columns (not a campaign from the pad)", file=sys.stderr)
        return 1
    cells = OrderedDict()
    for r in rows:
        if r["outcome"] == "error":
            continue
        cells.setdefault(r["cell"], []).append(r)
    print("| cell | landed (95 % Wilson) | feasible | landed of feasible | outcomes | net entries retained |"
          " alt. loss ≤ 1.5 m of caught | peak tilt ≤ 35° of caught | touchdown ≤ 1 m/s of landed (max) |"
          " released (carrier landed ≤ 1 m/s) |"
          " target designated at hand-over | cue → capture, → touchdown median s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name, rs in cells.items():
        n = len(rs)
        landed = sum(r["outcome"] == "landed" for r in rs)
        feas = [r for r in rs if r.get("feasible") == "1"]
        known = sum(r.get("feasible") in ("0", "1") for r in rs)
        feas_landed = sum(r["outcome"] == "landed" for r in feas)
        oc = Counter(r["outcome"] for r in rs)
        entries = [r for r in rs if not math.isnan(num(r["net_entry_time_s"]))]
        retained = sum(r["outcome"] != "bounced" for r in entries)
        caught = [r for r in rs if not math.isnan(num(r["capture_s"]))]
        alt = sum(num(r["capture_altitude_loss_m"]) <= 1.5 for r in caught)
        tilt = sum(num(r["capture_peak_tilt_deg"]) <= 35.0 for r in caught)
        lr = [r for r in rs if r["outcome"] == "landed"]
        td = [num(r["touchdown_speed_mps"]) for r in lr]
        tdok = sum(x <= 1.0 for x in td)
        rel = [r for r in rs if r["outcome"] == "released"]
        relok = sum(num(r["touchdown_speed_mps"]) <= 1.0 for r in rel)
        rels = f"{len(rel)}/{n} ({relok} ≤ 1 m/s)" if rel else f"0/{n}"
        cue = [r for r in rs if r["cue_target_at_handover"] in ("0", "1")]
        right = sum(r["cue_target_at_handover"] == "1" for r in cue)
        fr = [num(r["cue_designated_target_fraction"]) for r in rs]
        fr = [x for x in fr if not math.isnan(x)]
        frs = f"; fraction {statistics.mean(fr):.3f}" if fr else ""
        fs = f"{len(feas)}/{known}" if known else "unknown"
        outs = ", ".join(f"{k} {v}" for k, v in oc.most_common())
        print(f"| {name} | {frac(landed, n)} | {fs} | {frac(feas_landed, len(feas))} | {outs} |"
              f" {frac(retained, len(entries))} | {frac(alt, len(caught))} | {frac(tilt, len(caught))} |"
              f" {frac(tdok, len(lr))}{f' ({max(td):.2f})' if td else ''} | {rels} | {frac(right, len(cue))}{frs} |"
              f" {median([num(r['cue_to_capture_s']) for r in rs])}, "
              f"{median([num(r['touchdown_s']) - num(r['cue_first_designation_s']) for r in lr])} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
