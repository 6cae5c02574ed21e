#!/usr/bin/env python3
"""Compares the results.csv rows of two campaign folders (or two results.csv files).

Usage: compare_results.py REFERENCE NEW

Rows are matched on (cell, index). Every column present in both files is compared
as text, exactly, except wall-clock columns (wall_time_s) and the renamed columns
listed in RENAMED (old name -> new name), which are compared under their new name.
A reference written before the pilots' own mode columns (time_follow_s ...
time_recover_distance_s, which held mode index 0..4 of whichever pilot flew) is
compared with NEW's time_in_mode_s.<mode> columns through the modes of the row's
pilot (see legacy_mode_diffs). Columns only one file has are listed, not
compared. Exit 0 when every row of the reference is in NEW with the same values,
1 otherwise (with the first differences). Only the Python standard library is used.
"""
import csv
import os
import sys

WALL_CLOCK = {"wall_time_s"}
# Columns renamed since the reference was written: compared under the new name.
RENAMED = {"position_rms_error_m": "tracking_rms_vs_active_plan_m"}


# The five mode columns of results written before the pilots' own.
LEGACY_MODE_COLUMNS = ["time_follow_s", "time_catch_s", "time_recover_s", "time_prevent_ground_crash_s",
                       "time_recover_distance_s"]
MODE_PREFIX = "time_in_mode_s."
# The pilots that had modes then, each as its modes in index order (the legacy
# column i held mode i): the thesis's rmp pilot and the interceptor. Every other
# pilot (pn, pursuit) had none and filed 0 in all five.
LEGACY_PILOT_MODES = [
    ["follow", "catch", "recover", "prevent_ground_crash", "recover_distance"],
    ["no_target", "approach", "final"],
]


def legacy_mode_diffs(key, ref_row, new_row):
    """Differences between a reference row's legacy mode columns and NEW's
    time_in_mode_s.<mode> columns. The row's pilot is recognised by the mode
    columns its NEW row fills (its own modes: a number; other pilots': nan)."""
    filled = {c[len(MODE_PREFIX):] for c, v in new_row.items() if c.startswith(MODE_PREFIX) and v not in ("", "nan")}
    legacy = [ref_row[c] for c in LEGACY_MODE_COLUMNS]
    if not filled and all(v == "nan" for v in legacy):
        return []  # an error row: nothing measured
    order = next((m for m in LEGACY_PILOT_MODES if set(m) == filled), [])
    out = []
    for i, c in enumerate(LEGACY_MODE_COLUMNS):
        want = new_row[MODE_PREFIX + order[i]] if i < len(order) else "0"
        if legacy[i] != want:
            target = MODE_PREFIX + order[i] if i < len(order) else "0 (no such mode)"
            out.append(f"{key[0]}#{key[1]} {c} -> {target}: {legacy[i]} -> {want}")
    return out


def load(path):
    if os.path.isdir(path):
        path = os.path.join(path, "results.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    keyed = {}
    for r in rows:
        for old, new in RENAMED.items():
            if old in r:
                r[new] = r.pop(old)
        keyed[(r["cell"], r["index"])] = r
    return path, keyed


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    ref_path, ref = load(argv[1])
    new_path, new = load(argv[2])
    if not ref:
        print(f"{ref_path}: no rows", file=sys.stderr)
        return 1
    ref_cols = set(next(iter(ref.values())).keys())
    new_cols = set(next(iter(new.values())).keys()) if new else set()
    common = sorted((ref_cols & new_cols) - WALL_CLOCK)
    legacy = set(LEGACY_MODE_COLUMNS) <= ref_cols and not set(LEGACY_MODE_COLUMNS) & new_cols
    diffs = []
    missing = [k for k in ref if k not in new]
    for k, r in ref.items():
        n = new.get(k)
        if n is None:
            continue
        for c in common:
            if r[c] != n[c]:
                diffs.append(f"{k[0]}#{k[1]} {c}: {r[c]} -> {n[c]}")
        if legacy:
            diffs += legacy_mode_diffs(k, r, n)
    extra = [k for k in new if k not in ref]
    print(f"{new_path} vs {ref_path}: {len(ref)} reference rows, {len(common)} columns compared"
          f" ({len(ref) - len(missing)} matched), {len(diffs)} differing values, {len(missing)} missing,"
          f" {len(extra)} extra rows")
    if legacy:
        print("  legacy mode columns (" + ", ".join(LEGACY_MODE_COLUMNS) + ") compared with " + MODE_PREFIX +
              "<mode> through each row's pilot")
    if ref_cols - new_cols - (set(LEGACY_MODE_COLUMNS) if legacy else set()):
        print("  only in reference: " + ", ".join(sorted(ref_cols - new_cols - (set(LEGACY_MODE_COLUMNS) if legacy else set()))))
    only_new = {c for c in new_cols - ref_cols if not (legacy and c.startswith(MODE_PREFIX))}
    if only_new:
        print("  only in new: " + ", ".join(sorted(only_new)))
    for d in diffs[:20]:
        print("  " + d)
    for k in missing[:10]:
        print(f"  missing: {k[0]}#{k[1]}")
    return 0 if not diffs and not missing and not extra else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
