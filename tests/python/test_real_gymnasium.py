"""The environments under the real gymnasium, when it is importable.

gymnasium is not a Debian bookworm package, so this module is skipped by the
suite here; a developer with gymnasium >= 1.1 on the path runs it, e.g. a
source checkout of it with Debian's python3-cloudpickle and
python3-typing-extensions (docs/PYTHON.md "Tests"):

    PYTHONPATH=/path/to/Gymnasium:build/python /usr/bin/python3 -m pytest -q tests/python/test_real_gymnasium.py

It checks what the stand-in (test_gymnasium_path.py) and the documentation
contract (test_vector_contract.py) cannot: gymnasium's own env checker on
CatchEnv, and VecCatchEnv against gymnasium's SyncVectorEnv of CatchEnvs in
same-step mode, every returned value and info entry (dtype included).
"""

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")
vector = pytest.importorskip("gymnasium.vector")
if not hasattr(vector, "AutoresetMode"):  # gymnasium < 1.1
    pytest.skip("gymnasium without vector.AutoresetMode", allow_module_level=True)

from gymnasium.utils.env_checker import check_env  # noqa: E402

import rmpcatch.env as E  # noqa: E402
from conftest import ANALYTIC, scenario  # noqa: E402

LINEAR = scenario("catch_linear_2ms")


def deep_equal(a, b, path=""):
    assert set(a) == set(b), (path, set(a) ^ set(b))
    for k in a:
        x, y = a[k], b[k]
        if isinstance(x, dict):
            deep_equal(x, y, f"{path}{k}.")
        elif x.dtype == object:
            for u, w in zip(x, y):
                assert (u is None and w is None) or np.array_equal(u, w), (path + k, u, w)
        else:
            assert x.dtype == y.dtype and np.array_equal(x, y), (path + k, x, y)


def test_catchenv_passes_gymnasiums_env_checker():
    env = E.CatchEnv(LINEAR, overrides=ANALYTIC)
    assert isinstance(env, gym.Env)
    check_env(env, skip_render_check=True)


@pytest.mark.parametrize("action", ["acceleration", "body_rate"])
def test_vecenv_equals_gymnasiums_same_step_sync_vector_env(action):
    n, limit = 3, 0.3
    v = E.VecCatchEnv(n, scenario=LINEAR, overrides=ANALYTIC, max_episode_s=limit, threads=2, action=action)
    assert isinstance(v, vector.VectorEnv) and v.metadata["autoreset_mode"] is vector.AutoresetMode.SAME_STEP
    ref = vector.SyncVectorEnv([lambda: E.CatchEnv(LINEAR, overrides=ANALYTIC, max_episode_s=limit, action=action)
                                for _ in range(n)], autoreset_mode=vector.AutoresetMode.SAME_STEP)
    (o1, i1), (o2, i2) = v.reset(seed=77), ref.reset(seed=77)
    assert np.array_equal(o1, o2)
    deep_equal(i1, i2)
    ends = 0
    for _ in range(60):
        a = v.sample_actions()
        got, want = v.step(a), ref.step(a)
        for x, y in zip(got[:4], want[:4]):
            assert np.array_equal(x, y)
        deep_equal(got[4], want[4])
        ends += int(got[4].get("_final_obs", np.zeros(n, bool)).sum())
    assert ends >= 2 * n


def test_vector_wrappers_run_on_vecenv():
    v = E.VecCatchEnv(2, scenario=LINEAR, overrides=ANALYTIC, max_episode_s=0.2, threads=1)
    w = gym.wrappers.vector.RecordEpisodeStatistics(gym.wrappers.vector.ClipAction(v))
    w.reset(seed=1)
    episodes = 0
    for _ in range(30):
        *_, info = w.step(np.full((2, 3), 100.0))
        if "episode" in info:
            episodes += int(info["_episode"].sum())
    assert episodes == 2 * 3  # 30 steps of 10-step episodes in 2 envs
    w.close()
    assert v.closed
