"""Cases of test_threads.py, each run in its own interpreter (python concurrency_cases.py CASE),
so that an unguarded object that corrupts its heap fails the test instead of killing pytest.

A case prints "OK ..." on its last line and exits 0, or raises (exit 1) / dies (a signal).
"""

import sys
import threading
import time

import numpy as np

import rmpcatch
from conftest import ANALYTIC, WALL_FIELDS, scenario
from rmpcatch.env import CatchEnv, VecCatchEnv

WAIT_S = 120  # generous: a loaded machine; nothing here waits this long when it works


def busy(call, message):
    """call() must raise BusyError with exactly `message`."""
    try:
        call()
    except rmpcatch.BusyError as e:
        assert str(e) == message, (str(e), message)
        assert isinstance(e, RuntimeError)
        return
    raise AssertionError(f"no BusyError: {message}")


def other_thread(obj, op, inside):
    return (f"{obj}.{op}: the {obj} is in use by another thread ({inside}); one {obj} serves one thread at a time: "
            f"give each thread its own")


def in_thread(target):
    errors = []

    def body():
        try:
            target()
        except BaseException as e:  # reported by join()
            errors.append(e)

    t = threading.Thread(target=body)
    t.start()

    def join():
        t.join(WAIT_S)
        assert not t.is_alive(), "the thread did not finish"
        if errors:
            raise errors[0]
    return join


class BlockingPilot:
    """A set point pilot whose plan() call number `block_at` waits for `go`: the
    flight is then certainly inside run() while the test calls it."""

    uses_camera = False

    def __init__(self, block_at):
        self.calls, self.block_at = 0, block_at
        self.inside, self.go = threading.Event(), threading.Event()

    def plan(self, t, carrier, detection, estimate):
        self.calls += 1
        if self.calls == self.block_at:
            self.inside.set()
            assert self.go.wait(WAIT_S)
        return [0.0, 0.0, 0.5]


def flight_args():
    return dict(scenario=scenario("hover"), seed=5, overrides={**ANALYTIC, "scenario.duration_s": 1.0})


def no_wall(summary):
    return {k: v for k, v in summary.items() if k not in WALL_FIELDS}


def case_flight_second_thread():
    pilot = BlockingPilot(block_at=5)
    f = rmpcatch.Flight(**flight_args(), pilot=pilot)
    join = in_thread(f.run)
    assert pilot.inside.wait(WAIT_S)
    try:  # a failure here must not leave the other thread waiting
        for op, call in [("step", f.step), ("reset", f.reset), ("run", f.run), ("summary", f.summary),
                         ("time_s", lambda: f.time_s), ("seed", lambda: f.seed), ("carrier", lambda: f.carrier),
                         ("estimate", lambda: f.estimate), ("outcome", lambda: f.outcome)]:
            busy(call, other_thread("Flight", op, "run"))
    finally:
        pilot.go.set()
    join()
    ref = rmpcatch.Flight(**flight_args(), pilot=BlockingPilot(block_at=-1))
    ref.run()
    assert f.ended and f.time_s == ref.time_s
    assert no_wall(f.summary()) == no_wall(ref.summary())  # the refused calls changed nothing
    f.reset()  # free again
    print("OK flight refused 9 calls from a second thread")


def case_flight_reentrant():
    class SelfStepping(BlockingPilot):
        def plan(self, t, carrier, detection, estimate):
            self.calls += 1
            if self.calls == 3:
                self.read_time = self.flight.time_s  # reading its own flight from plan() is allowed
                for call in (self.flight.step, self.flight.reset):
                    try:
                        call()
                    except rmpcatch.BusyError as e:
                        self.errors.append(str(e))
            return [0.0, 0.0, 0.5]

    pilot = SelfStepping(block_at=-1)
    pilot.errors = []
    f = rmpcatch.Flight(**flight_args(), pilot=pilot)
    pilot.flight = f
    f.run()
    tail = "on this thread (called from inside it, e.g. from the pilot's plan())"
    assert pilot.errors == [f"Flight.step: the Flight is in use by its own run {tail}",
                            f"Flight.reset: the Flight is in use by its own run {tail}"], pilot.errors
    assert pilot.read_time > 0
    ref = rmpcatch.Flight(**flight_args(), pilot=BlockingPilot(block_at=-1))
    ref.run()
    assert no_wall(f.summary()) == no_wall(ref.summary())
    print("OK a pilot stepping its own flight was refused")


class SlowAction:
    """An action whose conversion (numpy's __array__) waits for `go`: the env is then
    certainly inside step() while the test calls it."""

    def __init__(self, value):
        self.value = np.array(value, dtype=np.float64)
        self.inside, self.go = threading.Event(), threading.Event()

    def __array__(self, dtype=None, copy=None):
        self.inside.set()
        assert self.go.wait(WAIT_S)
        return self.value if dtype is None else self.value.astype(dtype)


def env_kwargs():
    return dict(scenario=scenario("catch_linear_2ms"), overrides=dict(ANALYTIC))


