"""examples/python/random_rollout.py and compare_campaigns.py run as scripts (small sizes)."""

import os
import re
import subprocess
import sys

import numpy as np
import pytest

from conftest import SOURCE_DIR, example_path, import_example


def test_random_rollout_prints_reproducible_episode_returns():
    cmd = [sys.executable, example_path("random_rollout.py"), "--episodes", "2", "--steps", "40", "--seed", "3"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert len(lines) == 2 and all(re.match(r"episode \d \(seed \d+\): return -?\d+\.\d+ after \d+ steps, outcome \w+", l)
                                   for l in lines), r.stdout
    mod = import_example("random_rollout.py")
    again = mod.rollout(episodes=2, steps=40, seed=3)
    assert [f"{ret:.3f}" for ret, *_ in again] == [re.search(r"return (\S+)", l).group(1) for l in lines]
    assert again[0][3] == 3 and again[1][3] == 4


def test_random_rollout_with_body_rate_actions():
    cmd = [sys.executable, example_path("random_rollout.py"), "--episodes", "1", "--steps", "30", "--action", "body_rate"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert re.match(r"episode 0 \(seed 1\): return -?\d+\.\d+ after \d+ steps, outcome \w+", r.stdout), r.stdout


def test_compare_campaigns_runs_as_a_script(tmp_path):
    a, b = (os.path.join(SOURCE_DIR, "docs", "results", d) for d in ("thesis_follow", "ours_follow"))
    out = tmp_path / "fig.png"
    r = subprocess.run([sys.executable, example_path("compare_campaigns.py"), a, b, "--out", str(out)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert f"wrote {out}" in r.stdout and out.stat().st_size > 1000
    assert re.search(r"^\S+ +\d+/\d+ \[0\.\d\d, [01]\.\d\d\]", r.stdout, re.M), r.stdout


def test_vec_transitions_stores_the_final_observation_and_sums_the_terms():
    mod = import_example("vec_transitions.py")
    transitions, episodes = mod.collect(envs=2, steps=300, seed=2, threads=2)
    assert len(transitions) == 300 and len(episodes) >= 2
    for seed, outcome, ret, terms in episodes:
        assert outcome in ("caught", "lost", "timeout", "crashed", "collision")
        assert sum(terms.values()) == pytest.approx(ret, abs=1e-6)  # the terms add up to the episode's return
    # A transition stores the next step's observation, or, where the episode ended, its final one.
    ended = 0
    for k, (obs, a, r, next_obs, term, trunc) in enumerate(transitions[:-1]):
        following = transitions[k + 1][0]
        assert np.all(np.abs(a) <= 1.0)
        for i in range(2):
            if term[i] or trunc[i]:
                ended += 1
                assert not np.array_equal(next_obs[i], following[i])
                assert following[i][20] == 0.0  # the new episode's first observation
            else:
                assert np.array_equal(next_obs[i], following[i])
    assert ended >= 2
    r = subprocess.run([sys.executable, example_path("vec_transitions.py"), "--envs", "2", "--steps", "120"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert re.match(r"240 transitions, \d+ finished episodes", r.stdout), r.stdout


def test_ambush_pilot_catches_a_recorded_start_with_the_oracle():
    # One start of the recorded tuning set (forward_3 from 10 s, 6 m below, yaw 0,
    # its tuning seed) that the ambush law catches with the truth in place of the
    # estimate (docs/PLANNER.md "The probe's law in the flight"): it loiters,
    # strikes and meets the target in the net's ring.
    import rmpcatch
    mod = import_example("ambush_pilot.py")
    pilot = mod.AmbushPilot()
    over = {"scenario.duration_s": 60.0, "detector.kind": "analytic", "planner.switches.catching_enabled": True,
            "world.profile": "field", "target.path": "recorded", "target.start": "relative",
            "target.pixel_error_px": 200.0, "target.recorded.attitude_frame": "rdf",
            "target.recorded.file": os.path.join(SOURCE_DIR, "data", "trajectories", "uzh_fpv_indoor_forward_3.csv"),
            "target.speed_mps": 5.6, "target.recorded.time_offset_s": 10.0, "target.recorded.yaw_deg": 0.0,
            "target.distance_min_m": 6.0, "target.distance_max_m": 6.0, "pilot.kind": "interceptor",
            "sim.planner_rate_hz": 50.0, "camera.gimbal.enabled": True, "camera.gimbal.max_angle_deg": 90.0,
            "estimator.oracle": True}
    f = rmpcatch.Flight(os.path.join(SOURCE_DIR, "config", "scenarios", "catch_stationary.yaml"),
                        seed=11163393174627276174, overrides=over, pilot=pilot)
    f.run()
    assert pilot.strikes >= 1 and pilot.calls > 100
    assert f.outcome == "caught", f.outcome
