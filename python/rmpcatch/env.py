"""Gymnasium-style environments over the C++ flight (docs/PYTHON.md "Environment").

``CatchEnv``: one flight of a scenario flown by a set point that the agent sets
at the action rate: an acceleration (``action="acceleration"``) or body rates
and a collective thrust (``action="body_rate"``). ``VecCatchEnv``: N of them stepped at once on
C++ threads. Both work without gymnasium; when gymnasium is importable,
CatchEnv is a ``gymnasium.Env`` with ``gymnasium.spaces.Box`` spaces and is
registered as ``rmpcatch/Catch-v0``.

Observation, action and reward are computed in C++ (src/python/env.cpp); the
flight runs with the GIL released and never waits on Python.
"""

import math
import numbers
import os

import numpy as np

from . import _core
from ._sets import set_args

try:  # optional: only used when installed
    import gymnasium as _gym
    from gymnasium import spaces as _spaces
except ImportError:  # pragma: no cover - gymnasium is not a dependency
    _gym = None
    _spaces = None

__all__ = ["CatchEnv", "VecCatchEnv", "Box", "ACTIONS", "OBSERVATION_NAMES", "OBSERVATION_UNITS", "CAUGHT_BONUS", "FAILURE_PENALTY",
           "next_episode_seed"]

_LAYOUT = _core.observation_layout()
#: The observation vector's element names, in order (docs/PYTHON.md has the table).
OBSERVATION_NAMES = tuple(e[0] for e in _LAYOUT)
OBSERVATION_UNITS = tuple(e[1] for e in _LAYOUT)
CAUGHT_BONUS = _core.CAUGHT_BONUS
FAILURE_PENALTY = _core.FAILURE_PENALTY


def next_episode_seed(seed):
    """The seed of the episode after one flown with ``seed`` (reset() without a seed, auto-reset)."""
    return _core.next_episode_seed(_seed(seed, "next_episode_seed"))


class Box:
    """A box of float64 vectors (what CatchEnv needs of ``gymnasium.spaces.Box``).

    ``low``/``high`` may hold infinities. ``sample()`` draws uniformly in
    bounded dimensions, exponentially beyond a finite bound and normally where
    both are infinite, from a generator seeded by ``seed()`` (or the
    constructor's ``seed``).
    """

    def __init__(self, low, high, dtype=np.float64, seed=None):
        self.low = np.array(low, dtype=dtype)
        self.high = np.array(high, dtype=dtype)
        if self.low.shape != self.high.shape:
            raise ValueError("Box: low and high must have one shape")
        if np.any(self.low > self.high):
            raise ValueError("Box: low must not exceed high")
        self.shape = self.low.shape
        self.dtype = np.dtype(dtype)
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    @property
    def np_random(self):
        return self._rng

    def sample(self):
        lo, hi = self.low, self.high
        x = np.empty(self.shape, dtype=self.dtype)
        bounded = np.isfinite(lo) & np.isfinite(hi)
        below = np.isfinite(lo) & ~np.isfinite(hi)
        above = ~np.isfinite(lo) & np.isfinite(hi)
        free = ~np.isfinite(lo) & ~np.isfinite(hi)
        x[bounded] = self._rng.uniform(lo[bounded], hi[bounded])
        x[below] = lo[below] + self._rng.exponential(size=int(below.sum()))
        x[above] = hi[above] - self._rng.exponential(size=int(above.sum()))
        x[free] = self._rng.normal(size=int(free.sum()))
        return x

    def contains(self, x):
        try:
            a = np.asarray(x, dtype=self.dtype)
        except (TypeError, ValueError):
            return False
        return a.shape == self.shape and bool(np.all(a >= self.low) and np.all(a <= self.high))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.tolist()}, {self.high.tolist()}, {self.shape}, {self.dtype})"


def _box(low, high):
    if _spaces is not None:
        return _spaces.Box(low=np.asarray(low, np.float64), high=np.asarray(high, np.float64), dtype=np.float64)
    return Box(low, high)


