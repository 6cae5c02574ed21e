"""CatchEnv / VecCatchEnv with action="body_rate": body rates + collective thrust (docs/PYTHON.md "Action space")."""

import numpy as np
import pytest

from rmpcatch.env import CatchEnv, VecCatchEnv

from conftest import ANALYTIC, scenario, single_envs_rollout

LINEAR = scenario("catch_linear_2ms")
LIMIT = np.array([5.0, 5.0, 2.0])  # the default controller.rate_limit_radps


def make(max_episode_s=None, **overrides):
    return CatchEnv(LINEAR, overrides={**ANALYTIC, **overrides}, action="body_rate", max_episode_s=max_episode_s)


def hover(env):
    return np.array([0.0, 0.0, 0.0, env.envelope["gravity_mps2"]])


def test_action_space_is_rates_within_the_rate_limit_and_thrust_up_to_the_collective_max():
    env = make()
    assert env.action == "body_rate"
    e = env.envelope
    t_max = e["thrust_max_n"] / e["mass_kg"]
    assert env.action_space.shape == (4,) and env.action_space.dtype == np.float64
    np.testing.assert_array_equal(env.action_space.low, [*-LIMIT, 0.0])
    np.testing.assert_array_equal(env.action_space.high, [*LIMIT, t_max])
    assert t_max == pytest.approx(e["up_max_mps2"] + e["gravity_mps2"])
    assert hover(env) in env.action_space
    assert [0, 0, 0, t_max + 0.1] not in env.action_space and [0, 0, 0] not in env.action_space
    env.action_space.seed(1)
    assert all(env.action_space.sample() in env.action_space for _ in range(20))
    # The limits follow the configuration.
    env2 = make(**{"controller.attitude.rate_limit_radps": [3.0, 4.0, 1.0]})
    np.testing.assert_array_equal(env2.action_space.high[:3], [3.0, 4.0, 1.0])


def test_actions_are_clamped_and_the_clamped_set_point_is_in_info():
    env = make()
    t_max = env.action_space.high[3]
    _, info = env.reset(seed=1)
    assert info["applied_action"].shape == (4,)
    np.testing.assert_array_equal(info["applied_action"], hover(env))  # before the first step: hover
    cases = [([20.0, 0.0, 0.0, 9.81], [5.0, 0.0, 0.0, 9.81]), ([0.0, -9.0, 0.0, 9.81], [0.0, -5.0, 0.0, 9.81]),
             ([0.0, 0.0, 7.0, 9.81], [0.0, 0.0, 2.0, 9.81]), ([0.0, 0.0, 0.0, -3.0], [0.0, 0.0, 0.0, 0.0]),
             ([0.0, 0.0, 0.0, 100.0], [0.0, 0.0, 0.0, t_max]), ([-1.0, 0.5, -0.2, 12.0], [-1.0, 0.5, -0.2, 12.0])]
    for asked, applied in cases:
        env.reset(seed=1)
        _, _, _, _, info = env.step(asked)
        np.testing.assert_allclose(info["applied_action"], applied, rtol=0, atol=1e-12)


def test_hover_with_zero_rates_and_thrust_g_keeps_the_start_height():
    env = make(max_episode_s=1.0)
    obs, info = env.reset(seed=3)
    z0 = obs[2]
    done, steps = False, 0
    while not done:
        obs, r, term, trunc, info = env.step(hover(env))
        assert abs(obs[2] - z0) < 0.01, (info["time_s"], obs[2] - z0)
        np.testing.assert_allclose(obs[6:10], [1, 0, 0, 0], atol=1e-4)  # stays level
        done = term or trunc
        steps += 1
    assert trunc and steps == 50 and info["outcome"] == "running"


def test_roll_rate_command_is_flown_and_more_thrust_climbs():
    env = make()
    env.reset(seed=3)
    for _ in range(15):  # 0.3 s at p = 1 rad/s
        obs, *_ = env.step([1.0, 0.0, 0.0, 9.81])
    assert obs[10] == pytest.approx(1.0, abs=0.05) and abs(obs[11]) < 0.05 and abs(obs[12]) < 0.05
    obs0, _ = env.reset(seed=3)
    for _ in range(25):
        obs, *_ = env.step([0.0, 0.0, 0.0, 12.0])
    a_up = 12.0 - env.envelope["gravity_mps2"]  # 2.19 m/s² for 0.5 s (less the motors' lag)
    assert obs[2] - obs0[2] == pytest.approx(0.5 * a_up * 0.5**2, rel=0.1)
    assert obs[5] == pytest.approx(a_up * 0.5, rel=0.1)


