"""One CatchEnv, VecCatchEnv or Flight used by two calls at once: the second raises
rmpcatch.BusyError and changes nothing; the interpreter survives.

Each case runs in a fresh interpreter (concurrency_cases.py): an unguarded
object corrupts its heap or crashes, which must fail the test, not pytest.
"""

import os
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))


def run_case(name):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in (HERE, env.get("PYTHONPATH", "")) if p)
    r = subprocess.run([sys.executable, os.path.join(HERE, "concurrency_cases.py"), name], capture_output=True,
                       text=True, timeout=600, env=env)
    assert r.returncode == 0, f"exit {r.returncode}\n{r.stdout}\n{r.stderr}"
    last = r.stdout.strip().splitlines()[-1]
    assert last.startswith("OK"), r.stdout
    return last


def test_busy_error_is_a_runtime_error():
    import rmpcatch
    assert issubclass(rmpcatch.BusyError, RuntimeError)


def test_a_flight_called_from_a_second_thread_while_inside_run_raises_busy_error_and_is_unchanged():
    run_case("flight_second_thread")


def test_a_pilot_that_steps_or_resets_its_own_flight_from_plan_raises_busy_error():
    run_case("flight_reentrant")


def test_a_catch_env_called_from_a_second_thread_while_inside_step_raises_busy_error_and_is_unchanged():
    run_case("env_second_thread")


def test_a_vec_catch_env_called_from_a_second_thread_while_inside_step_raises_busy_error_and_is_unchanged():
    run_case("vec_second_thread")


@pytest.mark.parametrize("what", ["env", "vec", "flight"])
def test_two_threads_hammering_one_object_only_succeed_or_raise_busy_error(what):
    run_case("hammer_" + what)
