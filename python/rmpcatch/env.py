"""Gymnasium-style environments over the C++ flight (docs/PYTHON.md "Environment").

``CatchEnv``: one flight of a scenario flown by a set point that the agent sets
at the action rate: an acceleration (``action="acceleration"``) or body rates
and a collective thrust (``action="body_rate"``). ``VecCatchEnv``: N of them stepped at once on
C++ threads. Both work without gymnasium; when gymnasium is importable,
CatchEnv is a ``gymnasium.Env`` with ``gymnasium.spaces.Box`` spaces and is
registered as ``rmpcatch/Catch-v0``.

Observation, action and reward are computed in C++ (src/python/env.cpp); the
flight runs with the GIL released and never waits on Python. VecCatchEnv
follows Gymnasium 1.x's vector conventions (same-step auto-reset, final_obs,
final_info, reset_mask).
"""

import enum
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

__all__ = ["CatchEnv", "VecCatchEnv", "Box", "ACTIONS", "REWARDS", "REWARD_TERMS", "CATCH_REWARD", "OBSERVATION_NAMES",
           "OBSERVATION_UNITS", "CAUGHT_BONUS", "FAILURE_PENALTY", "AutoresetMode", "ClosedEnvError", "next_episode_seed"]

_LAYOUT = _core.observation_layout()
#: The observation vector's element names, in order (docs/PYTHON.md has the table).
OBSERVATION_NAMES = tuple(e[0] for e in _LAYOUT)
OBSERVATION_UNITS = tuple(e[1] for e in _LAYOUT)
#: The "distance" reward's terminal rewards (+100 caught, -100 failed).
CAUGHT_BONUS = _core.CAUGHT_BONUS
FAILURE_PENALTY = _core.FAILURE_PENALTY
#: The named rewards (docs/PYTHON.md "Reward"): "catch" (the default) and "distance" (the first one).
REWARDS = ("catch", "distance")
#: The names of info["reward_terms"]; the reward is their sum.
REWARD_TERMS = tuple(_core.REWARD_TERMS)
#: The "catch" reward's weights (docs/PYTHON.md "Reward").
CATCH_REWARD = dict(_core.CATCH_REWARD)

if _gym is not None and hasattr(getattr(_gym, "vector", None), "AutoresetMode"):
    AutoresetMode = _gym.vector.AutoresetMode
else:
    class AutoresetMode(enum.Enum):
        """Gymnasium 1.x's gymnasium.vector.AutoresetMode (the same names and values), for use without gymnasium."""
        NEXT_STEP = "NextStep"
        SAME_STEP = "SameStep"
        DISABLED = "Disabled"


class ClosedEnvError(RuntimeError):
    """step() or reset() of an env after its close()."""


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


class Dict:
    """A dict of spaces (what the image observation needs of ``gymnasium.spaces.Dict``): ``spaces``, ``[key]``, ``sample()``, ``contains()``."""

    def __init__(self, spaces):
        self.spaces = dict(spaces)

    def __getitem__(self, key):
        return self.spaces[key]

    def keys(self):
        return self.spaces.keys()

    def seed(self, seed=None):
        for i, space in enumerate(self.spaces.values()):
            space.seed(None if seed is None else seed + i)
        return [seed]

    def sample(self):
        return {k: space.sample() for k, space in self.spaces.items()}

    def contains(self, x):
        return isinstance(x, dict) and x.keys() == self.spaces.keys() and all(
            space.contains(x[k]) for k, space in self.spaces.items())

    __contains__ = contains

    def __repr__(self):
        return "Dict(" + ", ".join(f"{k!r}: {v!r}" for k, v in self.spaces.items()) + ")"


def _image_space(size):
    shape = (size, size, 3)
    if _spaces is not None:
        return _spaces.Box(low=0, high=255, shape=shape, dtype=np.uint8)
    return Box(np.zeros(shape), np.full(shape, 255.0), dtype=np.uint8)


def _dict_space(spaces):
    return _spaces.Dict(spaces) if _spaces is not None else Dict(spaces)


#: render()'s views: the chase video's third-person view, the upward camera (with the camera video's overlay).
RENDER_VIEWS = ("chase", "camera")
#: render()'s default (width, height) per view.
RENDER_SIZES = {"chase": (480, 270), "camera": (320, 240)}


