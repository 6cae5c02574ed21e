"""PursuitEvasionEnv (docs/PYTHON.md "Pursuit-evasion"): PettingZoo's parallel API as its documentation states it
(pettingzoo is not installed: not a Debian bookworm package), the evader's bounds whatever the action, a scripted
strategy as an agent policy against target.path: evader, determinism, rewards, bad input."""

import math
import pickle

import numpy as np
import pytest

import rmpcatch
from rmpcatch.env import ClosedEnvError, next_episode_seed
from rmpcatch.pursuit_evasion import (EVADER_OBSERVATION_NAMES, EVADER_REWARD_TERMS, STATE_NAMES, SURVIVAL_REWARD,
                                      PursuitEvasionEnv)

from conftest import scenario

# The evasive campaign's engagement (config/campaigns/evasive.yaml) in the default world, analytic detector.
SCENARIO = scenario("catch_stationary")
SETS = {"detector.kind": "analytic", "planner.switches.catching_enabled": True, "target.speed_mps": 2.0}


def make(**kw):
    kw.setdefault("overrides", dict(SETS))
    return PursuitEvasionEnv(SCENARIO, **kw)


def idx(name):
    return EVADER_OBSERVATION_NAMES.index(name)


# --- PettingZoo's ParallelEnv contract ----------------------------------------------------------------------------

def test_parallel_api_contract():
    env = make(max_episode_s=2.0)
    assert env.possible_agents == ["pursuer", "evader"]
    assert env.agents == [] and env.num_agents == 0 and env.max_num_agents == 2
    assert env.metadata["name"] and env.metadata["is_parallelizable"] is True
    assert env.unwrapped is env and env.render_mode is None and env.render() is None
    for a in env.possible_agents:
        assert env.observation_space(a) is env.observation_space(a) is env.observation_spaces[a]
        assert env.action_space(a) is env.action_space(a) is env.action_spaces[a]
    assert env.observation_space("pursuer").shape == (25,)
    assert env.observation_space("evader").shape == (len(EVADER_OBSERVATION_NAMES),)
    assert env.action_space("evader").shape == (3,)
    with pytest.raises(KeyError, match="agent: must be one of"):
        env.action_space("intruder")
    obs, infos = env.reset(seed=3)
    assert env.agents == env.possible_agents and env.agents is not env.possible_agents
    assert set(obs) == set(infos) == set(env.agents)
    for a in env.agents:
        assert env.observation_space(a).contains(obs[a]), a
        assert isinstance(infos[a], dict)
    assert env.state().shape == env.state_space.shape == (len(STATE_NAMES),)
    assert env.envelope["horizontal_max_mps2"] == env.action_space("pursuer").high[0]  # CatchEnv's box
    for a in env.possible_agents:
        env.action_space(a).seed(7)
    steps = 0
    while env.agents:
        live = list(env.agents)
        actions = {a: env.action_space(a).sample() for a in env.agents}
        obs, rewards, terms, truncs, infos = env.step(actions)
        steps += 1
        for d in (obs, rewards, terms, truncs, infos):
            assert set(d) == set(live)
        for a in live:
            assert env.observation_space(a).contains(obs[a]), (a, obs[a])
            assert isinstance(rewards[a], float) and math.isfinite(rewards[a])
            assert isinstance(terms[a], bool) and isinstance(truncs[a], bool)
        if any(terms.values()) or any(truncs.values()):
            assert env.agents == []  # agents that are done leave env.agents
        else:
            assert env.agents == live
    assert steps == 100 and truncs["evader"] and not terms["evader"]  # 2 s at 50 Hz: truncated
    with pytest.raises(ValueError, match="no live agents"):
        env.step({"pursuer": [0, 0, 0], "evader": [0, 0, 0]})
    obs, _ = env.reset()  # the seed chain as CatchEnv's
    assert env.state()[-1] == 0.0
    assert infos["evader"]["seed"] == 3
    _, infos = env.reset()
    assert infos["evader"]["seed"] == next_episode_seed(next_episode_seed(3))
    env.close()
    assert env.agents == []
    with pytest.raises(ClosedEnvError):
        env.reset()
    with pytest.raises(ClosedEnvError):
        env.step({})


