"""rmpcatch.env.CatchEnv and VecCatchEnv: the environment contract (docs/PYTHON.md "Environment")."""

import numpy as np
import pytest

import rmpcatch
from rmpcatch.env import CatchEnv, VecCatchEnv, OBSERVATION_NAMES, CAUGHT_BONUS, FAILURE_PENALTY, CATCH_REWARD

from conftest import ANALYTIC, scenario, single_envs_rollout

LINEAR = scenario("catch_linear_2ms")


def make(max_episode_s=None, name="catch_linear_2ms", reward="catch", **overrides):
    return CatchEnv(scenario(name), overrides={**ANALYTIC, **overrides}, max_episode_s=max_episode_s, reward=reward)


def distance_term(d, dt):
    """The catch reward's distance term of a step (docs/PYTHON.md "Reward")."""
    return -CATCH_REWARD["distance_per_s"] * min(d / CATCH_REWARD["scale_m"], 1.0) * dt


def chase(obs, gain=2.0, damping=2.5):
    """A policy on the observation: PD on the estimate relative to the carrier (zero without a track)."""
    rel, rel_v = obs[13:16], obs[16:19]
    return gain * rel + damping * rel_v if obs[19] > 0 else -2.0 * obs[3:6]


def test_spaces_come_from_the_envelope_and_the_layout():
    env = make()
    e = env.envelope
    h = e["horizontal_max_mps2"]
    np.testing.assert_array_equal(env.action_space.low, [-h, -h, -e["down_max_mps2"]])
    np.testing.assert_array_equal(env.action_space.high, [h, h, e["up_max_mps2"]])
    assert 0 < e["down_max_mps2"] < 9.81 and e["up_max_mps2"] > 0 and h > 0
    assert env.observation_space.shape == (25,) == (len(OBSERVATION_NAMES),)
    assert env.action_space.dtype == env.observation_space.dtype == np.float64
    assert OBSERVATION_NAMES[19] == "estimate_valid" and OBSERVATION_NAMES[24] == "detection_distance_m"
    assert env.dt == pytest.approx(0.02)


def test_every_observation_is_in_the_observation_space():
    env = make(max_episode_s=3.0)
    env.action_space.seed(3)
    seen_track = seen_detection = False
    for seed in (1, 2):
        obs, info = env.reset(seed=seed)
        assert env.observation_space.contains(obs)
        done = False
        while not done:
            a = chase(obs) if seed == 1 else env.action_space.sample()
            obs, r, term, trunc, info = env.step(a)
            assert obs.dtype == np.float64 and obs.shape == (25,)
            assert np.all(np.isfinite(obs)) and np.isfinite(r)
            assert env.observation_space.contains(obs), dict(zip(OBSERVATION_NAMES, obs))
            seen_track |= obs[19] == 1.0
            seen_detection |= obs[21] == 1.0
            done = term or trunc
    assert seen_track and seen_detection


def test_observation_elements_match_the_flight():
    env = make()
    obs, info = env.reset(seed=4)
    np.testing.assert_array_equal(obs[0:3], info["carrier_position"])
    np.testing.assert_allclose(obs[6:10], [1, 0, 0, 0], atol=1e-9)  # level, yaw 0 at the start
    assert obs[19] == 0 and obs[21] == 0  # no track, nothing delivered yet at t = 0
    for _ in range(50):
        obs, r, term, trunc, info = env.step([0.0, 0.0, 0.0])
    assert obs[19] == 1.0 and obs[21] == 1.0
    # The estimate's relative position is near the true one (analytic detector: small noise).
    np.testing.assert_allclose(obs[13:16], info["target_position"] - info["carrier_position"], atol=1.0)
    assert obs[24] == pytest.approx(np.linalg.norm(obs[13:16]), rel=0.2)
    assert 0.0 <= obs[20] < 0.2  # detections keep coming
    assert info["time_s"] == pytest.approx(1.0)
    assert info["reward_terms"]["distance"] == pytest.approx(distance_term(info["distance_m"], env.dt))
    assert info["reward_terms"]["tracking"] == pytest.approx(env.dt)  # tracking: + dt
    assert r == sum(info["reward_terms"].values())


def test_actions_are_clamped_into_the_envelope():
    env = make()
    e = env.envelope
    h, up, down = e["horizontal_max_mps2"], e["up_max_mps2"], e["down_max_mps2"]
    env.reset(seed=1)
    cases = [([100.0, 0.0, 0.0], [h, 0.0, 0.0]), ([0.0, -100.0, 0.0], [0.0, -h, 0.0]),
             ([0.0, 0.0, 100.0], [0.0, 0.0, up]), ([0.0, 0.0, -100.0], [0.0, 0.0, -down]),
             ([0.5, -0.25, 1.0], [0.5, -0.25, 1.0])]
    for action, applied in cases:
        _, _, _, _, info = env.step(action)
        np.testing.assert_allclose(info["applied_action"], applied, rtol=1e-12, atol=1e-12)
    # A corner of the box is outside the envelope: the horizontal part is shortened.
    _, _, _, _, info = env.step(env.action_space.high)
    a = info["applied_action"]
    assert a[2] == pytest.approx(up) and np.hypot(a[0], a[1]) < h * np.sqrt(2) - 1e-6
    # The set point is flown: a sideways push accelerates the carrier that way.
    obs, _ = env.reset(seed=1)
    for _ in range(25):
        obs, *_ = env.step([h, 0.0, 0.0])
    assert obs[3] > 1.0 and abs(obs[4]) < 0.3


