"""The environments' rewards (docs/PYTHON.md "Reward"): the default "catch" reward
ranks a catch above following the target for the whole episode, and following
above flying away (being lost early); the first reward ("distance") did not,
which the same ranking test shows. Also the per-term breakdown in info and the
reward_fn hook."""

import numpy as np
import pytest

from rmpcatch.env import CATCH_REWARD, REWARD_TERMS, CatchEnv, VecCatchEnv

from conftest import ANALYTIC, scenario

LINEAR = scenario("catch_linear_2ms")
SEEDS = (1, 2, 3)


def make(reward="catch", **kw):
    return CatchEnv(LINEAR, overrides=ANALYTIC, reward=reward, **kw)


def _horizontal_unit(v):
    n = np.hypot(v[0], v[1])
    return np.array([v[0] / n, v[1] / n, 0.0]) if n > 1e-9 else np.array([1.0, 0.0, 0.0])


def fly_away(obs, h):
    """Full horizontal acceleration away from the target estimate (east before a track)."""
    d = -_horizontal_unit(obs[13:16]) if obs[19] > 0 else np.array([1.0, 0.0, 0.0])
    return h * d


def follow(obs, h):
    """A PD on the estimate that holds 4 m below the target: it keeps it in the
    upward camera's view without ever coming up to catch it."""
    if obs[19] == 0:
        return -2.0 * obs[3:6]
    return np.clip(2.0 * (obs[13:16] - [0.0, 0.0, 4.0]) + 2.5 * obs[16:19], -h, h)


def catch(obs, h):
    """The chase PD (tests/python/test_env.py), clipped."""
    if obs[19] == 0:
        return -2.0 * obs[3:6]
    return np.clip(2.0 * obs[13:16] + 2.5 * obs[16:19], -h, h)


def episode(env, policy, seed):
    obs, info = env.reset(seed=seed)
    h = env.envelope["horizontal_max_mps2"]
    total, terms = 0.0, dict.fromkeys(REWARD_TERMS, 0.0)
    while True:
        obs, r, term, trunc, info = env.step(policy(obs, h))
        total += r
        for k in REWARD_TERMS:
            terms[k] += info["reward_terms"][k]
        if term or trunc:
            return total, info, terms


def returns(reward):
    env = make(reward)
    out = {}
    for name, policy in (("fly_away", fly_away), ("follow", follow), ("catch", catch)):
        out[name] = [episode(env, policy, s) for s in SEEDS]
    return out


@pytest.fixture(scope="module")
def flown():
    return {reward: returns(reward) for reward in ("catch", "distance")}


def test_the_scripted_policies_do_what_they_say(flown):
    for reward in ("catch", "distance"):
        got = flown[reward]
        assert [i["outcome"] for _, i, _ in got["fly_away"]] == ["lost"] * len(SEEDS)
        assert all(i["time_s"] < 5.0 for _, i, _ in got["fly_away"])
        assert [i["outcome"] for _, i, _ in got["follow"]] == ["timeout"] * len(SEEDS)
        assert [i["outcome"] for _, i, _ in got["catch"]] == ["caught"] * len(SEEDS)


def ranked(got):
    """fly away < follow for the whole episode < catch, seed by seed."""
    return all(a[0] < f[0] < c[0] for a, f, c in zip(got["fly_away"], got["follow"], got["catch"]))


def test_catch_reward_ranks_catch_over_follow_over_flying_away(flown):
    got = flown["catch"]
    assert ranked(got), {k: [round(r, 1) for r, _, _ in v] for k, v in got.items()}


def test_the_distance_reward_paid_for_giving_up(flown):
    """The ranking test can fail: under the first reward flying away beat following."""
    got = flown["distance"]
    assert not ranked(got)
    assert all(a[0] > f[0] for a, f in zip(got["fly_away"], got["follow"]))