#: The action types: the set point's layout for each (docs/PYTHON.md "Action space").
ACTIONS = ("acceleration", "body_rate")


def _sets(overrides, action_rate_hz, action):
    if not isinstance(action, str) or action not in ACTIONS:
        raise ValueError(f"action: must be 'acceleration' or 'body_rate', got {action!r}")
    if (isinstance(action_rate_hz, bool) or not isinstance(action_rate_hz, numbers.Real)
            or not math.isfinite(action_rate_hz) or action_rate_hz <= 0):
        raise ValueError(f"action_rate_hz: must be a number in (0, 1000] dividing the physics rate, got {action_rate_hz!r}")
    if overrides and "sim.planner_rate_hz" in overrides:
        raise ValueError("overrides: sim.planner_rate_hz is set by action_rate_hz (the pilot rate is the action rate)")
    return set_args(overrides) + [f"sim.planner_rate_hz={float(action_rate_hz)!r}"]


def _limit(max_episode_s):
    if max_episode_s is None:
        return 0.0
    if (isinstance(max_episode_s, bool) or not isinstance(max_episode_s, numbers.Real)
            or not math.isfinite(max_episode_s) or max_episode_s <= 0):
        raise ValueError(f"max_episode_s: must be a number > 0 (or None), got {max_episode_s!r}")
    return float(max_episode_s)


def _seed(seed, where, key="seed"):
    """The seed as YAML's scenario.seed is read (C++, one rule): the exact uint64, ConfigError or TypeError."""
    return _core.seed(seed, where, key)


def _spaces_of(core):
    # The box is the C++ pilot's (src/python/action_pilot.cpp), from the nominal envelope.
    action_space = _box(core.action_low, core.action_high)
    observation_space = _box([l[2] for l in _LAYOUT], [l[3] for l in _LAYOUT])
    return action_space, observation_space


_Base = _gym.Env if _gym is not None else object


class _CoreReadouts:
    """What CatchEnv and VecCatchEnv read from their C++ core alike."""

    @property
    def envelope(self):
        """The airframe's acceleration envelope the actions are clamped into (dict)."""
        return self._core.envelope

    @property
    def dt(self):
        """Simulated seconds per step (1 / action_rate_hz)."""
        return self._core.action_period_s


class CatchEnv(_CoreReadouts, _Base):
    """Catch the target: one flight per episode, an acceleration set point per step.

    scenario, overrides: as for rmpcatch.run (None: the embedded default).
    action_rate_hz: steps per simulated second; the pilot rate
    (sim.planner_rate_hz) is set to it, so it must divide the physics rate.
    action: "acceleration" (world-frame [ax, ay, az], m/s^2, no gravity) or
    "body_rate" ([p, q, r, thrust]: body rates in rad/s, body frame x forward,
    y left, z up, and the collective thrust per unit mass in m/s^2, g = hover
    when level), flown straight by the controller's rate loop. max_episode_s: an episode limit below the scenario's duration
    (None: the duration only). docs/PYTHON.md documents spaces and reward.
    """

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, scenario=None, overrides=None, action_rate_hz=50, action="acceleration", max_episode_s=None):
        sets = _sets(overrides, action_rate_hz, action)
        self._core = _core.Env(os.fspath(scenario) if scenario is not None else None, sets, _limit(max_episode_s), action)
        self.action = action
        self.action_space, self.observation_space = _spaces_of(self._core)
        self.action_rate_hz = float(action_rate_hz)
        self._seed = None

    @property
    def episode_limit_s(self):
        return self._core.episode_limit_s

    def reset(self, seed=None, options=None):
        """Start an episode; returns (observation, info).

        seed: the flight seed. None: the scenario's scenario.seed for the first
        episode, then next_episode_seed(previous seed).
        """
        if options:
            raise ValueError(f"options: CatchEnv.reset takes no options, got {options!r}")
        if seed is not None:
            s = _seed(seed, "CatchEnv.reset")
        elif self._seed is None:
            s = self._core.scenario_seed
        else:
            s = next_episode_seed(self._seed)
        result = self._core.reset(s)  # first: a BusyError (another thread inside) changes nothing here
        self._seed = s
        if _gym is not None:  # pragma: no cover - seeds gymnasium's np_random
            super().reset(seed=seed)
        return result

    def step(self, action):
        """Fly one action period; returns (obs, reward, terminated, truncated, info)."""
        return self._core.step(action)

    def render(self):
        return None

    def close(self):
        pass


