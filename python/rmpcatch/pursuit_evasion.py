"""A two-agent pursuit-evasion environment with PettingZoo's parallel API (docs/PYTHON.md "Pursuit-evasion").

``PursuitEvasionEnv``: the carrier ("pursuer", CatchEnv's action, observation
and reward) against the intruder ("evader"), the evader of ``target.path:
evader`` (sim/evader.hpp) driven by a second agent: its action is a desired
velocity flown by the evader's own kinematics (the floor's braking, its
acceleration bound, its speed bound: the code its scripted strategies fly
through), its observation what it senses (the carrier one reaction time old,
within its sensing range and cone). ``pursuer="interceptor"`` (or another C++
pilot kind) makes the carrier a built-in pilot, so only the evader learns.

PettingZoo is not needed (nor a Debian package): the class follows its
``ParallelEnv`` interface (``agents``, ``possible_agents``, ``reset(seed,
options) -> (observations, infos)``, ``step(actions) -> (observations,
rewards, terminations, truncations, infos)``, ``observation_space(agent)``,
``action_space(agent)``, ``state()``, ``close()``), every dict keyed by agent.
The flight runs in C++ with the GIL released (src/python/pe_env.cpp).
"""

import math
import numbers
import os

import numpy as np

from . import _core
from ._sets import set_args
from .env import (ACTIONS, REWARDS, ClosedEnvError, _box, _CoreReadouts, _LAYOUT, _limit, _options, _reward_of,
                  _seed, _set_option, next_episode_seed)

__all__ = ["PursuitEvasionEnv", "AGENTS", "EVADER_REWARDS", "EVADER_REWARD_TERMS", "EVADER_OBSERVATION_NAMES",
           "EVADER_OBSERVATION_UNITS", "SURVIVAL_REWARD", "STATE_NAMES"]

#: The agents, in order (possible_agents with pursuer="agent").
AGENTS = ("pursuer", "evader")
_EVADER_LAYOUT = _core.evader_observation_layout()
#: The evader's observation vector's element names, in order (docs/PYTHON.md has the table).
EVADER_OBSERVATION_NAMES = tuple(e[0] for e in _EVADER_LAYOUT)
EVADER_OBSERVATION_UNITS = tuple(e[1] for e in _EVADER_LAYOUT)
#: The evader's named rewards: "zero_sum" (minus the pursuer's, term by term) and "survival".
EVADER_REWARDS = ("zero_sum", "survival")
#: info["evader"]["reward_terms"]'s names for each evader reward.
EVADER_REWARD_TERMS = {k: tuple(v) for k, v in _core.EVADER_REWARD_TERMS.items()}
#: The survival reward's weights: +per_s each second flown (and each second left when the pursuer fails), -caught_penalty when caught.
SURVIVAL_REWARD = dict(_core.SURVIVAL_REWARD)
#: state(): the global state vector.
STATE_NAMES = ("carrier_x", "carrier_y", "carrier_z", "carrier_vx", "carrier_vy", "carrier_vz", "evader_x", "evader_y",
               "evader_z", "evader_vx", "evader_vy", "evader_vz", "time_s")
# Pilots that cannot be the built-in pursuer: the env's own and Python pilots (give those as the agent).
_NOT_BUILTIN = ("action", "action_body_rate", "python")


def _pursuer_arg(pursuer):
    if not isinstance(pursuer, str) or not pursuer or pursuer in _NOT_BUILTIN:
        raise ValueError(f"pursuer: must be 'agent' or the pilot.kind of a C++ pilot (e.g. 'interceptor', 'pn'), "
                         f"got {pursuer!r}")
    return pursuer


def _rate_arg(action_rate_hz):
    if (isinstance(action_rate_hz, bool) or not isinstance(action_rate_hz, numbers.Real)
            or not math.isfinite(action_rate_hz) or action_rate_hz <= 0):
        raise ValueError(f"action_rate_hz: must be a number in (0, 1000] dividing the physics rate, got {action_rate_hz!r}")
    return float(action_rate_hz)


