"""VecCatchEnv against Gymnasium 1.x's vector-env contract, written from its
documentation (gymnasium is not a Debian bookworm package, so the real one is
not run here): the autoreset mode declared in metadata (same-step), final_obs
as an object array with its "_final_obs" mask, final_info as a dict of arrays
with "_key" masks, every info key with its mask, reset(options={"reset_mask"}),
close(); and this project's: pickling, normalised actions, reset options "set"."""

import copy
import pickle

import numpy as np
import pytest

import rmpcatch
from rmpcatch.env import AutoresetMode, CatchEnv, ClosedEnvError, VecCatchEnv

from conftest import ANALYTIC, scenario

LINEAR = scenario("catch_linear_2ms")


def vec(n=3, **kw):
    kw.setdefault("threads", 2)
    return VecCatchEnv(n, scenario=LINEAR, overrides=ANALYTIC, **kw)


def test_metadata_declares_same_step_autoreset():
    v = vec()
    assert v.metadata["autoreset_mode"] is AutoresetMode.SAME_STEP
    assert AutoresetMode.SAME_STEP.value == "SameStep" and AutoresetMode.NEXT_STEP.value == "NextStep"
    assert v.closed is False and v.render_mode is None


def test_same_step_final_obs_and_final_info():
    n = 3
    # All share max_episode_s; env 2 is reset 4 steps later (reset_mask), so envs 0 and 1 end first.
    v = vec(n, max_episode_s=0.2)  # 10 steps
    obs, info = v.reset(seed=40)
    for key in ("outcome", "time_s", "seed", "reward_terms"):
        assert info[f"_{key}"].dtype == np.bool_ and info[f"_{key}"].all()
    a = np.zeros((n, 3))
    for _ in range(4):
        v.step(a)
    v.reset(options={"reset_mask": np.array([False, False, True])})
    for k in range(5):
        obs, r, term, trunc, info = v.step(a)
        assert "final_obs" not in info and "final_info" not in info
    obs, r, term, trunc, info = v.step(a)  # envs 0 and 1 reach 0.2 s
    ended = np.array([True, True, False])
    assert np.array_equal(trunc, ended) and not term.any()
    fo, fi = info["final_obs"], info["final_info"]
    assert fo.dtype == object and fo.shape == (n,) and fo[2] is None
    assert np.array_equal(info["_final_obs"], ended) and np.array_equal(info["_final_info"], ended)
    for i in (0, 1):
        assert fo[i].shape == (25,) and not np.array_equal(fo[i], obs[i])  # obs[i] is the new episode's first
        assert obs[i][0:3].tolist() == info["carrier_position"][i].tolist()
        assert info["time_s"][i] == 0.0 and info["episode_steps"][i] == 0
        assert fi["time_s"][i] == pytest.approx(0.2) and fi["episode_steps"][i] == 10
        assert fi["outcome"][i] == "running"
        assert info["seed"][i] == rmpcatch.env.next_episode_seed(fi["seed"][i])
    assert isinstance(fi, dict) and fi["outcome"][2] is None and fi["time_s"][2] == 0.0
    for key, value in fi.items():
        if not key.startswith("_"):
            assert np.array_equal(fi[f"_{key}"], ended), key
    assert fi["reward_terms"]["distance"].shape == (n,) and np.array_equal(fi["reward_terms"]["_distance"], ended)
    assert info["time_s"][2] == pytest.approx(0.12)  # env 2 flies on
    obs, r, term, trunc, info = v.step(a)
    assert "final_obs" not in info


def test_reset_mask_resets_only_those_envs():
    v = vec(3)
    obs0, _ = v.reset(seed=10)
    for _ in range(5):
        before, *_ = v.step(np.full((3, 3), 0.5))
    seeds = list(v._core.seeds)
    obs, info = v.reset(options={"reset_mask": np.array([False, True, False])})
    assert np.array_equal(info["_seed"], [False, True, False]) and info["outcome"][0] is None
    assert np.array_equal(obs[[0, 2]], before[[0, 2]]) and info["time_s"][0] == pytest.approx(0.1)
    assert info["time_s"][1] == 0.0
    assert info["seed"][1] == rmpcatch.env.next_episode_seed(seeds[1])  # seed None: the env's chain
    assert info["seed"][0] == seeds[0]
    # With a seed: seed + i for the envs reset; the episode is that seed's.
    obs, info = v.reset(seed=100, options={"reset_mask": np.array([True, False, False])})
    ref, _ = CatchEnv(LINEAR, overrides=ANALYTIC).reset(seed=100)
    assert np.array_equal(obs[0], ref) and info["seed"][0] == 100
    for bad, match in ((np.array([1, 0, 0]), "numpy bool array"), ([True, False, True], "numpy bool array"),
                       (np.array([False] * 3), "at least one True"), (np.array([True] * 2), r"shape \(3,\)")):
        with pytest.raises(ValueError, match=match):
            v.reset(options={"reset_mask": bad})
    with pytest.raises(ValueError, match="first reset resets every env"):
        vec(2).reset(options={"reset_mask": np.array([True, False])})
    with pytest.raises(ValueError, match=r"options: VecCatchEnv.reset takes 'reset_mask', 'set', got 'mask'"):
        v.reset(options={"mask": 1})