def test_builtin_pursuer_has_one_agent():
    env = make(pursuer="interceptor", max_episode_s=1.0)
    assert env.possible_agents == ["evader"]
    assert set(env.observation_spaces) == set(env.action_spaces) == {"evader"}
    obs, infos = env.reset(seed=1)
    assert set(obs) == {"evader"} and infos["evader"]["pursuer"]["outcome"] == "running"
    obs, rewards, terms, truncs, infos = env.step({"evader": [0.0, 0.0, 0.0]})
    assert set(rewards) == {"evader"}
    assert rewards["evader"] == -infos["evader"]["pursuer"]["episode_return"]  # zero-sum, first step
    with pytest.raises(ValueError, match="unknown 'pursuer'"):
        env.step({"pursuer": [0, 0, 0], "evader": [0, 0, 0]})


# --- the evader's model -------------------------------------------------------------------------------------------

@pytest.mark.parametrize("pursuer", ["agent", "interceptor"])
def test_evader_bounds_whatever_the_action(pursuer):
    """Speed <= speed_max, |dv| <= accel_max dt every physics step (action at the physics rate), never below the floor."""
    env = make(pursuer=pursuer, action_rate_hz=500, max_episode_s=12.5,
               overrides={**SETS, "target.evader.speed_max_mps": 4.0, "target.evader.accel_max_mps2": 3.0,
                          "planner.switches.catching_enabled": False, "outcome.lost_after_s": 3600})
    vmax, amax = env.evader_params["speed_max_mps"], env.evader_params["accel_max_mps2"]
    rng = np.random.default_rng(5)
    obs, info = env.reset(seed=2)
    dt = env.dt
    v_prev = np.array(info["evader"]["evader_velocity"])
    worst_v = worst_a = 0.0
    k = 0
    while env.agents:
        kind = (k // 1250) % 5
        if kind == 0:
            if k % 1250 == 0:
                az = rng.uniform(0, 2 * np.pi)       # far beyond the speed, level, held
                far = 60.0 * np.array([np.cos(az), np.sin(az), 0.0])
            cmd = far
        elif kind == 1:
            cmd = np.array([0.0, 0.0, -1e6])         # dive into the floor
        elif kind == 2:
            cmd = (-1) ** (k // 3) * np.array([1e3, -1e3, 1e3])  # bang-bang reversals
        elif kind == 3:
            cmd = rng.uniform(-vmax, vmax, 3)
        else:
            cmd = np.array([(-1) ** (k // 50) * 1e3, 0.0, -1e3])  # horizontal reversals while diving
        actions = {"evader": cmd}
        if pursuer == "agent":
            actions["pursuer"] = [0.0, 0.0, 0.0]
        obs, _, _, _, info = env.step(actions)
        v = np.array(info["evader"]["evader_velocity"])
        assert np.linalg.norm(info["evader"]["applied_action"]) <= vmax * (1 + 1e-9)
        worst_v = max(worst_v, np.linalg.norm(v) / vmax)
        worst_a = max(worst_a, np.linalg.norm(v - v_prev) / (amax * dt))
        assert obs["evader"][idx("floor_room_m")] >= -1e-12
        v_prev = v
        k += 1
    assert k == 6250, info["evader"]["outcome"]  # every kind of command for 2.5 s
    assert worst_v <= 1 + 1e-12 and worst_a <= 1 + 1e-9, (worst_v, worst_a)
    assert worst_v > 0.99 and worst_a > 0.99, (worst_v, worst_a)  # the bounds were reached, not just respected


def flee_velocity(o, params, cruise):
    """The scripted flee strategy (src/sim/evader.cpp) on the evader's observation, in the same float operations."""
    if o[idx("carrier_sensed")] == 0.0:
        return cruise
    rx, ry, rz = -o[idx("carrier_rel_x")], -o[idx("carrier_rel_y")], -o[idx("carrier_rel_z")]
    n = math.sqrt(rx * rx + ry * ry + rz * rz)
    ax, ay, az = (rx / n, ry / n, rz / n) if n > 1e-9 else (0.0, 0.0, 1.0)
    w = params["flee_up_weight"]
    dx, dy, dz = ax + w * 0.0, ay + w * 0.0, az + w * 1.0
    if o[idx("ceiling_room_m")] < 1.0:
        dz = min(dz, 0.0)
    n = math.sqrt(dx * dx + dy * dy + dz * dz)
    ux, uy, uz = (dx / n, dy / n, dz / n) if n > 1e-9 else (ax, ay, az)
    s = params["speed_max_mps"]
    return [ux * s, uy * s, uz * s]


@pytest.mark.parametrize("seed", [1, 2])
def test_flee_as_an_agent_is_the_scripted_evader(seed):
    """Flee re-implemented as a policy, acting every physics step, against the interceptor: the trajectory of
    target.path: evader with strategy flee, bit for bit (evader and carrier), to the end of the flight."""
    sets = {**SETS, "target.evader.strategy": "flee", "target.evader.speed_max_mps": 5.0}
    env = make(pursuer="interceptor", action_rate_hz=500, overrides=sets, max_episode_s=12.0)
    f = rmpcatch.Flight(SCENARIO, seed=seed, overrides={**sets, "target.path": "evader", "pilot.kind": "interceptor"})
    obs, info = env.reset(seed=seed)
    f.reset(seed)
    cruise = list(obs["evader"][3:6])
    assert np.array_equal(info["evader"]["evader_position"], f.target_position)
    aware_steps = 0
    carrier = info["evader"]["carrier_position"]
    for k in range(6000):
        o = obs["evader"]
        aware_steps += o[idx("carrier_sensed")] > 0
        obs, _, term, trunc, info = env.step({"evader": flee_velocity(o, env.evader_params, cruise)})
        alive = f.step()
        assert np.array_equal(info["evader"]["evader_position"], f.target_position), k
        assert np.array_equal(carrier, f.carrier.position), k  # Flight.carrier: at the start of the tick flown
        carrier = info["evader"]["carrier_position"]
        if term["evader"] or trunc["evader"]:
            break
        assert alive
    assert aware_steps > 100  # it fled, not only cruised
    assert info["evader"]["outcome"] == (f.outcome if f.ended else "running")


def test_determinism_same_seed_same_actions():
    def episode(seed):
        env = make(max_episode_s=3.0)
        rng = np.random.default_rng(11)
        obs, _ = env.reset(seed=seed)
        out = [np.concatenate([obs["pursuer"], obs["evader"]])]
        while env.agents:
            obs, r, _, _, info = env.step({"pursuer": rng.uniform(-5, 5, 3), "evader": rng.uniform(-5, 5, 3)})
            out.append(np.concatenate([obs["pursuer"], obs["evader"], [r["pursuer"], r["evader"]],
                                       info["evader"]["evader_position"]]))
        return out

    a, b, c = episode(4), episode(4), episode(5)
    assert len(a) == len(b) and all(x.tobytes() == y.tobytes() for x, y in zip(a, b))
    assert len(a) != len(c) or any(x.tobytes() != y.tobytes() for x, y in zip(a, c))


def test_zero_sum_survival_and_reward_fn():
    env = make(max_episode_s=2.0)
    env.reset(seed=1)
    while env.agents:
        _, r, _, _, info = env.step({"pursuer": [0.0, 0.0, 1.0], "evader": [0.0, 0.0, 0.0]})
        assert r["evader"] == -r["pursuer"]
        assert info["evader"]["reward_terms"] == {k: -v for k, v in info["pursuer"]["reward_terms"].items()}
    assert info["evader"]["episode_return"] == pytest.approx(-info["pursuer"]["episode_return"], abs=1e-9)

    env = make(max_episode_s=2.0, evader_reward="survival")
    env.reset(seed=1)
    total = 0.0
    while env.agents:
        _, r, _, _, info = env.step({"pursuer": [0.0, 0.0, 0.0], "evader": [0.0, 0.0, 0.0]})
        assert set(info["evader"]["reward_terms"]) == set(EVADER_REWARD_TERMS["survival"])
        total += r["evader"]
    assert total == pytest.approx(2.0 * SURVIVAL_REWARD["per_s"])  # followed to the limit: one per second

    # A pursuer that flies away fails ("lost" or crash): the survival reward pays the time left.
    env = make(max_episode_s=20.0, evader_reward="survival")
    env.reset(seed=1)
    while env.agents:
        _, r, term, _, info = env.step({"pursuer": [9.0, 0.0, -7.0], "evader": [0.0, 0.0, 0.0]})
    assert term["evader"] and info["evader"]["outcome"] in ("lost", "crashed", "collision")
    assert info["evader"]["episode_return"] == pytest.approx(20.0, abs=1e-9)

    calls = []

    def fn(obs, infos):
        calls.append(set(obs))
        return {"pursuer": 1.0, "evader": -2.0}

    env = make(max_episode_s=0.1, reward_fn=fn)
    env.reset(seed=1)
    while env.agents:
        _, r, _, _, info = env.step({"pursuer": [0, 0, 0], "evader": [0, 0, 0]})
        assert r == {"pursuer": 1.0, "evader": -2.0}
    assert len(calls) == 5 and info["evader"]["episode_return"] == -10.0
    env = make(max_episode_s=0.1, reward_fn=lambda o, i: {"evader": 1.0})
    env.reset(seed=1)
    with pytest.raises(TypeError, match="reward_fn: must return a dict"):
        env.step({"pursuer": [0, 0, 0], "evader": [0, 0, 0]})


def test_normalized_evader_action():
    env = make(normalize_actions=True, max_episode_s=0.1)
    assert env.action_space("evader").low.tolist() == [-1, -1, -1]
    env.reset(seed=1)
    vmax = env.evader_params["speed_max_mps"]
    _, _, _, _, info = env.step({"pursuer": [0, 0, 0], "evader": [0.5, -0.25, 0.0]})
    assert info["evader"]["applied_action"].tolist() == [0.5 * vmax, -0.25 * vmax, 0.0]
    _, _, _, _, info = env.step({"pursuer": [0, 0, 0], "evader": [0.0, -2.0, 0.0]})  # clipped to [-1, 1], then as it is
    assert info["evader"]["applied_action"].tolist() == [0.0, -vmax, 0.0]
    _, _, _, _, info = env.step({"pursuer": [0, 0, 0], "evader": [1.0, 1.0, 0.0]})  # longer than vmax: shortened
    assert np.allclose(info["evader"]["applied_action"], [vmax / 2 ** 0.5, vmax / 2 ** 0.5, 0.0], rtol=1e-15)


def test_pickle_before_reset_only():
    env = make(max_episode_s=0.5)
    copy = pickle.loads(pickle.dumps(env))
    o1, _ = env.reset(seed=2)
    o2, _ = copy.reset(seed=2)
    assert o1["evader"].tobytes() == o2["evader"].tobytes()
    with pytest.raises(TypeError, match="cannot be pickled"):
        pickle.dumps(env)


# --- bad input: one line, naming what and the allowed values ------------------------------------------------------

def test_bad_input():
    with pytest.raises(ValueError, match="pursuer: must be 'agent' or the pilot.kind"):
        make(pursuer="python")
    with pytest.raises(rmpcatch.ConfigError, match="pilot.kind"):
        make(pursuer="nobody")
    with pytest.raises(ValueError, match="evader_reward: must be 'zero_sum' or 'survival'"):
        make(evader_reward="win")
    with pytest.raises(ValueError, match="target.path must be evader"):
        make(overrides={**SETS, "target.path": "linear"})
    with pytest.raises(ValueError, match="pilot.kind is set by pursuer"):
        make(overrides={**SETS, "pilot.kind": "pn"})
    with pytest.raises(rmpcatch.ConfigError, match="target.evader.speed_max_mps: must be in"):
        make(overrides={**SETS, "target.evader.speed_max_mps": 0})
    with pytest.raises(ValueError, match="action_rate_hz: must divide the physics rate"):
        make(pursuer="interceptor", action_rate_hz=333)
    with pytest.raises(ValueError, match="action_rate_hz"):
        make(action_rate_hz=-1)
    env = make(max_episode_s=0.5)
    with pytest.raises(ValueError, match="no live agents"):
        env.step({"pursuer": [0, 0, 0], "evader": [0, 0, 0]})
    env.reset(seed=1)
    with pytest.raises(ValueError, match=r"actions\['evader'\]: expected shape \(3,\)"):
        env.step({"pursuer": [0, 0, 0], "evader": [0, 0]})
    with pytest.raises(ValueError, match=r"actions\['evader'\]: must be finite"):
        env.step({"pursuer": [0, 0, 0], "evader": [0, float("nan"), 0]})
    with pytest.raises(ValueError, match=r"actions\['pursuer'\]: expected shape \(3,\)"):
        env.step({"pursuer": [0, 0, 0, 0], "evader": [0, 0, 0]})
    with pytest.raises(ValueError, match="missing 'evader'"):
        env.step({"pursuer": [0, 0, 0]})
    with pytest.raises(TypeError, match="actions: expected a dict"):
        env.step([0, 0, 0])
    with pytest.raises(ValueError, match="target.evader.speed_max_mps, the evader's action space"):
        env.reset(options={"set": {"target.evader.speed_max_mps": 7.0}})
    with pytest.raises(rmpcatch.ConfigError, match=r"reset options\['set'\]: target.evader.accel_max_mps2"):
        env.reset(options={"set": {"target.evader.accel_max_mps2": -1}})
    # A bad reset changed nothing: the episode steps on.
    obs, _, _, _, _ = env.step({"pursuer": [0, 0, 0], "evader": [0, 0, 0]})
    obs, _ = env.reset(seed=1, options={"set": {"target.evader.accel_max_mps2": 9.0}})
    assert env.agents == ["pursuer", "evader"]


def test_example(tmp_path):
    """examples/python/pursuit_evasion.py: the flee policy against the interceptor, and both agents; runs as a script."""
    import os
    import subprocess
    import sys

    from conftest import EXAMPLES
    sys.path.insert(0, EXAMPLES)
    try:
        import pursuit_evasion as example
    finally:
        sys.path.remove(EXAMPLES)
    (seed, outcome, t, returns), = example.play(episodes=1, seed=1, max_episode_s=10.0)
    assert (seed, outcome) == (1, "caught") and 3.0 < t < 10.0 and returns["evader"] < -100
    (_, outcome, t, returns), = example.play(episodes=1, seed=1, pursuer="agent", max_episode_s=10.0)
    assert outcome == "running" and t == 10.0 and returns["pursuer"] == pytest.approx(-returns["evader"], abs=1e-9)
    r = subprocess.run([sys.executable, os.path.join(EXAMPLES, "pursuit_evasion.py"), "--episodes", "1",
                        "--max-episode-s", "10", "--pursuer", "agent", "--evader", "random"],
                       capture_output=True, text=True, timeout=300, env={**os.environ})
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("seed 1: ") and "returns: pursuer" in r.stdout