class PursuitEvasionEnv(_CoreReadouts):
    """Pursuer (the carrier) against evader (the intruder), PettingZoo's parallel API.

    scenario, overrides: as for rmpcatch.run; the target is made the evader
    (``target.path: evader``; overrides may tune ``target.evader.*`` but not
    make it another path). pursuer: "agent" (the carrier is an agent, as in
    CatchEnv: action, observation, reward) or a C++ pilot kind such as
    "interceptor" (then possible_agents is ("evader",) and the pilot flies at
    its own sim.planner_rate_hz). action_rate_hz: steps per simulated second
    (must divide the physics rate); with pursuer="agent" it is also the
    carrier's pilot rate, as in CatchEnv. action, reward, normalize_actions,
    max_episode_s: the pursuer's, as CatchEnv's (normalize_actions also maps
    the evader's [-1, 1] onto +-speed_max_mps). evader_reward: "zero_sum"
    (minus the pursuer's reward) or "survival". reward_fn(observations, infos)
    -> {agent: float} replaces both rewards.
    """

    metadata = {"name": "rmpcatch_pursuit_evasion_v0", "render_modes": [], "is_parallelizable": True}
    render_mode = None

    def __init__(self, scenario=None, overrides=None, pursuer="agent", action_rate_hz=50, action="acceleration",
                 max_episode_s=None, reward="catch", evader_reward="zero_sum", reward_fn=None,
                 normalize_actions=False):
        self._args = dict(scenario=scenario, overrides=overrides, pursuer=pursuer, action_rate_hz=action_rate_hz,
                          action=action, max_episode_s=max_episode_s, reward=reward, evader_reward=evader_reward,
                          reward_fn=reward_fn, normalize_actions=normalize_actions)
        pursuer = pursuer if pursuer == "agent" else _pursuer_arg(pursuer)
        rate = _rate_arg(action_rate_hz)
        if not isinstance(action, str) or action not in ACTIONS:
            raise ValueError(f"action: must be 'acceleration' or 'body_rate', got {action!r}")
        if not isinstance(reward, str) or reward not in REWARDS:
            raise ValueError(f"reward: must be 'catch' or 'distance' (or pass reward_fn=), got {reward!r}")
        if not isinstance(evader_reward, str) or evader_reward not in EVADER_REWARDS:
            raise ValueError(f"evader_reward: must be 'zero_sum' or 'survival' (or pass reward_fn=), got {evader_reward!r}")
        if reward_fn is not None and not callable(reward_fn):
            raise TypeError(f"reward_fn: expected a callable reward_fn(observations, infos) -> {{agent: float}}, or None, "
                            f"got {reward_fn!r}")
        if not isinstance(normalize_actions, bool):
            raise TypeError(f"normalize_actions: expected True or False, got {normalize_actions!r}")
        if overrides and "sim.planner_rate_hz" in overrides and pursuer == "agent":
            raise ValueError("overrides: sim.planner_rate_hz is set by action_rate_hz (the pilot rate is the action rate)")
        if overrides and "pilot.kind" in overrides:
            raise ValueError("overrides: pilot.kind is set by pursuer= ('agent' or a C++ pilot kind)")
        # The target is the evader; the user's overrides come after (a path other than evader is refused in C++).
        sets = ["target.path=evader"] + set_args(overrides)
        if pursuer == "agent":
            sets.append(f"sim.planner_rate_hz={rate!r}")
            step_rate = 0.0
        else:
            sets.append(f"pilot.kind={pursuer}")
            step_rate = rate
        self._c = _core.PursuitEvasion(os.fspath(scenario) if scenario is not None else None, sets,
                                       _limit(max_episode_s), action, reward, normalize_actions, step_rate,
                                       evader_reward)
        self.pursuer = pursuer
        self.action = action
        self.reward = reward
        self.evader_reward = evader_reward
        self.reward_fn = reward_fn
        self.normalize_actions = normalize_actions
        self.action_rate_hz = rate
        self.possible_agents = ["pursuer", "evader"] if pursuer == "agent" else ["evader"]
        self.agents = []
        vmax = self._c.evader_speed_max
        self.evader_params = self._c.evader_params
        ebox = _box(-np.ones(3), np.ones(3)) if normalize_actions else _box(np.full(3, -vmax), np.full(3, vmax))
        self.observation_spaces = {"evader": _box([l[2] for l in _EVADER_LAYOUT], [l[3] for l in _EVADER_LAYOUT])}
        self.action_spaces = {"evader": ebox}
        if pursuer == "agent":
            m = len(self._c.action_low)
            pbox = _box(-np.ones(m), np.ones(m)) if normalize_actions else _box(self._c.action_low, self._c.action_high)
            self.observation_spaces = {"pursuer": _box([l[2] for l in _LAYOUT], [l[3] for l in _LAYOUT]),
                                       **self.observation_spaces}
            self.action_spaces = {"pursuer": pbox, **self.action_spaces}
        self.state_space = _box(np.full(len(STATE_NAMES), -np.inf), np.full(len(STATE_NAMES), np.inf))
        self._seed = None
        self._fn_return = {}

    # --- PettingZoo's ParallelEnv interface -------------------------------------
    def observation_space(self, agent):
        """The agent's observation space (the same object every call)."""
        return self.observation_spaces[self._agent(agent)]

    def action_space(self, agent):
        """The agent's action space (the same object every call)."""
        return self.action_spaces[self._agent(agent)]

    @property
    def num_agents(self):
        return len(self.agents)

    @property
    def max_num_agents(self):
        return len(self.possible_agents)

    @property
    def unwrapped(self):
        return self

    def _agent(self, agent):
        if agent not in self.possible_agents:
            raise KeyError(f"agent: must be one of {', '.join(repr(a) for a in self.possible_agents)}, got {agent!r}")
        return agent

    def _started(self):
        return self._c is not None and self._c.started

    @property
    def episode_limit_s(self):
        return self._core.episode_limit_s

    @property
    def dt(self):
        """Simulated seconds per step (1 / action_rate_hz)."""
        return self._core.action_period_s

    def reset(self, seed=None, options=None):
        """Start an episode; returns (observations, infos), dicts keyed by agent.

        seed: the flight's seed (None: scenario.seed for the first episode, then
        next_episode_seed(previous seed)). options: {"set": {dotted key: value}}
        as CatchEnv's (keys that change the evader's speed limit or path are refused).
        """
        c = self._c
        if c is None:
            raise self._closed_error("reset")
        opts = _options(options, ("set",), "PursuitEvasionEnv.reset")
        sets = _set_option(opts["set"], "options['set']") if "set" in opts else None
        if sets is not None and any(s.startswith("pilot.kind=") for s in sets):
            raise ValueError("options['set']: pilot.kind is set by pursuer= when the env is made")
        if seed is not None:
            s = _seed(seed, "PursuitEvasionEnv.reset")
        elif self._seed is None:
            s = c.scenario_seed
        else:
            s = next_episode_seed(self._seed)
        pobs, eobs, pinfo, einfo = c.reset(s, sets)
        self._seed = s
        self.agents = list(self.possible_agents)
        self._fn_return = {a: 0.0 for a in self.agents}
        return self._dicts(pobs, eobs, pinfo, einfo)

    def _dicts(self, pobs, eobs, pinfo, einfo):
        if self.pursuer == "agent":
            return {"pursuer": pobs, "evader": eobs}, {"pursuer": pinfo, "evader": einfo}
        einfo["pursuer"] = pinfo
        return {"evader": eobs}, {"evader": einfo}

    def step(self, actions):
        """One action period for both agents; returns (observations, rewards, terminations, truncations, infos).

        actions: {agent: action} for every agent in ``agents``: the pursuer's
        as CatchEnv's; the evader's a desired velocity [vx, vy, vz] (world
        ENU, m/s; shortened to speed_max_mps, then flown by the evader's
        kinematics). After the episode ends ``agents`` is empty; call reset().
        """
        c = self._c
        if c is None:
            raise self._closed_error("step")
        if not isinstance(actions, dict):
            raise TypeError(f"actions: expected a dict {{agent: action}} for the agents {self.agents}, got {actions!r}")
        if not self.agents:
            raise ValueError("PursuitEvasionEnv: step() with no live agents (before reset() or after the episode "
                             "ended): call reset()")
        unknown = [a for a in actions if a not in self.agents]
        missing = [a for a in self.agents if a not in actions]
        if unknown or missing:
            raise ValueError(f"actions: expected one action for each of {self.agents}; "
                             + (f"unknown {unknown[0]!r}" if unknown else f"missing {missing[0]!r}"))
        pobs, eobs, prew, erew, term, trunc, pinfo, einfo = c.step(actions.get("pursuer"), actions["evader"])
        agents = list(self.agents)
        obs, infos = self._dicts(pobs, eobs, pinfo, einfo)
        rewards = {"pursuer": prew, "evader": erew} if self.pursuer == "agent" else {"evader": erew}
        if self.reward_fn is not None:
            got = self.reward_fn(obs, infos)
            if not isinstance(got, dict) or set(got) != set(agents):
                raise TypeError(f"reward_fn: must return a dict {{agent: float}} for {agents}, got {got!r}")
            rewards = {a: _reward_of(got[a], f" for {a!r}") for a in agents}
            for a in agents:
                self._fn_return[a] += rewards[a]
                infos[a]["episode_return"] = self._fn_return[a]
        terminations = {a: bool(term) for a in agents}
        truncations = {a: bool(trunc) for a in agents}
        if term or trunc:
            self.agents = []
        return obs, rewards, terminations, truncations, infos

    def state(self):
        """The global state: carrier and evader positions and velocities (true, world) and the time (STATE_NAMES)."""
        if self._c is None:
            raise self._closed_error("state")
        if not self._c.started:
            raise ValueError("PursuitEvasionEnv.state: before reset()")
        return self._c.state

    def render(self):
        """No rendering yet (render_modes is empty): None."""
        return None

    def close(self, **kwargs):
        super().close()
        self.agents = []