def case_env_second_thread():
    env, ref = CatchEnv(**env_kwargs()), CatchEnv(**env_kwargs())
    env.reset(seed=4)
    ref.reset(seed=4)
    a = [0.5, -0.2, 1.0]
    slow = SlowAction(a)
    result = []
    join = in_thread(lambda: result.append(env.step(slow)))
    assert slow.inside.wait(WAIT_S)
    try:  # a failure here must not leave the other thread waiting
        msg = lambda op: other_thread("CatchEnv", op, "step")
        busy(lambda: env.step(a), msg("step"))
        busy(lambda: env.reset(seed=9), msg("reset"))
        busy(lambda: env.envelope, msg("envelope"))
        for prop in ("seed", "time_s", "done"):  # the core's read-outs
            busy(lambda: getattr(env._core, prop), msg(prop))
    finally:
        slow.go.set()
    join()
    want = ref.step(a)
    np.testing.assert_array_equal(result[0][0], want[0])
    assert result[0][1:4] == want[1:4]
    for _ in range(20):  # and on, step for step: the refused calls changed nothing
        got, want = env.step(a), ref.step(a)
        np.testing.assert_array_equal(got[0], want[0])
        assert got[1] == want[1]
        if got[2] or got[3]:
            break
    assert env.reset()[1]["seed"] == ref.reset()[1]["seed"]  # the env's own seed sequence too
    print("OK CatchEnv refused 6 calls from a second thread")


def case_vec_second_thread():
    v, ref = VecCatchEnv(2, threads=2, **env_kwargs()), VecCatchEnv(2, threads=2, **env_kwargs())
    v.reset(seed=4)
    ref.reset(seed=4)
    a = np.array([[0.5, -0.2, 1.0], [0.0, 0.3, 0.8]])
    slow = SlowAction(a)
    result = []
    join = in_thread(lambda: result.append(v.step(slow)))
    assert slow.inside.wait(WAIT_S)
    try:  # a failure here must not leave the other thread waiting
        msg = lambda op: other_thread("VecCatchEnv", op, "step")
        busy(lambda: v.step(a), msg("step"))
        busy(lambda: v.reset(seed=9), msg("reset"))
        busy(lambda: v.envelope, msg("envelope"))
    finally:
        slow.go.set()
    join()
    want = ref.step(a)
    for got, exp in zip(result[0][:4], want[:4]):
        np.testing.assert_array_equal(got, exp)
    for _ in range(20):
        got, exp = v.step(a), ref.step(a)
        np.testing.assert_array_equal(got[0], exp[0])
        np.testing.assert_array_equal(got[1], exp[1])
    print("OK VecCatchEnv refused 3 calls from a second thread")


def hammer(make, call, free_errors, seconds=60.0, want_busy=20):
    """Two threads call call(obj, k) on one object until `want_busy` calls were
    refused (or `seconds` passed). Every call must succeed, raise BusyError or
    raise one of `free_errors` (the object's own state rules, e.g. step() after
    the end). Returns the counts."""
    obj = make()
    counts = {"ok": 0, "busy": 0, "state": 0}
    lock = threading.Lock()
    stop = threading.Event()
    barrier = threading.Barrier(2)
    bad = []

    def worker(w):
        barrier.wait(WAIT_S)
        k = 0
        while not stop.is_set():
            k += 1
            try:
                call(obj, w, k)
                kind = "ok"
            except rmpcatch.BusyError as e:
                kind = "busy"
                if " is in use by another thread (" not in str(e):
                    bad.append(str(e))
            except free_errors:
                kind = "state"
            except BaseException as e:
                bad.append(repr(e))
                kind = "state"
            with lock:
                counts[kind] += 1
                if counts["busy"] >= want_busy and counts["ok"] >= want_busy:
                    stop.set()

    joins = [in_thread(lambda w=w: worker(w)) for w in range(2)]
    stop.wait(seconds)
    stop.set()
    for j in joins:
        j()
    assert not bad, bad[:3]
    assert counts["busy"] >= 1 and counts["ok"] >= 1, counts
    return counts


def case_hammer_env():
    def call(env, w, k):
        if w == 1 and k % 7 == 0:
            env.reset()
        else:
            env.step([0.3, 0.1, 0.5])  # after the end: ValueError, call reset()

    def make():
        env = CatchEnv(**env_kwargs(), action_rate_hz=5)  # 200 physics ticks a step: mostly without the GIL
        env.reset(seed=1)
        return env

    counts = hammer(make, call, (ValueError,))
    print("OK", counts)


def case_hammer_vec():
    def call(v, w, k):
        if w == 1 and k % 7 == 0:
            v.reset(seed=k)
        else:
            v.step(np.full((3, 3), 0.4))

    def make():
        v = VecCatchEnv(3, threads=2, **env_kwargs(), action_rate_hz=5)
        v.reset(seed=1)
        return v

    counts = hammer(make, call, ())
    print("OK", counts)


def case_hammer_flight():
    def call(f, w, k):
        if w == 0:
            f.reset(seed=k)
            f.run()
        else:
            f.step()
            _ = f.time_s

    def make():
        return rmpcatch.Flight(scenario("hover"), overrides={**ANALYTIC, "scenario.duration_s": 0.5})

    counts = hammer(make, call, ())
    print("OK", counts)


if __name__ == "__main__":
    globals()["case_" + sys.argv[1]]()