def _render_args(render_mode, render_view, render_size, image_observation):
    if render_mode is not None and render_mode != "rgb_array":
        raise ValueError(f"render_mode: must be None or 'rgb_array', got {render_mode!r}")
    if not isinstance(render_view, str) or render_view not in RENDER_VIEWS:
        raise ValueError(f"render_view: must be 'chase' or 'camera', got {render_view!r}")
    if render_size is None:
        size = RENDER_SIZES[render_view]
    else:
        try:
            size = tuple(render_size)
        except TypeError:
            size = ()
        if len(size) != 2 or not all(isinstance(v, (int, np.integer)) and not isinstance(v, bool) and 16 <= v <= 2048
                                     for v in size):
            raise ValueError(f"render_size: must be (width, height), integers in [16, 2048], got {render_size!r}")
        size = (int(size[0]), int(size[1]))
    if image_observation is not None and (isinstance(image_observation, bool) or
                                          not isinstance(image_observation, (int, np.integer)) or
                                          not 8 <= image_observation <= 256):
        raise ValueError(f"image_observation: must be None or the image's side in pixels, an integer in [8, 256], "
                         f"got {image_observation!r}")
    return size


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


def _reward_args(reward, reward_fn, normalize_actions):
    if not isinstance(reward, str) or reward not in REWARDS:
        raise ValueError(f"reward: must be 'catch' or 'distance' (or pass reward_fn=), got {reward!r}")
    if reward_fn is not None and not callable(reward_fn):
        raise TypeError(f"reward_fn: expected a callable reward_fn(obs, info) -> float, or None, got {reward_fn!r}")
    if not isinstance(normalize_actions, bool):
        raise TypeError(f"normalize_actions: expected True or False, got {normalize_actions!r}")


def _set_option(value, where):
    """options["set"] as --set arguments (the keys are checked by the C++ loader)."""
    if not isinstance(value, dict):
        raise TypeError(f"{where}: expected a dict {{dotted key: value}}, got {value!r}")
    if "sim.planner_rate_hz" in value:
        raise ValueError(f"{where}: sim.planner_rate_hz is set by action_rate_hz when the env is made")
    return set_args(value)


def _options(options, allowed, where):
    if options is None:
        return {}
    if not isinstance(options, dict):
        raise TypeError(f"options: expected a dict or None, got {options!r}")
    unknown = [k for k in options if k not in allowed]
    if unknown:
        raise ValueError(f"options: {where} takes {', '.join(repr(a) for a in allowed)}, got {unknown[0]!r}")
    return options


def _reward_of(value, where):
    if isinstance(value, bool) or not isinstance(value, numbers.Real) or not math.isfinite(value):
        raise TypeError(f"reward_fn: must return a finite number{where}, got {value!r}")
    return float(value)


def _spaces_of(core, normalized=False):
    # The box is the C++ pilot's (src/python/action_pilot.cpp), from the nominal envelope.
    if normalized:
        m = len(core.action_low)
        action_space = _box(-np.ones(m), np.ones(m))
    else:
        action_space = _box(core.action_low, core.action_high)
    observation_space = _box([l[2] for l in _LAYOUT], [l[3] for l in _LAYOUT])
    return action_space, observation_space


_Base = _gym.Env if _gym is not None else object
_VecBase = _gym.vector.VectorEnv if _gym is not None and hasattr(getattr(_gym, "vector", None), "VectorEnv") else object


def _rebuild(cls, args):
    return cls(**args)


