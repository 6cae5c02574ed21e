"""rmpcatch.Flight: step-wise control and read access, the same flight as run()."""

import numpy as np
import pytest

import rmpcatch
from conftest import ANALYTIC, WALL_FIELDS, scenario

OUTCOMES = {"followed", "caught", "lost", "crashed", "timeout", "diverged", "escaped"}


def test_step_advances_one_physics_tick_and_exposes_the_state():
    f = rmpcatch.Flight(scenario("catch_linear_2ms"), seed=3, overrides=ANALYTIC)
    assert f.time_s == 0.0 and not f.ended and f.outcome == "running"
    f.reset(3)
    c = f.carrier
    assert c.position.shape == (3,) and c.velocity.shape == (3,) and c.angular_velocity.shape == (3,)
    np.testing.assert_allclose(c.position, [0, 0, 10], atol=1e-9)  # carrier.start
    np.testing.assert_allclose(np.linalg.norm(c.attitude), 1.0, atol=1e-12)
    assert f.target_position.shape == (3,)
    assert f.estimate is None  # no detection yet
    dt = f.timestep_s
    for k in range(1, 11):
        assert f.step() is True
        assert f.time_s == pytest.approx(k * dt, abs=1e-12)
    # After a second: camera frames arrived, the estimator tracks the target.
    while f.time_s < 1.0:
        assert f.step()
    d = f.detection
    assert d.valid and d.distance > 0 and 0.0 < d.t_s <= f.time_s
    e = f.estimate
    assert e.status == "tracking" and e.valid
    assert e.position.shape == (3,) and e.velocity.shape == (3,) and e.covariance.shape == (9, 9)
    assert np.linalg.norm(e.position - f.target_position) < 1.0
    assert isinstance(f.mode, str) and f.mode
    assert f.pilot_kind == "rmp"


def test_run_ends_the_flight_and_step_then_returns_false():
    f = rmpcatch.Flight(scenario("hover"), overrides={"scenario.duration_s": 1.0})
    f.run()
    assert f.ended and f.outcome == "followed"
    assert f.sim_time_s == pytest.approx(1.0)
    assert f.step() is False


def test_stepping_is_the_same_flight_as_run():
    overrides = dict(ANALYTIC)
    summary = rmpcatch.run(scenario("catch_linear_2ms"), seed=4, overrides=overrides)
    f = rmpcatch.Flight(scenario("catch_linear_2ms"), seed=4, overrides=overrides)
    f.reset()
    n = 0
    while f.step():
        n += 1
    stepped = f.summary()
    assert f.outcome == summary["outcome"] in OUTCOMES
    for k in summary:
        if k not in WALL_FIELDS and k != "log":
            assert stepped[k] == summary[k], k


def test_reset_with_a_seed_repeats_the_flight_exactly():
    f = rmpcatch.Flight(scenario("catch_random_2ms"), overrides={**ANALYTIC, "scenario.duration_s": 5.0})
    runs = []
    for seed in (8, 9, 8):
        f.reset(seed)
        f.run()
        runs.append((f.seed, f.outcome, f.sim_time_s, f.carrier.position.copy(), f.target_position.copy()))
    assert runs[0][0] == 8 and runs[1][0] == 9
    assert runs[0][1:3] == runs[2][1:3]
    np.testing.assert_array_equal(runs[0][3], runs[2][3])
    np.testing.assert_array_equal(runs[0][4], runs[2][4])
    assert not np.array_equal(runs[0][4], runs[1][4])  # another seed, another target path