def test_terms_sum_to_the_reward_and_the_terminal_terms_follow_the_formula(flown):
    w = CATCH_REWARD
    for name in ("fly_away", "follow", "catch"):
        for total, info, terms in flown["catch"][name]:
            assert total == pytest.approx(sum(terms.values()), abs=1e-9)
            assert total == pytest.approx(info["episode_return"], abs=1e-9)
            left = 40.0 - info["time_s"]
            if name == "catch":
                assert terms["catch"] == pytest.approx(w["catch_bonus"] + w["time_left_per_s"] * left)
                assert terms["failure"] == 0.0
            elif name == "fly_away":
                assert terms["failure"] == pytest.approx(-(w["failure_penalty"] + w["time_left_per_s"] * left))
                assert terms["catch"] == 0.0
                # The progress potential ends at its worst with a failure: -w_p D in all.
                assert terms["progress"] < 0.0
            else:
                assert terms["catch"] == terms["failure"] == 0.0
                assert terms["tracking"] > 30.0  # tracked for most of the 40 s
            assert terms["distance"] <= 0.0 and terms["tracking"] >= 0.0


def test_a_step_reward_is_the_sum_of_its_terms_and_distance_is_the_first_reward():
    env, old = make(), make("distance")
    for e in (env, old):
        e.reset(seed=5)
    for k in range(60):
        a = [0.3, -0.2, 0.1 * (k % 3 - 1)]
        _, r, _, _, info = env.step(a)
        _, r_old, _, _, info_old = old.step(a)
        assert r == sum(info["reward_terms"].values())
        assert set(info["reward_terms"]) == set(REWARD_TERMS)
        # The first reward, bit for bit: - true distance x dt while flying.
        assert r_old == -info_old["distance_m"] * env.dt
        assert info_old["distance_m"] == info["distance_m"]
    assert info["reward_terms"]["tracking"] == pytest.approx(env.dt)  # tracked after 1.2 s


def test_reward_fn_replaces_the_reward_and_its_return():
    seen = []

    def fn(obs, info):
        seen.append(info["reward_terms"]["progress"])
        return -info["distance_m"] + obs[19]

    env, ref = make(reward_fn=fn), make()
    env.reset(seed=2)
    ref.reset(seed=2)
    total = 0.0
    for _ in range(30):
        obs, r, _, _, info = env.step([0.1, 0.0, 0.0])
        _, _, _, _, ref_info = ref.step([0.1, 0.0, 0.0])
        assert r == -info["distance_m"] + obs[19]
        total += r
        assert info["episode_return"] == pytest.approx(total)
        assert info["reward_terms"] == ref_info["reward_terms"]  # the named reward's breakdown stays
    assert len(seen) == 30


def test_bad_reward_arguments_raise():
    with pytest.raises(ValueError, match=r"reward: must be 'catch' or 'distance'"):
        CatchEnv(LINEAR, overrides=ANALYTIC, reward="fast")
    with pytest.raises(TypeError, match="reward_fn: expected a callable"):
        VecCatchEnv(2, scenario=LINEAR, overrides=ANALYTIC, reward_fn=3)
    e = CatchEnv(LINEAR, overrides=ANALYTIC, reward_fn=lambda o, i: "1")
    e.reset(seed=1)
    with pytest.raises(TypeError, match="reward_fn: must return a finite number"):
        e.step([0, 0, 0])


def test_vector_reward_fn_sees_each_step_before_its_auto_reset():
    """reward_fn(obs, info) over the envs equals the single envs' reward_fn, across auto-resets."""
    def fn(obs, info):
        return np.asarray(info["distance_m"]) * 0.5 + np.asarray(obs)[..., 0]

    n, limit = 2, 0.3
    actions = np.random.default_rng(2).uniform(-3, 3, size=(40, n, 3))
    singles = [CatchEnv(LINEAR, overrides=ANALYTIC, max_episode_s=limit, reward_fn=fn) for _ in range(n)]
    for i, e in enumerate(singles):
        e.reset(seed=30 + i)
    v = VecCatchEnv(n, scenario=LINEAR, overrides=ANALYTIC, max_episode_s=limit, threads=2, reward_fn=fn)
    v.reset(seed=30)
    ends = 0
    for a in actions:
        _, r, term, trunc, info = v.step(a)
        for i, e in enumerate(singles):
            _, ri, ti, tri, ii = e.step(a[i])
            assert r[i] == ri
            if ti or tri:
                ends += 1
                assert info["final_info"]["episode_return"][i] == pytest.approx(ii["episode_return"])
                e.reset()
            else:
                assert info["episode_return"][i] == pytest.approx(ii["episode_return"])
    assert ends >= 4