class _CoreReadouts:
    """What CatchEnv and VecCatchEnv read from their C++ core alike, their close() and pickling."""

    _c = None
    closed = False

    @property
    def _core(self):
        c = self._c
        if c is None:
            raise ClosedEnvError(f"{type(self).__name__}: the env is closed (close() was called); make a new one")
        return c

    def _closed_error(self, what):
        return ClosedEnvError(f"{type(self).__name__}.{what}: the env is closed (close() was called); make a new one")

    def close(self, **kwargs):
        """Frees the flights (and VecCatchEnv's threads); step() and reset() then raise ClosedEnvError. Idempotent."""
        self._c = None
        self.closed = True

    def __reduce__(self):
        # A flight's state cannot be serialised: an env is pickled (or copied) as
        # its constructor's arguments, which is exact only before its first reset.
        if self.closed:
            raise TypeError(f"{type(self).__name__}: a closed env cannot be pickled or copied")
        if self._started():
            raise TypeError(f"{type(self).__name__}: an env that has been reset cannot be pickled or copied (the "
                            "flight's state is not serialisable); pickle or copy it before its first reset(), or "
                            "make a new one with the same arguments")
        return (_rebuild, (type(self), self._args))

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
    (None: the duration only). reward: "catch" (the default: progress, distance
    and tracking terms, a catch bonus and a failure penalty that grow with the
    time left, so giving up never beats following) or "distance" (the first
    reward); reward_fn(obs, info) -> float replaces it; info["reward_terms"]
    has the named reward's terms. normalize_actions: actions in [-1, 1] mapped
    onto the action box. render_mode: None or "rgb_array" (render() returns
    the picture of render_view, "chase" or "camera", at render_size (width,
    height) as an (height, width, 3) uint8 array). image_observation: None, or
    a size S: observations are then {"state": the vector, "image": the upward
    camera, (S, S, 3) uint8, from a small renderer of its own (2S x 2S
    box-filtered, coarse tessellation, the sky painted on the CPU from the
    skybox texture)}; image_sky=False leaves the sky black in it. docs/PYTHON.md documents spaces,
    reward and pixels.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(self, scenario=None, overrides=None, action_rate_hz=50, action="acceleration", max_episode_s=None,
                 reward="catch", reward_fn=None, normalize_actions=False, render_mode=None, render_view="chase",
                 render_size=None, image_observation=None, image_sky=True):
        sets = _sets(overrides, action_rate_hz, action)
        if not isinstance(image_sky, (bool, np.bool_)):
            raise ValueError(f"image_sky: must be True (the sky painted) or False (the sky left black), "
                             f"got {image_sky!r}")
        _reward_args(reward, reward_fn, normalize_actions)
        self.render_size = _render_args(render_mode, render_view, render_size, image_observation)
        self._args = dict(scenario=scenario, overrides=overrides, action_rate_hz=action_rate_hz, action=action,
                          max_episode_s=max_episode_s, reward=reward, reward_fn=reward_fn,
                          normalize_actions=normalize_actions, render_mode=render_mode, render_view=render_view,
                          render_size=render_size, image_observation=image_observation, image_sky=bool(image_sky))
        self._c = _core.Env(os.fspath(scenario) if scenario is not None else None, sets, _limit(max_episode_s), action,
                            reward, normalize_actions)
        self.render_mode = render_mode
        self.render_view = render_view
        self.image_observation = None if image_observation is None else int(image_observation)
        self.image_sky = bool(image_sky)
        if self.image_observation is not None:
            self._c.set_image_observation(self.image_observation, self.image_sky)
        self.action = action
        self.reward = reward
        self.reward_fn = reward_fn
        self.normalize_actions = normalize_actions
        self.action_space, self.observation_space = _spaces_of(self._c, normalize_actions)
        if self.image_observation is not None:
            self.observation_space = _dict_space({"state": self.observation_space,
                                                  "image": _image_space(self.image_observation)})
        self.action_rate_hz = float(action_rate_hz)
        self._seed = None
        self._fn_return = 0.0

    def _obs(self, result):
        if self.image_observation is None:
            return result
        return ({"state": result[0], "image": self._c.image},) + tuple(result[1:])

    def _started(self):
        return self._c is not None and self._c.started

    @property
    def episode_limit_s(self):
        return self._core.episode_limit_s

    def reset(self, seed=None, options=None):
        """Start an episode; returns (observation, info).

        seed: the flight seed. None: the scenario's scenario.seed for the first
        episode, then next_episode_seed(previous seed).
        options: {"set": {dotted key: value}}: scenario keys for this episode and
        the next ones (until a reset with another "set"; {} returns to the
        constructor's configuration).
        """
        c = self._c
        if c is None:
            raise self._closed_error("reset")
        opts = _options(options, ("set",), "CatchEnv.reset")
        sets = _set_option(opts["set"], "options['set']") if "set" in opts else None
        if seed is not None:
            s = _seed(seed, "CatchEnv.reset")
        elif self._seed is None:
            s = c.scenario_seed
        else:
            s = next_episode_seed(self._seed)
        result = self._obs(c.reset(s, sets))  # first: a BusyError (another thread inside) changes nothing here
        self._seed = s
        self._fn_return = 0.0
        if _gym is not None:  # pragma: no cover - seeds gymnasium's np_random
            super().reset(seed=seed)
        return result

    def step(self, action):
        """Fly one action period; returns (obs, reward, terminated, truncated, info)."""
        c = self._c
        if c is None:
            raise self._closed_error("step")
        if self.reward_fn is None:
            return self._obs(c.step(action))
        obs, _, term, trunc, info = self._obs(c.step(action))
        r = _reward_of(self.reward_fn(obs, info), "")
        self._fn_return += r
        info["episode_return"] = self._fn_return
        return obs, r, term, trunc, info

    def render(self):
        """None without render_mode; with "rgb_array", the picture of render_view now, (height, width, 3) uint8."""
        if self.render_mode is None:
            return None
        c = self._c
        if c is None:
            raise self._closed_error("render")
        width, height = self.render_size
        return c.picture(self.render_view, width, height)