def rollout(env, seed, actions):
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for a in actions:
        obs, r, term, trunc, info = env.step(a)
        out.append(obs)
        if term or trunc:
            break
    return np.array(out)


def test_same_seed_and_actions_give_identical_observations():
    actions = np.random.default_rng(2).uniform([-1, -1, -0.5, 8.0], [1, 1, 0.5, 11.5], size=(30, 4))
    env = make()
    a = rollout(env, 11, actions)
    b = rollout(make(), 11, actions)
    c = rollout(env, 11, actions)
    d = rollout(env, 12, actions)
    assert np.array_equal(a, b) and np.array_equal(a, c)
    assert not np.array_equal(a[: len(d)], d[: len(a)])


def test_vector_env_equals_single_envs_on_1_and_2_threads():
    n, seed, limit = 2, 31, 0.3  # 15 steps an episode: auto-resets happen
    actions = np.random.default_rng(4).uniform([-2, -2, -1, 6.0], [2, 2, 1, 13.0], size=(35, n, 4))
    want_obs, want = single_envs_rollout(lambda: make(max_episode_s=limit), n, seed, actions)
    for threads in (1, 2):
        v = VecCatchEnv(n, scenario=LINEAR, overrides=ANALYTIC, action="body_rate", max_episode_s=limit,
                        threads=threads)
        assert v.action == "body_rate"
        assert v.single_action_space.shape == (4,) and v.action_space.shape == (n, 4)
        assert v.sample_actions().shape == (n, 4) and v.action_space.contains(v.sample_actions())
        o, info = v.reset(seed=seed)
        assert np.array_equal(o, np.stack(want_obs)) and info["applied_action"].shape == (n, 4)
        for a, row in zip(actions, want):
            o, r, term, trunc, info = v.step(a)
            for i, (wo, wr, wterm, wtrunc, _, winfo) in enumerate(row):
                assert np.array_equal(o[i], wo) and r[i] == wr and term[i] == wterm and trunc[i] == wtrunc
                if not (wterm or wtrunc):
                    assert np.array_equal(info["applied_action"][i], winfo["applied_action"])


def test_bad_actions_raise_value_errors_naming_the_shape():
    env = make()
    with pytest.raises(ValueError, match="before reset"):
        env.step([0, 0, 0, 9.81])
    env.reset(seed=1)
    with pytest.raises(ValueError, match=r"action: expected shape \(4,\): \[p, q, r, thrust\]"):
        env.step([0.0, 0.0, 9.81])
    with pytest.raises(ValueError, match=r"action: expected shape \(4,\)"):
        env.step([0.0, 0.0, 0.0, 9.81, 0.0])
    with pytest.raises(ValueError, match="action: must be finite"):
        env.step([0.0, np.inf, 0.0, 9.81])
    with pytest.raises(ValueError, match="action: must be finite"):
        env.step([0.0, 0.0, 0.0, np.nan])
    v = VecCatchEnv(2, scenario=LINEAR, overrides=ANALYTIC, action="body_rate", threads=1)
    v.reset(seed=1)
    with pytest.raises(ValueError, match=r"actions: expected shape \(2, 4\): one \[p, q, r, thrust\]"):
        v.step(np.zeros((2, 3)))
    with pytest.raises(ValueError, match=r"actions: row 1 is not finite"):
        v.step(np.array([[0, 0, 0, 9.81], [0, 0, np.nan, 9.81]]))
    for bad in ("rates", "", None, 3):
        with pytest.raises(ValueError, match="action: must be 'acceleration' or 'body_rate'"):
            CatchEnv(LINEAR, overrides=ANALYTIC, action=bad)
        with pytest.raises(ValueError, match="action: must be 'acceleration' or 'body_rate'"):
            VecCatchEnv(1, scenario=LINEAR, overrides=ANALYTIC, action=bad)