def test_bad_actions_and_arguments_raise():
    env = make()
    with pytest.raises(ValueError, match="before reset"):
        env.step([0, 0, 0])
    env.reset(seed=1)
    with pytest.raises(ValueError, match="action: must be finite"):
        env.step([np.nan, 0, 0])
    with pytest.raises(ValueError, match=r"action: expected shape \(3,\): \[ax, ay, az\]"):
        env.step([1.0, 2.0])
    with pytest.raises(ValueError, match="action: must be 'acceleration' or 'body_rate'"):
        CatchEnv(LINEAR, overrides=ANALYTIC, action="thrust")
    with pytest.raises(ValueError, match="action_rate_hz"):
        CatchEnv(LINEAR, overrides=ANALYTIC, action_rate_hz=-5)
    with pytest.raises(rmpcatch.ConfigError, match=r"sim\.planner_rate_hz: must divide the physics rate"):
        CatchEnv(LINEAR, overrides=ANALYTIC, action_rate_hz=30)
    with pytest.raises(ValueError, match="sim.planner_rate_hz is set by action_rate_hz"):
        CatchEnv(LINEAR, overrides={"sim.planner_rate_hz": 50})
    with pytest.raises(ValueError, match="max_episode_s"):
        CatchEnv(LINEAR, overrides=ANALYTIC, max_episode_s=0)
    with pytest.raises(rmpcatch.ConfigError, match=r"--set: target\.speed_mps: must be in \[0, 20\], got -1"):
        CatchEnv(LINEAR, overrides={"target.speed_mps": -1})
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed=-1)


def test_truncation_at_max_episode_s_and_at_the_scenario_duration():
    env = make(max_episode_s=0.5)
    env.reset(seed=2)
    steps = 0
    while True:
        obs, r, term, trunc, info = env.step([0, 0, 0])
        steps += 1
        if term or trunc:
            break
    assert (steps, term, trunc, info["outcome"]) == (25, False, True, "running")
    assert info["time_s"] == pytest.approx(0.5)
    with pytest.raises(ValueError, match="after the episode ended"):
        env.step([0, 0, 0])
    env = make(max_episode_s=0.51)  # not a whole number of steps: the last one is shorter
    env.reset(seed=2)
    for k in range(1, 100):
        obs, r, term, trunc, info = env.step([0, 0, 0])
        if term or trunc:
            break
    assert (k, trunc, info["time_s"]) == (26, True, pytest.approx(0.51))
    assert info["reward_terms"]["distance"] == pytest.approx(distance_term(info["distance_m"], 0.01))
    env = make(**{"scenario.duration_s": 0.3})
    env.reset(seed=2)
    for k in range(1, 100):
        obs, r, term, trunc, info = env.step([0, 0, 0])
        if term or trunc:
            break
    assert (k, term, trunc, info["outcome"]) == (15, False, True, "timeout")
    assert env.episode_limit_s == pytest.approx(0.3)


def test_crash_terminates_with_the_penalty():
    for reward in ("catch", "distance"):
        env = make(reward=reward)
        env.reset(seed=1)
        down = -env.envelope["down_max_mps2"]
        for _ in range(500):
            obs, r, term, trunc, info = env.step([0.0, 0.0, down])
            if term or trunc:
                break
        assert term and not trunc and info["outcome"] == "crashed", info
        if reward == "distance":
            assert r < FAILURE_PENALTY + 0.0 and r > FAILURE_PENALTY - 1.0
            assert info["episode_return"] < FAILURE_PENALTY
        else:
            left = env.episode_limit_s - info["time_s"]
            w = CATCH_REWARD
            assert info["reward_terms"]["failure"] == pytest.approx(-(w["failure_penalty"] + w["time_left_per_s"] * left))
            assert info["episode_return"] < -(w["failure_penalty"] + w["time_left_per_s"] * left) + 5


def test_a_simple_policy_catches_the_stationary_target_for_the_bonus():
    for reward in ("catch", "distance"):
        env = make(name="catch_stationary", reward=reward)
        obs, info = env.reset(seed=3)
        total = 0.0
        for _ in range(2000):
            obs, r, term, trunc, info = env.step(chase(obs))
            total += r
            if term or trunc:
                break
        assert term and info["outcome"] == "caught", info
        if reward == "distance":
            assert CAUGHT_BONUS - 1.0 < r <= CAUGHT_BONUS
        else:
            left = env.episode_limit_s - info["time_s"]
            w = CATCH_REWARD
            assert info["reward_terms"]["catch"] == pytest.approx(w["catch_bonus"] + w["time_left_per_s"] * left)
        assert total == pytest.approx(info["episode_return"])