class VecCatchEnv(_CoreReadouts, _VecBase):
    """N CatchEnvs stepped together on C++ threads (GIL released), Gymnasium 1.x's vector conventions.

    ``reset(seed=None, options=None)`` -> (obs (n, 25), info); ``step(actions (n, 3))`` (``(n, 4)`` for
    ``action="body_rate"``) ->
    (obs, rewards, terminated, truncated, info) with info a dict of arrays, each key
    with its "_key" mask. Auto-reset is same-step (``metadata["autoreset_mode"]``
    is ``AutoresetMode.SAME_STEP``): an env whose episode ends is reset at once with
    next_episode_seed(its seed); the returned observation is the new episode's
    first, the final one is in info["final_obs"][i] and the final info in
    info["final_info"] (a dict of arrays, mask info["_final_info"]).
    Env i with seed s + i gives the same episodes, bit for bit, as a CatchEnv
    reset with that seed, whatever ``threads``.
    """

    metadata = {"autoreset_mode": AutoresetMode.SAME_STEP, "render_modes": []}
    render_mode = None
    spec = None

    def __init__(self, n, scenario=None, overrides=None, action_rate_hz=50, action="acceleration", max_episode_s=None,
                 threads=None, reward="catch", reward_fn=None, normalize_actions=False):
        if isinstance(n, bool) or not isinstance(n, numbers.Integral) or n < 1:
            raise ValueError(f"n: must be an integer >= 1, got {n!r}")
        if threads is None:
            threads = min(int(n), os.cpu_count() or 1)
        if isinstance(threads, bool) or not isinstance(threads, numbers.Integral) or not 1 <= threads <= 256:
            raise ValueError(f"threads: must be an integer in [1, 256], got {threads!r}")
        sets = _sets(overrides, action_rate_hz, action)
        _reward_args(reward, reward_fn, normalize_actions)
        self._args = dict(n=n, scenario=scenario, overrides=overrides, action_rate_hz=action_rate_hz, action=action,
                          max_episode_s=max_episode_s, threads=threads, reward=reward, reward_fn=reward_fn,
                          normalize_actions=normalize_actions)
        self._c = _core.VecEnv(int(n), int(threads), os.fspath(scenario) if scenario is not None else None, sets,
                               _limit(max_episode_s), action, reward, normalize_actions)
        self.action = action
        self.reward = reward
        self.reward_fn = reward_fn
        self.normalize_actions = normalize_actions
        self.num_envs = int(n)
        self.threads = self._c.threads
        self.single_action_space, self.single_observation_space = _spaces_of(self._c, normalize_actions)
        a, o = self.single_action_space, self.single_observation_space
        self.action_space = _box(np.tile(a.low, (n, 1)), np.tile(a.high, (n, 1)))
        self.observation_space = _box(np.tile(o.low, (n, 1)), np.tile(o.high, (n, 1)))
        self.action_rate_hz = float(action_rate_hz)
        self._was_reset = False
        self._fn_return = np.zeros(self.num_envs)

    def _started(self):
        return self._was_reset

    def reset(self, seed=None, options=None):
        """Reset every env (or those of options["reset_mask"]); returns (obs (n, 25), info).

        seed: env i gets seed + i (None: scenario.seed + i; with a reset_mask,
        None continues each reset env's seed chain), or a list of n seeds.
        options: "reset_mask" (a bool array of n, at least one True: reset only
        those envs, the others' rows are their current values with masks
        False) and "set" ({dotted key: value} for every env reset, or a list of
        n of them): scenario keys for the episodes these envs start now and
        after (auto-resets included), until a reset with another "set".
        """
        c = self._c
        if c is None:
            raise self._closed_error("reset")
        n = self.num_envs
        opts = _options(options, ("reset_mask", "set"), "VecCatchEnv.reset")
        mask = []
        if "reset_mask" in opts:
            m = opts["reset_mask"]
            if not isinstance(m, np.ndarray) or m.dtype != np.bool_ or m.shape != (n,):
                raise ValueError(f"options['reset_mask']: must be a numpy bool array of shape ({n},), got {m!r}")
            if not m.any():
                raise ValueError("options['reset_mask']: must have at least one True value, got all False")
            if not self._was_reset:
                raise ValueError("options['reset_mask']: the first reset resets every env (no reset_mask)")
            mask = [bool(x) for x in m]
        sets = None
        if "set" in opts:
            v = opts["set"]
            if isinstance(v, (list, tuple)):
                if len(v) != n:
                    raise ValueError(f"options['set']: expected a dict or a list of {n} dicts, got {len(v)}")
                sets = [_set_option(x, f"options['set'][{i}]") for i, x in enumerate(v)]
            else:
                sets = [_set_option(v, "options['set']")] * n
        if seed is None:
            if mask:
                current = c.seeds
                seeds = [next_episode_seed(current[i]) for i in range(n)]
            else:
                seeds = [(c.scenario_seed + i) % 2**64 for i in range(n)]
        elif isinstance(seed, (list, tuple, np.ndarray)):
            seeds = [_seed(s, "VecCatchEnv.reset", f"seed[{i}]") for i, s in enumerate(seed)]
            if len(seeds) != n:
                raise ValueError(f"seed: expected {n} seeds, got {len(seeds)}")
        else:
            s = _seed(seed, "VecCatchEnv.reset")
            seeds = [(s + i) % 2**64 for i in range(n)]
        result = c.reset(seeds, mask, sets)
        self._was_reset = True
        if mask:
            self._fn_return[np.asarray(mask)] = 0.0
        else:
            self._fn_return[:] = 0.0
        return result

    def sample_actions(self):
        """Random actions of shape (n, 3), (n, 4) for body_rate (action_space.sample())."""
        return self.action_space.sample()

    def step(self, actions):
        c = self._c
        if c is None:
            raise self._closed_error("step")
        out = c.step(actions)
        if self.reward_fn is None:
            return out
        return self._custom_reward(*out)

    def _custom_reward(self, obs, _, term, trunc, info):
        # reward_fn sees each env's step before the auto-reset: the final
        # observation and info for the envs whose episode ended.
        step_obs, step_info = obs, info
        if "final_obs" in info:
            ended = info["_final_obs"]
            step_obs = obs.copy()
            step_obs[ended] = np.stack(list(info["final_obs"][ended]))
            step_info = _merge(info, info["final_info"], ended)
        r = np.asarray(self.reward_fn(step_obs, step_info), dtype=np.float64)
        if r.shape != (self.num_envs,) or not np.all(np.isfinite(r)):
            raise TypeError(f"reward_fn: must return {self.num_envs} finite numbers (one per env), got {r!r}")
        self._fn_return += r
        ret = self._fn_return.copy()
        info["episode_return"] = ret
        if "final_obs" in info:
            ended = info["_final_obs"]
            fr = np.zeros(self.num_envs)
            fr[ended] = ret[ended]
            info["final_info"]["episode_return"] = fr
            ret[ended] = 0.0
            self._fn_return[ended] = 0.0
            info["episode_return"] = ret
        return obs, r, term, trunc, info


def _merge(info, final, ended):
    """info with the rows of `ended` taken from final (nested dicts too; masks kept)."""
    out = {}
    for k, v in info.items():
        if k.startswith("_") or k in ("final_obs", "final_info") or k not in final:
            out[k] = v
        elif isinstance(v, dict):
            out[k] = _merge(v, final[k], ended)
        else:
            a = v.copy()
            a[ended] = final[k][ended]
            out[k] = a
    return out


if _gym is not None:  # pragma: no cover - gymnasium is not installed here
    try:
        _gym.register(id="rmpcatch/Catch-v0", entry_point="rmpcatch.env:CatchEnv")
    except Exception:  # already registered (module reloaded)
        pass
