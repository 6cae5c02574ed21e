"""Pilots written in Python, flown by the C++ loop at the pilot rate."""

import subprocess
import sys

import numpy as np
import pytest

import rmpcatch
from conftest import ANALYTIC, example_path, import_example, scenario


class Recorder:
    """Records every call; returns what `answer(t, carrier)` says."""

    def __init__(self, answer=lambda t, c: None, uses_camera=False):
        self.answer, self.uses_camera = answer, uses_camera
        self.calls, self.setups = [], []

    def reset(self, setup):
        self.setups.append(setup)

    def plan(self, t, carrier, detection, estimate):
        self.calls.append((t, carrier.position.copy(), detection, estimate))
        return self.answer(t, carrier)


def test_plan_is_called_at_the_pilot_rate_with_the_carrier_state():
    p = Recorder()
    f = rmpcatch.Flight(scenario("hover"), overrides={"scenario.duration_s": 2.0}, pilot=p)
    f.run()
    assert f.outcome == "followed" and f.pilot_kind == "python" and f.summary()["pilot"] == "python"
    times = [c[0] for c in p.calls]
    assert len(times) == 20  # sim.planner_rate_hz = 10 over 2 s
    np.testing.assert_allclose(times, np.arange(20) * 0.1, atol=1e-12)
    assert all(c[2] is None and c[3] is None for c in p.calls)  # no camera: no detection, no estimate
    np.testing.assert_allclose(p.calls[0][1], [0, 0, 10], atol=1e-9)
    (setup,) = p.setups
    assert setup["envelope"]["up_max_mps2"] > 0 and setup["camera"]["width_px"] > 0
    np.testing.assert_allclose(setup["start"].position, [0, 0, 10], atol=1e-9)


def test_an_acceleration_set_point_is_flown_from_the_current_state():
    up = Recorder(lambda t, c: [0.0, 0.0, 1.0] if t < 1.0 else [0.0, 0.0, -1.0] if t < 2.0 else None)
    f = rmpcatch.Flight(scenario("hover"), overrides={"scenario.duration_s": 2.0}, pilot=up)
    f.reset()
    while f.time_s < 1.0:
        f.step()
    # 1 s at +1 m/s²: about 0.5 m up at about 1 m/s (the controller lags a little).
    assert 0.3 < f.carrier.position[2] - 10.0 < 0.6
    assert 0.7 < f.carrier.velocity[2] < 1.1
    f.run()
    assert abs(f.carrier.velocity[2]) < 0.3  # and braked again


def test_a_trajectory_is_flown_as_given():
    def to_12m(t, c):
        ts = t + np.arange(201) * 0.01
        z = 10.0 + 2.0 * np.clip(ts / 3.0, 0, 1) ** 2 * (3 - 2 * np.clip(ts / 3.0, 0, 1))  # smoothstep 10 → 12 m
        pos = np.column_stack([np.zeros_like(ts), np.zeros_like(ts), z])
        vel = np.gradient(pos, 0.01, axis=0)
        return {"t": ts, "pos": pos, "vel": vel}

    f = rmpcatch.Flight(scenario("hover"), overrides={"scenario.duration_s": 6.0}, pilot=Recorder(to_12m))
    f.run()
    np.testing.assert_allclose(f.carrier.position, [0, 0, 12], atol=0.1)


@pytest.mark.parametrize("answer,error,match", [
    (lambda t, c: "up", TypeError, "must return None, an acceleration"),
    (lambda t, c: [1.0, 2.0], TypeError, "must return None, an acceleration"),
    (lambda t, c: [0.0, float("nan"), 0.0], ValueError, "not finite"),
    (lambda t, c: {"t": [0.0, 0.1, 0.3], "pos": np.zeros((3, 3)), "vel": np.zeros((3, 3))}, ValueError, "evenly spaced"),
    (lambda t, c: {"t": [0.0, 0.1], "pos": np.zeros((3, 3)), "vel": np.zeros((2, 3))}, ValueError, "shape"),
    (lambda t, c: 1 / 0, ZeroDivisionError, "division"),
])
def test_a_bad_plan_raises_from_run(answer, error, match):
    f = rmpcatch.Flight(scenario("hover"), overrides={"scenario.duration_s": 1.0}, pilot=Recorder(answer))
    with pytest.raises(error, match=match):
        f.run()


def test_an_object_without_plan_is_refused():
    with pytest.raises(TypeError, match="plan"):
        rmpcatch.Flight(scenario("hover"), pilot=object())


