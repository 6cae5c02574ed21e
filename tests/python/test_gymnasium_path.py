"""CatchEnv's gymnasium path (python/rmpcatch/env.py), which runs only when
gymnasium is importable. gymnasium is not a Debian bookworm package, so the
test puts a stand-in package first on the path of a fresh interpreter: the
few names env.py uses (gymnasium.Env with reset(seed=...), gymnasium.register,
gymnasium.spaces.Box, gymnasium.vector.VectorEnv and AutoresetMode), each
recording how it was called. It checks that env.py takes that path (base
classes, space type, registration, reset seeding the base, the autoreset mode
being gymnasium's enum) and that the env still flies the same as without
gymnasium. It does not check the real gymnasium's own behaviour (its env
checker, wrappers); tests/python/test_vector_contract.py checks the vector
contract as Gymnasium 1.x documents it."""

import json
import os
import subprocess
import sys
import textwrap

STAND_IN = {
    "__init__.py": textwrap.dedent("""
        from . import vector

        REGISTERED = []

        def register(id, entry_point, **kwargs):
            REGISTERED.append((id, entry_point))

        class Env:
            reset_seeds = []

            def reset(self, *, seed=None, options=None):
                Env.reset_seeds.append(seed)
                return None
        """),
    "vector.py": textwrap.dedent("""
        from enum import Enum

        class AutoresetMode(Enum):
            NEXT_STEP = "NextStep"
            SAME_STEP = "SameStep"
            DISABLED = "Disabled"

        class VectorEnv:
            metadata = {}
            closed = False

            def close(self, **kwargs):
                if self.closed:
                    return
                self.close_extras(**kwargs)
                self.closed = True

            def close_extras(self, **kwargs):
                pass
        """),
    "spaces.py": textwrap.dedent("""
        import numpy as np

        class Box:
            def __init__(self, low, high, dtype=np.float32):
                self.low = np.asarray(low, dtype)
                self.high = np.asarray(high, dtype)
                self.shape = self.low.shape
                self.dtype = np.dtype(dtype)

            def contains(self, x):
                x = np.asarray(x)
                return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))
        """),
}

PROBE = textwrap.dedent("""
    import json, sys
    import numpy as np
    try:
        import gymnasium
    except ImportError:
        gymnasium = None
    from rmpcatch import env as E

    def flight(env):
        obs, _ = env.reset(seed=1234)
        rows = [obs.tolist()]
        for _ in range(20):
            obs, r, term, trunc, info = env.step(np.array([0.5, -0.2, 0.3]))
            rows.append(obs.tolist() + [r])
        return rows

    env = E.CatchEnv(overrides={"detector.kind": "analytic"})
    vec = E.VecCatchEnv(2, overrides={"detector.kind": "analytic"}, threads=1)
    vec.reset(seed=1)
    vec.close()
    out = {
        "is_vector_env": gymnasium is not None and isinstance(vec, gymnasium.vector.VectorEnv),
        "autoreset_is_gym_enum": gymnasium is not None and vec.metadata["autoreset_mode"] is gymnasium.vector.AutoresetMode.SAME_STEP,
        "vec_closed": vec.closed,
        "gym": E._gym is not None,
        "is_gym_env": gymnasium is not None and isinstance(env, gymnasium.Env),
        "registered": gymnasium.REGISTERED if gymnasium else [],
        "action_box": type(env.action_space).__module__ + "." + type(env.action_space).__name__,
        "obs_box": type(env.observation_space).__module__ + "." + type(env.observation_space).__name__,
        "action_shape": list(env.action_space.shape),
        "flight": flight(env),
        "reset_seeds": gymnasium.Env.reset_seeds if gymnasium else [],
    }
    out["obs_in_space"] = bool(env.observation_space.contains(np.asarray(out["flight"][-1][:-1])))
    json.dump(out, sys.stdout)
    """)


def _probe(pythonpath):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(pythonpath + _build_path()))
    r = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, env=env, timeout=300)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def _build_path():
    return [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]


def _package(folder, files):
    """A `gymnasium` package of `files` (name -> text) in folder; returns folder."""
    (folder / "gymnasium").mkdir(parents=True)
    for name, text in files.items():
        (folder / "gymnasium" / name).write_text(text)
    return str(folder)


def test_with_gymnasium_catchenv_is_a_registered_gymnasium_env_with_box_spaces(tmp_path):
    got = _probe([_package(tmp_path, STAND_IN)])
    assert got["gym"] is True
    assert got["is_gym_env"] is True
    assert got["is_vector_env"] is True and got["autoreset_is_gym_enum"] is True and got["vec_closed"] is True
    assert got["registered"] == [["rmpcatch/Catch-v0", "rmpcatch.env:CatchEnv"]]
    assert got["action_box"] == "gymnasium.spaces.Box"
    assert got["obs_box"] == "gymnasium.spaces.Box"
    assert got["action_shape"] == [3]
    assert got["reset_seeds"] == [1234]  # reset(seed=...) seeds the base class's np_random
    assert got["obs_in_space"] is True


def test_the_gymnasium_path_flies_the_same_as_without_it(tmp_path):
    """Stand-in present or absent, the same seed and actions give the same observations and rewards."""
    with_gym = _probe([_package(tmp_path / "with", STAND_IN)])
    # Without: a package that fails to import, as a missing gymnasium does.
    without = _probe([_package(tmp_path / "none", {"__init__.py": "raise ImportError('no gymnasium here')\n"})])
    assert without["gym"] is False
    assert without["action_box"] == "rmpcatch.env.Box"
    assert with_gym["flight"] == without["flight"]
