"""scripts/probe_causal_intercept.py: its guidance law, airframe limits and capture rule against hand-derived cases."""
import importlib.util
import os

import numpy as np

from conftest import SOURCE_DIR

spec = importlib.util.spec_from_file_location(
    "probe_causal_intercept", os.path.join(SOURCE_DIR, "scripts", "probe_causal_intercept.py"))
probe = importlib.util.module_from_spec(spec)
spec.loader.exec_module(probe)


def test_cubic_reaches_the_end_state():
    # Integrate the linear acceleration between the two end values: the path
    # must land on the asked position and velocity (independent of the formula).
    rng = np.random.default_rng(3)
    for _ in range(20):
        p0, v0, pf, vf = (rng.normal(0, 3, 3) for _ in range(4))
        T = rng.uniform(0.3, 3.0)
        a0, aT = probe.cubic_end_accels(p0, v0, pf[None, :], vf[None, :], [T])
        n = 20000
        dt = T / n
        p, v = p0.copy(), v0.copy()
        for k in range(n):
            a = a0[0] + (aT[0] - a0[0]) * (k + 0.5) / n
            p += v * dt + 0.5 * a * dt * dt
            v += a * dt
        assert np.allclose(p, pf, atol=1e-6) and np.allclose(v, vf, atol=1e-6)


def test_rest_to_rest_cubic_needs_six_halves_of_bang_bang():
    # From rest to rest over d in T: the cubic's end accelerations are +-6 d/T^2
    # (bang-bang would need 4 d/T^2).
    a0, aT = probe.cubic_end_accels(np.zeros(3), np.zeros(3), np.array([[2.0, 0, 0]]), np.zeros((1, 3)), [1.0])
    assert np.allclose(a0[0], [12.0, 0, 0]) and np.allclose(aT[0], [-12.0, 0, 0])


def test_thrust_clip_keeps_tilt_and_magnitude():
    a = probe.defaults()
    tmax = probe.THRUST_PER_MASS * a["thrust_frac"]
    tilt = np.radians(a["tilt_deg"])
    rng = np.random.default_rng(5)
    for _ in range(500):
        f = probe.clip_thrust(rng.normal(0, 20, 3), a) + np.array([0, 0, probe.G])
        assert np.linalg.norm(f) <= tmax + 1e-9
        assert f[2] >= 0
        assert np.hypot(f[0], f[1]) <= f[2] * np.tan(tilt) + 1e-9
    # Within the envelope nothing changes.
    assert np.allclose(probe.clip_thrust(np.array([1.0, -1.0, 0.5]), a), [1.0, -1.0, 0.5])


def test_catches_a_hovering_target_overhead_and_loses_one_out_of_view():
    a = probe.defaults()
    n = 1000
    Q = np.tile([0.1, 0.0, 3.0], (n, 1))
    V = np.zeros((n, 3))
    assert probe.fly(Q, V, a) == "caught"
    # A target 8 m off sideways and 1 m up, flying away at 12 m/s: with the view
    # rule it is lost, without it it escapes (never reachable by the probe's limits).
    Q = np.array([[8.0 + 12.0 * k * probe.DT, 0.0, 1.0] for k in range(300)])
    V = np.tile([12.0, 0, 0], (300, 1))
    assert probe.fly(Q, V, dict(a, view=1)) == "lost"
    assert probe.fly(Q, V, a) == "escaped"


def test_cv_filter_tracks_a_constant_velocity_and_averages_noise():
    # A target at 3 m/s along x, measured with 0.3 m noise at 50 Hz: after 5 s
    # the filter's velocity is within 0.3 m/s and its position error well under
    # the measurement noise (hand check of the filter's steady state).
    rng = np.random.default_rng(7)
    kf = probe.CvFilter(np.zeros(3), 30.0, 0.3, 0.02)
    errs = []
    for k in range(1, 251):
        truth = np.array([3.0 * 0.02 * k, 0.0, 0.0])
        p, v = kf.update(truth + rng.normal(0, 0.3, 3))
        if k > 150:
            errs.append(np.linalg.norm(p - truth))
    assert abs(v[0] - 3.0) < 0.3 and abs(v[1]) < 0.3
    assert np.sqrt(np.mean(np.square(errs))) < 0.3


def test_ca_filter_locks_onto_a_constant_acceleration_and_predicts_without_a_measurement():
    # Noise-free positions of p = p0 + v0 t + a t^2 / 2 every 20 ms: the
    # constant-acceleration filter converges to the true (p, v, a) (its model is
    # exact), and a step without a measurement is the kinematic prediction.
    dt, a = 0.02, np.array([3.0, -2.0, 1.0])
    p0, v0 = np.array([1.0, 2.0, 3.0]), np.array([0.5, 0.0, -1.0])
    f = probe.CaFilter(p0, 100.0, 1e-3, dt)
    for k in range(1, 400):
        t = k * dt
        p, v, acc = f.update(p0 + v0 * t + 0.5 * a * t * t)
    assert np.allclose(acc, a, atol=1e-3) and np.allclose(v, v0 + a * t, atol=1e-3)
    p1, v1, a1 = f.update(None)
    t += dt
    assert np.allclose(p1, p0 + v0 * t + 0.5 * a * t * t, atol=1e-3) and np.allclose(a1, a, atol=1e-3)


def test_coasting_out_of_view_loses_the_track_a_real_camera_loses():
    # A target 2 m above and drifting sideways at 2 m/s leaves the camera's
    # 0.67 half field after ~1 s: with the view rule it is lost 1 s later;
    # with lost_s = 100 the rule waits, and the carrier flies on what it
    # predicts from its last look.
    a = probe.defaults()
    a.update(view=1, coast=1, horizon=0.3, horizon_free=0.3)  # strikes only 0.3 s ahead: none fits
    n = 400
    t = np.arange(n) * probe.DT
    Q = np.c_[0.3 + 2.0 * t, np.zeros(n), np.full(n, 2.0)]
    V = np.tile([2.0, 0.0, 0.0], (n, 1))
    assert probe.fly(Q, V, a) == "lost"
    a.update(lost_s=100.0)
    assert probe.fly(Q, V, a) != "lost"
