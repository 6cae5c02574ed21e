#!/usr/bin/env python3
"""Writes tests/planner/data/ambush_parity.csv: the Python ambush pilot's
commands (examples/python/ambush_pilot.py, the probe's law) on a scripted
engagement, for the C++ law's parity test (tests/planner/test_ambush.cpp,
AmbushLaw.GivesThePythonPilotsCommands). The target flies a lap of radius 5 m at
7 m/s, rising and sinking 0.5 m, its estimate missing for 0.3 s once; the
carrier is a point mass flying the pilot's own commands (|a| at most 6 m/s²)
at 50 Hz. Each row holds the call's inputs and the command. Run with Debian's
/usr/bin/python3 from the repository: /usr/bin/python3 scripts/ambush_parity.py
"""
import os
import sys
from types import SimpleNamespace

import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
sys.path.insert(0, os.path.join(ROOT, "examples", "python"))
from ambush_pilot import AmbushPilot  # noqa: E402


def target(t):
    w, r = 7.0 / 5.0, 5.0
    p = np.array([r * np.cos(w * t), r * np.sin(w * t), 8.0 + 0.5 * np.sin(0.5 * w * t)])
    v = np.array([-r * w * np.sin(w * t), r * w * np.cos(w * t), 0.25 * w * np.cos(0.5 * w * t)])
    a = np.array([-r * w * w * np.cos(w * t), -r * w * w * np.sin(w * t), -0.125 * w * w * np.sin(0.5 * w * t)])
    return p, v, a


def main():
    pilot = AmbushPilot()
    pilot.reset(None)
    dt, pc, vc = 0.02, np.array([0.0, 0.0, 2.0]), np.zeros(3)
    rows = []
    for k in range(700):
        t = k * dt
        p, v, a = target(t)
        valid = not (3.0 <= t < 3.3)
        est = SimpleNamespace(valid=valid, position=list(p), velocity=list(v), acceleration=list(a))
        cmd = np.array(pilot.plan(t, SimpleNamespace(position=list(pc), velocity=list(vc)), None, est))
        rows.append([t, *pc, *vc, 1.0 if valid else 0.0, *p, *v, *a, *cmd,
                     pilot.strike_T if pilot.strike_T is not None else 0.0])
        acc = cmd if np.linalg.norm(cmd) <= 6.0 else cmd * 6.0 / np.linalg.norm(cmd)
        vc = vc + dt * acc
        pc = pc + dt * vc
    out = os.path.join(ROOT, "tests", "planner", "data", "ambush_parity.csv")
    head = "t,pcx,pcy,pcz,vcx,vcy,vcz,valid,pox,poy,poz,vox,voy,voz,aox,aoy,aoz,ax,ay,az,strike_T"
    np.savetxt(out, np.array(rows), delimiter=",", header=head, comments="", fmt="%.17g")
    print("%s: %d rows, %d strikes" % (out, len(rows), pilot.strikes))


if __name__ == "__main__":
    main()