def test_close_really_closes():
    for env in (vec(2), CatchEnv(LINEAR, overrides=ANALYTIC)):
        env.reset(seed=1)
        env.close()
        assert env.closed
        env.close()  # idempotent
        name = type(env).__name__
        with pytest.raises(ClosedEnvError, match=rf"{name}.step: the env is closed \(close\(\) was called\)"):
            env.step(np.zeros((2, 3)) if name == "VecCatchEnv" else np.zeros(3))
        with pytest.raises(ClosedEnvError, match=rf"{name}.reset: the env is closed"):
            env.reset(seed=1)
        with pytest.raises(ClosedEnvError):
            env.envelope
        assert issubclass(ClosedEnvError, RuntimeError)


def test_pickling_before_the_first_reset_and_a_clear_error_after():
    for make in (lambda: vec(2, threads=1), lambda: CatchEnv(LINEAR, overrides=ANALYTIC, max_episode_s=1.0)):
        env = make()
        clone = pickle.loads(pickle.dumps(env))
        twin = copy.deepcopy(env)
        assert type(clone) is type(env)
        a = np.zeros((2, 3)) if isinstance(env, VecCatchEnv) else np.zeros(3)
        runs = []
        for e in (env, clone, twin):
            o, _ = e.reset(seed=3)
            for _ in range(10):
                o, *_ = e.step(a + 0.3)
            runs.append(o)
        assert np.array_equal(runs[0], runs[1]) and np.array_equal(runs[0], runs[2])
        with pytest.raises(TypeError, match="an env that has been reset cannot be pickled or copied"):
            pickle.dumps(env)
        with pytest.raises(TypeError, match="cannot be pickled or copied"):
            copy.deepcopy(env)
        env.close()
        with pytest.raises(TypeError, match="a closed env cannot be pickled"):
            pickle.dumps(env)


def test_normalised_actions_map_minus_one_one_onto_the_box():
    for action in ("acceleration", "body_rate"):
        raw = CatchEnv(LINEAR, overrides=ANALYTIC, action=action)
        env = CatchEnv(LINEAR, overrides=ANALYTIC, action=action, normalize_actions=True)
        m = raw.action_space.shape[0]
        assert np.array_equal(env.action_space.low, -np.ones(m)) and np.array_equal(env.action_space.high, np.ones(m))
        lo, hi = raw.action_space.low, raw.action_space.high
        for x in (np.zeros(m), np.full(m, 0.5), -np.ones(m), np.full(m, 7.0)):
            env.reset(seed=1)
            raw.reset(seed=1)
            xc = np.clip(x, -1, 1)
            want = lo + 0.5 * (xc + 1) * (hi - lo)
            o1, r1, *_, i1 = env.step(x)
            o2, r2, *_, i2 = raw.step(want)
            assert np.array_equal(o1, o2) and r1 == r2
            np.testing.assert_array_equal(i1["applied_action"], i2["applied_action"])
    v = vec(2, normalize_actions=True)
    assert np.array_equal(v.single_action_space.high, np.ones(3)) and v.action_space.shape == (2, 3)


def test_reset_options_set_scenario_keys_per_episode():
    env = CatchEnv(LINEAR, overrides=ANALYTIC)

    def target_speed(options):
        _, info = env.reset(seed=7, options=options)
        p0 = info["target_position"]
        for _ in range(50):
            *_, info = env.step([0, 0, 0])
        return np.linalg.norm(info["target_position"] - p0)

    base = target_speed(None)
    assert base == pytest.approx(2.0, rel=0.05)
    assert target_speed({"set": {"target.speed_mps": 4}}) == pytest.approx(4.0, rel=0.05)
    assert target_speed(None) == pytest.approx(4.0, rel=0.05)  # kept until a reset with another "set"
    assert target_speed({"set": {}}) == base  # back to the constructor's configuration, bit for bit
    with pytest.raises(rmpcatch.ConfigError,
                       match=r"^reset options\['set'\]: target\.speed_mps: must be in \[0, 20\], got -1$"):
        env.reset(options={"set": {"target.speed_mps": -1}})
    with pytest.raises(rmpcatch.ConfigError, match=r"target\.no_such_key"):
        env.reset(options={"set": {"target.no_such_key": 1}})
    with pytest.raises(ValueError, match="options: set changes the action space"):
        env.reset(options={"set": {"controller.thrust.max_fraction": 0.8}})
    with pytest.raises(ValueError, match="sim.planner_rate_hz is set by action_rate_hz"):
        env.reset(options={"set": {"sim.planner_rate_hz": 25}})
    with pytest.raises(ValueError, match=r"options: CatchEnv.reset takes 'set', got 'seed'"):
        env.reset(options={"seed": 1})
    assert target_speed(None) == base  # the failed resets changed nothing

    # Vector: every env reset gets it, or one dict per env; auto-resets keep it.
    v = vec(2, max_episode_s=0.2)
    _, info = v.reset(seed=7, options={"set": [{"target.speed_mps": 1}, {"target.speed_mps": 5}]})
    p0 = info["target_position"].copy()
    for _ in range(10):
        _, _, _, trunc, info = v.step(np.zeros((2, 3)))
    d = np.linalg.norm(info["final_info"]["target_position"] - p0, axis=1) / 0.2
    assert d == pytest.approx([1.0, 5.0], rel=0.05)
    with pytest.raises(rmpcatch.ConfigError, match=r"reset options\['set'\]: target\.speed_mps: must be in"):
        v.reset(options={"set": [{"target.speed_mps": 1}, {"target.speed_mps": 50}]})
