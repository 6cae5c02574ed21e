#!/usr/bin/env python3
"""Fly a campaign whose pilot is a Python class given by its import path.

examples/python/python_pilot_campaign.yaml flies ``pilot.kind: python`` with
``pilot.python: pn_pilot:PnPilot`` (this folder's PN pilot) beside the C++ PN
baseline. The module is imported from sys.path, so this folder is put on it;
each flight gets a fresh PnPilot() in a worker process forked from this one.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/campaign_python_pilot.py --out /tmp/pypilot --jobs 2
"""

import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)  # where pn_pilot.py is: the import path's module

import rmpcatch  # noqa: E402

CAMPAIGN = os.path.join(HERE, "python_pilot_campaign.yaml")


def fly(out, jobs=1, overrides=None):
    """The campaign into `out`; returns {cell: (caught, flights)}."""
    rmpcatch.campaign(CAMPAIGN, out, jobs=jobs, overrides=overrides, plots=False)
    r = rmpcatch.load_results(out)
    return {c: (int(np.sum(r["success"][r["cell"] == c])), int(np.sum(r["cell"] == c))) for c in np.unique(r["cell"])}


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="results folder (must be new or empty)")
    ap.add_argument("--jobs", type=int, default=1)
    args = ap.parse_args()
    for cell, (caught, n) in sorted(fly(args.out, args.jobs).items()):
        print(f"{cell}: {caught}/{n} caught")