def test_camera_pilot_gets_detections_and_the_estimate():
    p = Recorder(uses_camera=True)
    f = rmpcatch.Flight(scenario("catch_stationary"), seed=2, overrides={**ANALYTIC, "scenario.duration_s": 2.0}, pilot=p)
    f.run()
    dets = [c[2] for c in p.calls if c[2] is not None]
    ests = [c[3] for c in p.calls if c[3] is not None]
    assert dets and all(d.valid for d in dets)
    assert ests and ests[-1].status == "tracking"
    np.testing.assert_allclose(ests[-1].position, f.target_position, atol=1.0)


def test_python_pn_example_catches_a_linear_2mps_target():
    pn = import_example("pn_pilot.py")
    for seed in (1000, 1001, 1002):
        f = pn.fly(seed)
        s = f.summary()
        assert f.outcome == "caught", f"seed {seed}: {f.outcome} after {f.sim_time_s:.2f} s"
        assert s["pilot"] == "python" and s["replans"] > 0


def test_pn_example_runs_as_a_script():
    r = subprocess.run([sys.executable, example_path("pn_pilot.py"), "--seed", "1003"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert "seed 1003: caught" in r.stdout, r.stdout


def test_run_with_a_python_pilot_writes_the_cli_flight_folder(tmp_path, rmpcatch_exe):
    """run(pilot=..., out=...) writes what `rmpcatch run --out` writes (summary.json
    and log.csv, the same columns), the flight Flight(pilot=...) flies, bit for bit."""
    import csv
    import json
    import os
    from conftest import WALL_FIELDS, run_cli
    pn = import_example("pn_pilot.py")
    path, seed = scenario("catch_linear_2ms"), 1000
    r = rmpcatch.run(path, seed=seed, overrides=ANALYTIC, out=tmp_path / "py", pilot=pn.PnPilot())
    run_cli(rmpcatch_exe, "run", path, "--seed", str(seed), "--set", "detector.kind=analytic", "--set",
            "pilot.kind=pn", "--out", str(tmp_path / "cli"), "-q")
    assert sorted(os.listdir(tmp_path / "py")) == sorted(os.listdir(tmp_path / "cli")) == ["log.csv", "replay.csv", "summary.json"]
    with open(tmp_path / "py" / "summary.json") as f:
        written = json.load(f)
    with open(tmp_path / "cli" / "summary.json") as f:
        cli = json.load(f)
    assert set(written) == set(cli)  # the same document, other values
    assert written["pilot"] == r["pilot"] == "python" and written["outcome"] == r["outcome"] == "caught"
    with open(tmp_path / "py" / "log.csv", newline="") as f:
        rows = list(csv.reader(f))
    with open(tmp_path / "cli" / "log.csv", newline="") as f:
        assert rows[0] == next(csv.reader(f))  # the same columns
    assert list(r["log"]) == rows[0]
    np.testing.assert_array_equal(r["log"]["z_m"], [float(x[rows[0].index("z_m")]) for x in rows[1:]])
    # The flight is Flight(pilot=...)'s, and a second run gives the same files byte for byte.
    f = rmpcatch.Flight(path, seed=seed, overrides=ANALYTIC, pilot=pn.PnPilot())
    f.run()
    stepped = f.summary()
    for k in written:
        if k not in WALL_FIELDS and k not in ("mean_replan_us", "max_replan_us"):
            assert written[k] == stepped[k], k
    rmpcatch.run(path, seed=seed, overrides=ANALYTIC, out=tmp_path / "again", pilot=pn.PnPilot())
    assert (tmp_path / "again" / "log.csv").read_bytes() == (tmp_path / "py" / "log.csv").read_bytes()
    with pytest.raises(RuntimeError, match="already holds a flight"):
        rmpcatch.run(path, seed=seed, overrides=ANALYTIC, out=tmp_path / "py", pilot=pn.PnPilot())


def test_run_with_a_failing_python_pilot_writes_nothing(tmp_path):
    import os

    class Boom:
        def plan(self, t, carrier, detection, estimate):
            if t > 0.5:
                raise KeyError("boom")
            return None

    with pytest.raises(KeyError, match="boom"):
        rmpcatch.run(scenario("hover"), seed=1, out=tmp_path / "f", pilot=Boom())
    assert sorted(os.listdir(tmp_path)) == []  # no folder, no staging folder left beside it
    with pytest.raises(TypeError, match="plan"):
        rmpcatch.run(scenario("hover"), seed=1, pilot=object())