class VecCatchEnv(_CoreReadouts):
    """N CatchEnvs stepped together on C++ threads (GIL released).

    ``reset(seed=None)`` -> (obs (n, 25), info); ``step(actions (n, 3))`` (``(n, 4)`` for
    ``action="body_rate"``) ->
    (obs, rewards, terminated, truncated, info) with info a dict of arrays.
    An env whose episode ends is reset at once with next_episode_seed(its
    seed): the returned observation is the new episode's first, the final one
    is in info["final_observation"][i] (info["final_info"][i], mask
    info["_final_observation"]), as in Gymnasium's vector envs.
    Env i with seed s + i gives the same episodes, bit for bit, as a CatchEnv
    reset with that seed, whatever ``threads``.
    """

    def __init__(self, n, scenario=None, overrides=None, action_rate_hz=50, action="acceleration", max_episode_s=None,
                 threads=None):
        if isinstance(n, bool) or not isinstance(n, numbers.Integral) or n < 1:
            raise ValueError(f"n: must be an integer >= 1, got {n!r}")
        if threads is None:
            threads = min(int(n), os.cpu_count() or 1)
        if isinstance(threads, bool) or not isinstance(threads, numbers.Integral) or not 1 <= threads <= 256:
            raise ValueError(f"threads: must be an integer in [1, 256], got {threads!r}")
        sets = _sets(overrides, action_rate_hz, action)
        self._core = _core.VecEnv(int(n), int(threads), os.fspath(scenario) if scenario is not None else None, sets,
                                  _limit(max_episode_s), action)
        self.action = action
        self.num_envs = int(n)
        self.threads = self._core.threads
        self.single_action_space, self.single_observation_space = _spaces_of(self._core)
        a, o = self.single_action_space, self.single_observation_space
        self.action_space = _box(np.tile(a.low, (n, 1)), np.tile(a.high, (n, 1)))
        self.observation_space = _box(np.tile(o.low, (n, 1)), np.tile(o.high, (n, 1)))
        self.action_rate_hz = float(action_rate_hz)

    def reset(self, seed=None, options=None):
        """Reset every env: env i with seed + i (None: scenario.seed + i), or a list of n seeds."""
        if options:
            raise ValueError(f"options: VecCatchEnv.reset takes no options, got {options!r}")
        if seed is None:
            seeds = [(self._core.scenario_seed + i) % 2**64 for i in range(self.num_envs)]
        elif isinstance(seed, (list, tuple, np.ndarray)):
            seeds = [_seed(s, "VecCatchEnv.reset", f"seed[{i}]") for i, s in enumerate(seed)]
            if len(seeds) != self.num_envs:
                raise ValueError(f"seed: expected {self.num_envs} seeds, got {len(seeds)}")
        else:
            s = _seed(seed, "VecCatchEnv.reset")
            seeds = [(s + i) % 2**64 for i in range(self.num_envs)]
        return self._core.reset(seeds)

    def sample_actions(self):
        """Random actions of shape (n, 3), (n, 4) for body_rate (action_space.sample())."""
        return self.action_space.sample()

    def step(self, actions):
        return self._core.step(actions)

    def close(self):
        pass


if _gym is not None:  # pragma: no cover - gymnasium is not installed here
    try:
        _gym.register(id="rmpcatch/Catch-v0", entry_point="rmpcatch.env:CatchEnv")
    except Exception:  # already registered (module reloaded)
        pass
