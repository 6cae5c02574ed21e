"""Shared fixtures of the Python suite (run by ctest: tests/python, PYTHONPATH=build/python)."""

import os
import subprocess
import sys

import pytest

SOURCE_DIR = os.environ.get("RMPCATCH_SOURCE_DIR",
                            os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
SCENARIOS = os.path.join(SOURCE_DIR, "config", "scenarios")
EXAMPLES = os.path.join(SOURCE_DIR, "examples", "python")
# Fast, deterministic flights: the analytic detector (no rendering).
ANALYTIC = {"detector.kind": "analytic"}
# summary.json fields that measure wall-clock time, not the flight.
WALL_FIELDS = {"wall_time_s", "real_time_factor", "loop_wall_time_s", "mean_replan_us"}


def scenario(name):
    return os.path.join(SCENARIOS, name + ".yaml")


@pytest.fixture(scope="session")
def rmpcatch_exe():
    exe = os.environ.get("RMPCATCH_EXE", os.path.join(SOURCE_DIR, "build", "rmpcatch"))
    if not os.path.exists(exe):
        pytest.fail(f"the rmpcatch executable is not at {exe} (set RMPCATCH_EXE)")
    return exe


def run_cli(exe, *args, check=True):
    """`rmpcatch ARGS...` → CompletedProcess (text)."""
    r = subprocess.run([exe, *args], capture_output=True, text=True, timeout=300)
    if check and r.returncode != 0:
        raise AssertionError(f"rmpcatch {' '.join(args)} exited {r.returncode}: {r.stderr}")
    return r


def single_envs_rollout(make_env, n, seed, actions):
    """What VecCatchEnv must give: n envs from make_env(), env i seeded seed + i,
    reset() without a seed when done. Returns the first observations and, per
    step, per env (obs, reward, terminated, truncated, final obs or None, info)."""
    envs = [make_env() for _ in range(n)]
    obs = [e.reset(seed=seed + i)[0] for i, e in enumerate(envs)]
    rows = []
    for a in actions:
        step = []
        for i, e in enumerate(envs):
            o, r, term, trunc, info = e.step(a[i])
            final = o if (term or trunc) else None
            if term or trunc:
                o, _ = e.reset()
            step.append((o, r, term, trunc, final, info))
        rows.append(step)
    return obs, rows


def example_path(name):
    return os.path.join(EXAMPLES, name)


def import_example(name):
    """An example script as a module (examples/python is not a package)."""
    import importlib.util
    spec = importlib.util.spec_from_file_location(name[:-3], example_path(name))
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod
    spec.loader.exec_module(mod)
    return mod
