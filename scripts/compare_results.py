#!/usr/bin/env python3
"""Compares the results.csv rows of two campaign folders (or two results.csv files).

Usage: compare_results.py REFERENCE NEW

Rows are matched on (cell, index). Every column present in both files is compared
as text, exactly, except wall-clock columns (wall_time_s) and the renamed columns
listed in RENAMED (old name -> new name), which are compared under their new name.
Columns only one file has are listed, not compared. Exit 0 when every row of the
reference is in NEW with the same values, 1 otherwise (with the first differences).
Only the Python standard library is used.
"""
import csv
import os
import sys

WALL_CLOCK = {"wall_time_s"}
# Columns renamed since the reference was written: compared under the new name.
RENAMED = {"position_rms_error_m": "tracking_rms_vs_active_plan_m"}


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
    diffs = []
    missing = [k for k in ref if k not in new]
    for k, r in ref.items():
        n = new.get(k)
        if n is None:
            continue
        for c in common:
            if r[c] != n[c]:
                diffs.append(f"{k[0]}#{k[1]} {c}: {r[c]} -> {n[c]}")
    extra = [k for k in new if k not in ref]
    print(f"{new_path} vs {ref_path}: {len(ref)} reference rows, {len(common)} columns compared"
          f" ({len(ref) - len(missing)} matched), {len(diffs)} differing values, {len(missing)} missing,"
          f" {len(extra)} extra rows")
    if ref_cols - new_cols:
        print("  only in reference: " + ", ".join(sorted(ref_cols - new_cols)))
    if new_cols - ref_cols:
        print("  only in new: " + ", ".join(sorted(new_cols - ref_cols)))
    for d in diffs[:20]:
        print("  " + d)
    for k in missing[:10]:
        print(f"  missing: {k[0]}#{k[1]}")
    return 0 if not diffs and not missing and not extra else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