def rollout(env, seed, steps=40, actions_seed=0):
    rng = np.random.default_rng(actions_seed)
    obs, info = env.reset(seed=seed)
    out = [obs]
    for _ in range(steps):
        obs, r, term, trunc, info = env.step(rng.uniform(-3, 3, size=3))
        out.append(np.append(obs, r))
        if term or trunc:
            break
    return np.concatenate(out), info


def test_same_seed_same_trajectory_different_seed_different():
    env = make()
    a, ia = rollout(env, 11)
    b, ib = rollout(make(), 11)  # a fresh env
    c, ic = rollout(env, 11)     # the same env, reset again
    d, id_ = rollout(env, 12)
    assert np.array_equal(a, b) and np.array_equal(a, c)
    assert not np.array_equal(a[: len(d)], d[: len(a)])
    assert not np.array_equal(ia["target_position"], id_["target_position"])


def test_reset_without_a_seed_follows_the_seed_chain():
    env = make()
    _, info = env.reset()
    assert info["seed"] == env._core.scenario_seed
    _, info = env.reset()
    assert info["seed"] == rmpcatch.env.next_episode_seed(env._core.scenario_seed) != env._core.scenario_seed
    env.reset(seed=50)
    _, info = env.reset()
    assert info["seed"] == rmpcatch.env.next_episode_seed(50)


def test_vector_env_equals_single_envs_whatever_the_threads():
    n, seed, limit = 3, 21, 0.3  # 15 steps an episode: auto-resets happen
    actions = np.random.default_rng(5).uniform(-4, 4, size=(40, n, 3))
    obs0, rows = single_envs_rollout(lambda: make(max_episode_s=limit), n, seed, actions)
    for threads in (1, 2):
        v = VecCatchEnv(n, overrides=ANALYTIC, scenario=LINEAR, max_episode_s=limit, threads=threads)
        assert v.threads == threads and v.num_envs == n
        o, info = v.reset(seed=seed)
        assert np.array_equal(o, np.stack(obs0))
        assert list(info["seed"]) == [seed, seed + 1, seed + 2]
        finals = 0
        for a, want in zip(actions, rows):
            o, r, term, trunc, info = v.step(a)
            assert o.shape == (n, 25) and r.shape == (n,)
            for i, (wo, wr, wterm, wtrunc, wfinal, winfo) in enumerate(want):
                assert np.array_equal(o[i], wo) and r[i] == wr and term[i] == wterm and trunc[i] == wtrunc
                if wfinal is not None:
                    finals += 1
                    assert info["final_obs"].shape == (n,) == info["final_info"]["outcome"].shape
                    assert info["_final_obs"][i] and info["_final_info"][i]
                    assert np.array_equal(info["final_obs"][i], wfinal)
                    assert info["final_info"]["outcome"][i] == winfo["outcome"]
                    assert info["final_info"]["episode_return"][i] == winfo["episode_return"]
                    for k, t in winfo["reward_terms"].items():
                        assert info["final_info"]["reward_terms"][k][i] == t
                elif "_final_obs" in info:
                    assert not info["_final_obs"][i] and info["final_obs"][i] is None
                assert v.single_observation_space.contains(o[i])
        assert finals >= n * 2


def test_vector_env_arguments():
    with pytest.raises(ValueError, match="n: must be"):
        VecCatchEnv(0, scenario=LINEAR, overrides=ANALYTIC)
    with pytest.raises(ValueError, match="threads"):
        VecCatchEnv(2, scenario=LINEAR, overrides=ANALYTIC, threads=0)
    v = VecCatchEnv(2, scenario=LINEAR, overrides=ANALYTIC, threads=2)
    v.reset(seed=[7, 9])
    with pytest.raises(ValueError, match=r"actions: expected shape \(2, 3\)"):
        v.step(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="seed: expected 2 seeds"):
        v.reset(seed=[1])
    assert v.sample_actions().shape == (2, 3) and v.action_space.contains(v.sample_actions())
    assert v.observation_space.shape == (2, 25)


def test_box_without_gymnasium_samples_in_bounds_reproducibly():
    b = rmpcatch.env.Box([-1.0, 0.0, -np.inf], [1.0, np.inf, np.inf], seed=4)
    xs = [b.sample() for _ in range(200)]
    assert all(b.contains(x) for x in xs)
    b.seed(4)
    assert np.array_equal(b.sample(), xs[0])
    assert not b.contains([2.0, 0.0, 0.0]) and not b.contains([0.0, 0.0])


def test_vector_env_with_the_rendered_detector_is_the_same_on_1_and_2_threads():
    runs = []
    for threads in (1, 2):
        v = VecCatchEnv(2, scenario=LINEAR, overrides={"detector.kind": "rendered"}, threads=threads)
        o, _ = v.reset(seed=8)
        obs = [o]
        for k in range(30):  # 0.6 s: frames rendered, delivered and tracked
            o, r, term, trunc, info = v.step(np.full((2, 3), 0.2 * (k % 3 - 1)))
            obs.append(o)
        runs.append(np.stack(obs))
    assert np.all(runs[0][-1][:, 21] == 1.0) and np.all(runs[0][-1][:, 19] == 1.0)
    assert np.array_equal(runs[0], runs[1])
