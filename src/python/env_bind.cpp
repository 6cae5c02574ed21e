// rmpcatch._core.Env and VecEnv: the C++ halves of rmpcatch.env.CatchEnv and
// VecCatchEnv (python/rmpcatch/env.py, docs/PYTHON.md "Environment").
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "convert.hpp"
#include "env_values.hpp"
#include "env.hpp"

namespace rmpcatch::python {

namespace {

/// The first `size` elements of an action as a Python array.
py::array_t<double> actionArray(const Action& a, int size) { return py::array_t<double>(size, a.data()); }

/// What one action holds, for the errors: "[ax, ay, az] (...)" or "[p, q, r, thrust] (...)".
std::string actionLayout(ActionKind kind) {
  return kind == ActionKind::kAcceleration
             ? "[ax, ay, az] (m/s², world frame)"
             : "[p, q, r, thrust] (body rates rad/s, collective thrust per unit mass m/s²)";
}

ActionKind actionKindArg(const std::string& name) {
  try {
    return actionKindOf(name);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}

RewardKind rewardKindArg(const std::string& name) {
  try {
    return rewardKindOf(name);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}

/// A reset's "set" option: its errors name where they come from ("options['set']", not "--set").
template <class F>
void withSetOrigin(const F& f) {
  try {
    f();
  } catch (const config::ConfigError& e) {
    std::string m = e.what();
    if (m.rfind("--set: ", 0) == 0) m.replace(0, 5, "reset options['set']");
    throw config::ConfigError(m);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}

/// A read-only bool array of n (Gymnasium's "_key" masks), shared by the keys it masks.
py::array_t<bool> maskArray(const std::vector<char>& mask) {
  py::array_t<bool> a(static_cast<py::ssize_t>(mask.size()));
  for (std::size_t i = 0; i < mask.size(); ++i) a.mutable_data()[i] = mask[i] != 0;
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

Action actionOf(const py::handle& h, ActionKind kind) {
  const int n = actionSize(kind);
  const Array a = Array::ensure(h);
  if (!a || a.size() != n) {
    throw py::value_error("action: expected shape (" + std::to_string(n) + ",): " + actionLayout(kind));
  }
  Action v = Action::Zero();
  for (int i = 0; i < n; ++i) v(i) = a.data()[i];
  if (!v.allFinite()) {
    std::string list;
    for (int i = 0; i < n; ++i) list += (i ? ", " : "") + std::to_string(v(i));
    throw py::value_error("action: must be finite, got [" + list + "]");
  }
  return v;
}

/// What info holds for one env (docs/PYTHON.md).
struct EnvInfo {
  std::string outcome, error;
  double time_s = 0.0, distance_m = 0.0, episode_return = 0.0, step_reward = 0.0;
  bool terminated = false, truncated = false;
  long episode_steps = 0;
  std::uint64_t seed = 0;
  Vec3 target = Vec3::Zero(), carrier = Vec3::Zero();
  Action applied = Action::Zero();
  int action_size = 3;
  std::array<double, kObsSize> obs{};
  RewardTerms terms{};
};

EnvInfo infoOf(const EnvCore& e) {
  EnvInfo i;
  i.outcome = e.outcome();
  i.error = e.error();
  i.time_s = e.time_s();
  i.distance_m = e.distance_m();
  i.episode_return = e.episodeReturn();
  i.step_reward = e.reward();
  i.terminated = e.terminated();
  i.truncated = e.truncated();
  i.episode_steps = e.episodeSteps();
  i.seed = e.seed();
  i.target = e.targetPosition();
  i.carrier = e.carrierPosition();
  i.applied = e.appliedAction();
  i.action_size = e.actionSize();
  i.obs = e.obs();
  i.terms = e.rewardTerms();
  return i;
}

py::dict infoDict(const EnvInfo& i) {
  py::dict d;
  d["outcome"] = i.outcome;
  d["time_s"] = i.time_s;
  d["target_position"] = vec3(i.target);
  d["carrier_position"] = vec3(i.carrier);
  d["distance_m"] = i.distance_m;
  d["applied_action"] = actionArray(i.applied, i.action_size);
  // A numpy.uint64, not an int: exact, and Gymnasium's SyncVectorEnv batches it
  // into a uint64 array (a Python int >= 2^63 overflows its int64 array).
  static auto* uint64 = new py::object(py::module_::import("numpy").attr("uint64"));  // never freed, as outcomeName's
  d["seed"] = (*uint64)(i.seed);
  d["episode_steps"] = i.episode_steps;
  d["episode_return"] = i.episode_return;
  py::dict terms;
  for (int k = 0; k < kRewardTerms; ++k) terms[rewardTermNames()[k]] = i.terms[k];
  d["reward_terms"] = terms;
  if (!i.error.empty()) d["error"] = i.error;
  return d;
}

py::array_t<double> obsArray(const std::array<double, kObsSize>& o) {
  return py::array_t<double>(kObsSize, o.data());
}

/// A 1-D numpy array of n Python objects (each None).
py::array objectArray(py::ssize_t n) { return py::array(py::dtype("O"), std::vector<py::ssize_t>{n}); }

/// Puts `value` into slot i of an object array's data (which holds None, or a reference).
void setObject(PyObject** slots, std::size_t i, py::object value) {
  PyObject* old = slots[i];
  slots[i] = value.release().ptr();
  Py_XDECREF(old);
}

/// The outcome's name as a Python str, made once per name.
py::object outcomeName(const char* name) {
  static auto* cache = new std::map<std::string, py::object>();  // never freed: outlives the interpreter's teardown order
  auto it = cache->find(name);
  if (it == cache->end()) it = cache->emplace(name, py::str(name)).first;
  return it->second;
}

/// The arrays one reset/step returns (info as Gymnasium's vector envs give it:
/// a dict of arrays over the envs). write() fills env i's row of each and
/// holds no Python object, so the threads call it without the GIL.
struct Rows {
  Rows(std::size_t n_envs, int action_size)
      : n(static_cast<py::ssize_t>(n_envs)), m(action_size),
        obs({n, static_cast<py::ssize_t>(kObsSize)}), rewards(n), time_s(n), distance(n), ret(n),
        target({n, py::ssize_t(3)}), carrier({n, py::ssize_t(3)}), applied({n, py::ssize_t(m)}),
        terminated(n), truncated(n), seed(n), steps(n), outcome(n_envs, nullptr),
        obs_p(obs.mutable_data()), rewards_p(rewards.mutable_data()), time_p(time_s.mutable_data()),
        distance_p(distance.mutable_data()), ret_p(ret.mutable_data()), target_p(target.mutable_data()),
        carrier_p(carrier.mutable_data()), applied_p(applied.mutable_data()),
        terminated_p(terminated.mutable_data()), truncated_p(truncated.mutable_data()),
        seed_p(seed.mutable_data()), steps_p(steps.mutable_data()) {
    for (int k = 0; k < kRewardTerms; ++k) {
      terms.emplace_back(n);
      terms_p[k] = terms.back().mutable_data();
    }
  }

  /// Zeros everywhere (a final info's rows of the envs that did not end).
  void zero() {
    for (auto* a : {&obs, &rewards, &time_s, &distance, &ret, &target, &carrier, &applied}) {
      std::fill(a->mutable_data(), a->mutable_data() + a->size(), 0.0);
    }
    for (auto& t : terms) std::fill(t.mutable_data(), t.mutable_data() + t.size(), 0.0);
    std::fill(terminated_p, terminated_p + n, false);
    std::fill(truncated_p, truncated_p + n, false);
    std::fill(seed_p, seed_p + n, 0);
    std::fill(steps_p, steps_p + n, 0);
  }

  void write(std::size_t i, const EnvCore& e, double reward, bool term, bool trunc) {
    std::copy(e.obs().begin(), e.obs().end(), obs_p + i * kObsSize);
    rewards_p[i] = reward;
    terminated_p[i] = term;
    truncated_p[i] = trunc;
    time_p[i] = e.time_s();
    distance_p[i] = e.distance_m();
    ret_p[i] = e.episodeReturn();
    seed_p[i] = e.seed();
    steps_p[i] = e.episodeSteps();
    outcome[i] = e.outcome();
    const Vec3 tp = e.targetPosition(), cp = e.carrierPosition();
    for (int j = 0; j < 3; ++j) {
      target_p[3 * i + j] = tp[j];
      carrier_p[3 * i + j] = cp[j];
    }
    const Action ap = e.appliedAction();
    for (int j = 0; j < m; ++j) applied_p[static_cast<std::size_t>(m) * i + static_cast<std::size_t>(j)] = ap[j];
    const RewardTerms& rt = e.rewardTerms();
    for (int k = 0; k < kRewardTerms; ++k) terms_p[k][i] = rt[k];
  }

  /// Env i's row from a kept info (an ended episode's last step).
  void write(std::size_t i, const EnvInfo& e) {
    std::copy(e.obs.begin(), e.obs.end(), obs_p + i * kObsSize);
    rewards_p[i] = e.step_reward;
    terminated_p[i] = e.terminated;
    truncated_p[i] = e.truncated;
    time_p[i] = e.time_s;
    distance_p[i] = e.distance_m;
    ret_p[i] = e.episode_return;
    seed_p[i] = e.seed;
    steps_p[i] = e.episode_steps;
    outcome[i] = e.outcome.c_str();
    for (int j = 0; j < 3; ++j) {
      target_p[3 * i + j] = e.target[j];
      carrier_p[3 * i + j] = e.carrier[j];
    }
    for (int j = 0; j < m; ++j) applied_p[static_cast<std::size_t>(m) * i + static_cast<std::size_t>(j)] = e.applied[j];
    for (int k = 0; k < kRewardTerms; ++k) terms_p[k][i] = e.terms[k];
  }

  /// info's dict: every key paired with its "_key" mask (`mask`, read-only, one
  /// array shared by all keys); outcome None where the mask is False.
  py::dict info(const py::array_t<bool>& mask, const std::vector<char>& has) const {
    py::array out = objectArray(n);
    auto** slots = static_cast<PyObject**>(out.mutable_data());
    for (std::size_t i = 0; i < outcome.size(); ++i) {
      if (has[i] && outcome[i]) setObject(slots, i, outcomeName(outcome[i]));
    }
    py::dict d;
    auto put = [&](const char* key, py::object value) {
      d[key] = std::move(value);
      d[(std::string("_") + key).c_str()] = mask;
    };
    put("outcome", out);
    put("time_s", time_s);
    put("target_position", target);
    put("carrier_position", carrier);
    put("distance_m", distance);
    put("applied_action", applied);
    put("seed", seed);
    put("episode_steps", steps);
    put("episode_return", ret);
    py::dict t;
    for (int k = 0; k < kRewardTerms; ++k) {
      t[rewardTermNames()[k]] = terms[static_cast<std::size_t>(k)];
      t[(std::string("_") + rewardTermNames()[k]).c_str()] = mask;
    }
    put("reward_terms", t);
    return d;
  }

  py::ssize_t n;
  int m;  // action size
  py::array_t<double> obs, rewards, time_s, distance, ret, target, carrier, applied;
  std::vector<py::array_t<double>> terms;
  py::array_t<bool> terminated, truncated;
  py::array_t<std::uint64_t> seed;
  py::array_t<long> steps;
  std::vector<const char*> outcome;
  double *obs_p, *rewards_p, *time_p, *distance_p, *ret_p, *target_p, *carrier_p, *applied_p;
  double* terms_p[kRewardTerms] = {};
  bool *terminated_p, *truncated_p;
  std::uint64_t* seed_p;
  long* steps_p;
};

/// N environments stepped on a team of threads. Each env is independent, so
/// which thread steps it changes nothing in its results. Thread w steps envs
/// w, w + threads, ... (their state stays in its core's cache) and then, without
/// rendering, takes any env the others have not started (a thread the machine
/// preempts holds up one env, not its share); with the rendered detector env i
/// is always on thread i % threads (each flight's OSMesa context stays on one thread).
/// Auto-reset is Gymnasium 1.x's same-step mode (docs/PYTHON.md).
class VecEnv {
 public:
  VecEnv(int n, int threads, const std::optional<std::string>& scenario, const std::vector<std::string>& sets,
         double max_episode_s, ActionKind action, RewardKind reward, bool normalized)
      : team_(threads), action_(action), scenario_(scenario), sets_(sets) {
    if (n < 1) throw py::value_error("n: must be at least 1, got " + std::to_string(n));
    for (int i = 0; i < n; ++i) {
      envs_.push_back(std::make_unique<EnvCore>(scenario, sets, max_episode_s, action, reward, normalized));
    }
    pinned_ = envs_.front()->scenario().perception.detector == flight::PerceptionParams::Detector::kRendered;
    finals_.resize(static_cast<std::size_t>(n));
    claimed_ = std::vector<std::atomic<bool>>(static_cast<std::size_t>(n));
    final_.assign(static_cast<std::size_t>(n), false);
    all_ = maskArray(std::vector<char>(static_cast<std::size_t>(n), 1));
  }

  int size() const { return static_cast<int>(envs_.size()); }
  int threads() const { return team_.size(); }
  EnvCore& env(int i) { return *envs_[static_cast<std::size_t>(i)]; }
  /// Env 0 for a read-out `what` (refused while a call on another thread is inside).
  EnvCore& readEnv(const char* what) {
    busy_.checkRead(what);
    return env(0);
  }

  /// Resets env i with seeds[i] where mask[i] (an empty mask: every env),
  /// first configured with sets[i] when given (reset options "set"); returns
  /// (observations, info). Rows of envs not reset hold their current values, their masks are False.
  py::tuple reset(const std::vector<std::uint64_t>& seeds, const std::vector<bool>& mask_arg,
                  const std::optional<std::vector<std::vector<std::string>>>& sets) {
    BusyGuard busy(busy_, "reset");
    const std::size_t n = envs_.size();
    if (seeds.size() != n) {
      throw py::value_error("seeds: expected " + std::to_string(n) + ", got " + std::to_string(seeds.size()));
    }
    std::vector<char> mask(n, 1);
    if (!mask_arg.empty()) {
      if (mask_arg.size() != n) throw py::value_error("reset_mask: expected " + std::to_string(n) + " entries");
      for (std::size_t i = 0; i < n; ++i) mask[i] = mask_arg[i];
    }
    if (sets && sets->size() != n) throw py::value_error("options: set: expected one per env");
    for (std::size_t i = 0; i < n; ++i) {
      if (!mask[i] && !envs_[i]->started()) {
        throw py::value_error("reset_mask: env " + std::to_string(i) + " has never been reset: the first reset resets every env");
      }
    }
    Rows rows(n, actionSize(action_));
    {
      py::gil_scoped_release nogil;
      if (sets) {
        withSetOrigin([&] {
          // Checked for every env first: a bad key changes no env.
          std::vector<std::vector<std::string>> seen;
          for (std::size_t i = 0; i < n; ++i) {
            if (!mask[i] || (*sets)[i] == envs_[i]->extraSets()) continue;
            if (std::find(seen.begin(), seen.end(), (*sets)[i]) != seen.end()) continue;
            std::vector<std::string> all = sets_;
            all.insert(all.end(), (*sets)[i].begin(), (*sets)[i].end());
            config::loadScenario(scenarioArg(scenario_), all);
            seen.push_back((*sets)[i]);
          }
          for (std::size_t i = 0; i < n; ++i) {
            if (mask[i]) envs_[i]->configure((*sets)[i]);
          }
        });
      }
      forEachEnv([&](std::size_t i) {
        if (mask[i]) {
          envs_[i]->reset(seeds[i]);
          final_[i] = false;
        }
        rows.write(i, *envs_[i], envs_[i]->reward(), false, false);
      });
    }
    const py::array_t<bool> m = mask_arg.empty() ? all_ : maskArray(mask);
    return py::make_tuple(rows.obs, rows.info(m, mask));
  }

  py::tuple step(const py::handle& actions_obj) {
    BusyGuard busy(busy_, "step");  // before the actions are read: their conversion may run Python code
    const Array a = Array::ensure(actions_obj);
    const auto n = static_cast<py::ssize_t>(envs_.size());
    const int m = actionSize(action_);
    if (!a || a.ndim() != 2 || a.shape(0) != n || a.shape(1) != m) {
      throw py::value_error("actions: expected shape (" + std::to_string(n) + ", " + std::to_string(m) + "): one " +
                            actionLayout(action_) + " per env");
    }
    std::vector<Action> acts(envs_.size(), Action::Zero());
    for (std::size_t i = 0; i < envs_.size(); ++i) {
      for (int j = 0; j < m; ++j) acts[i](j) = a.data()[static_cast<std::size_t>(m) * i + static_cast<std::size_t>(j)];
      if (!acts[i].allFinite()) throw py::value_error("actions: row " + std::to_string(i) + " is not finite");
      if (!envs_[i]->started()) throw py::value_error("env: step() before reset()");
    }
    // Every output array is made here, with the GIL; the threads fill their
    // envs' rows without it, so only the dict and the outcome names stay serial.
    Rows rows(envs_.size(), m);
    {
      py::gil_scoped_release nogil;
      forEachEnv([&](std::size_t i) {
        EnvCore& e = *envs_[i];
        e.step(acts[i]);
        final_[i] = e.done();
        if (!final_[i]) {
          rows.write(i, e, e.reward(), false, false);
          return;
        }
        // Auto-reset: the step's reward/terminated/truncated and the final
        // observation and info are kept first; the rows are the new episode's.
        finals_[i] = infoOf(e);
        e.reset(nextEpisodeSeed(e.seed()));
        rows.write(i, e, finals_[i].step_reward, finals_[i].terminated, finals_[i].truncated);
      });
    }
    const std::vector<char> all(envs_.size(), 1);
    py::dict d = rows.info(all_, all);
    bool any = false;
    for (char f : final_) any = any || f;
    if (any) addFinals(d, m);
    return py::make_tuple(rows.obs, rows.rewards, rows.terminated, rows.truncated, d);
  }

 private:
  /// Gymnasium 1.x's same-step keys: "final_obs" (an object array: the final
  /// observation, None for the envs that did not end) and "final_info" (a dict
  /// of arrays as info, zeros where its mask is False), with their masks.
  void addFinals(py::dict& d, int m) const {
    const std::size_t n = envs_.size();
    Rows f(n, m);
    f.zero();
    py::array fobs = objectArray(static_cast<py::ssize_t>(n));
    auto** o = static_cast<PyObject**>(fobs.mutable_data());
    bool any_error = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!final_[i]) continue;
      f.write(i, finals_[i]);
      setObject(o, i, obsArray(finals_[i].obs));
      any_error = any_error || !finals_[i].error.empty();
    }
    const py::array_t<bool> mask = maskArray(final_);
    py::dict fi = f.info(mask, final_);
    if (any_error) {  // a MuJoCo error's message, where there was one
      py::array err = objectArray(static_cast<py::ssize_t>(n));
      auto** e = static_cast<PyObject**>(err.mutable_data());
      std::vector<char> has(n, 0);
      for (std::size_t i = 0; i < n; ++i) {
        if (final_[i] && !finals_[i].error.empty()) setObject(e, i, py::str(finals_[i].error)), has[i] = 1;
      }
      fi["error"] = err;
      fi["_error"] = maskArray(has);
    }
    d["final_obs"] = fobs;
    d["_final_obs"] = mask;
    d["final_info"] = fi;
    d["_final_info"] = mask;
  }

  template <class Work>
  void forEachEnv(const Work& work) {
    const std::size_t n = envs_.size(), t = static_cast<std::size_t>(team_.size());
    for (auto& c : claimed_) c.store(false, std::memory_order_relaxed);
    team_.run([&](int w) {
      // Its own envs first (their state stays in this core's cache), then,
      // unless pinned, any env another thread has not taken yet.
      for (std::size_t i = static_cast<std::size_t>(w); i < n; i += t) {
        if (pinned_ || !claimed_[i].exchange(true)) work(i);
      }
      if (pinned_) return;
      for (std::size_t i = n; i-- > 0;) {  // from the end: the owners work from the front
        if (!claimed_[i].exchange(true)) work(i);
      }
    });
  }

  ThreadTeam team_;
  ActionKind action_;
  std::optional<std::string> scenario_;
  std::vector<std::string> sets_;
  std::vector<std::unique_ptr<EnvCore>> envs_;
  std::vector<EnvInfo> finals_;
  std::vector<char> final_;
  std::vector<std::atomic<bool>> claimed_;  // this call: env i taken by a thread
  bool pinned_ = false;
  py::array_t<bool> all_;  // the all-True mask
  BusyFlag busy_{"VecCatchEnv"};
};

}  // namespace

namespace {

void bindOneEnvPixels(py::class_<EnvCore>& env);

/// Env: one environment (gymnasium's reset/step).
void bindOneEnv(py::module_& m) {
  py::class_<EnvCore> env(m, "Env");
  env.def(py::init([](const std::optional<std::string>& scenario, const std::vector<std::string>& sets, double max_episode_s,
                       const std::string& action, const std::string& reward, bool normalized) {
             return std::make_unique<EnvCore>(scenario, sets, max_episode_s, actionKindArg(action), rewardKindArg(reward),
                                              normalized);
           }), py::arg("scenario"), py::arg("sets"), py::arg("max_episode_s"), py::arg("action") = "acceleration",
           py::arg("reward") = "catch", py::arg("normalized_actions") = false)
      .def("reset", [](EnvCore& e, std::uint64_t seed, const std::optional<std::vector<std::string>>& sets) {
             BusyGuard busy(e.busy(), "reset");
             {
               py::gil_scoped_release nogil;
               if (sets) withSetOrigin([&] { e.configure(*sets); });
               e.reset(seed);
             }
             return py::make_tuple(obsArray(e.obs()), infoDict(infoOf(e)));
           }, py::arg("seed"), py::arg("sets") = py::none())
      .def("step", [](EnvCore& e, const py::handle& action) {
             BusyGuard busy(e.busy(), "step");  // before the action is read: its conversion may run Python code
             const Action a = actionOf(action, e.actionKind());
             if (!e.started()) throw py::value_error("env: step() before reset()");
             if (e.done()) throw py::value_error("env: step() after the episode ended (terminated or truncated): call reset()");
             {
               py::gil_scoped_release nogil;
               e.step(a);
             }
             return py::make_tuple(obsArray(e.obs()), e.reward(), e.terminated(), e.truncated(), infoDict(infoOf(e)));
           }, py::arg("action"))
      .def_property_readonly("envelope", [](EnvCore& e) {
             e.busy().checkRead("envelope");
             return envelopeDict(e.envelope());
           })
      .def_property_readonly("action", [](const EnvCore& e) { return actionKindName(e.actionKind()); })
      .def_property_readonly("reward", [](const EnvCore& e) { return rewardKindName(e.rewardKind()); })
      .def_property_readonly("action_low", [](const EnvCore& e) { return actionArray(e.actionLow(), e.actionSize()); })
      .def_property_readonly("action_high", [](const EnvCore& e) { return actionArray(e.actionHigh(), e.actionSize()); })
      .def_property_readonly("action_period_s", &EnvCore::actionPeriod_s)
      .def_property_readonly("episode_limit_s", &EnvCore::episodeLimit_s)
      .def_property_readonly("scenario_seed", [](const EnvCore& e) { return e.scenario().seed; })
      .def_property_readonly("scenario_name", [](const EnvCore& e) { return e.scenario().name; })
      .def_property_readonly("started", [](const EnvCore& e) { return e.started(); })
      .def_property_readonly("seed", [](EnvCore& e) {
             e.busy().checkRead("seed");
             return e.seed();
           })
      .def_property_readonly("time_s", [](EnvCore& e) {
             e.busy().checkRead("time_s");
             return e.time_s();
           })
      .def_property_readonly("done", [](EnvCore& e) {
             e.busy().checkRead("done");
             return e.done();
           });
  bindOneEnvPixels(env);
}

/// Env's pixels: render() pictures and the image observation.
void bindOneEnvPixels(py::class_<EnvCore>& env) {
  env.def("picture", [](EnvCore& e, const std::string& view, int width, int height) {
             BusyGuard busy(e.busy(), "render");
             if (!e.started()) throw py::value_error("env: render() before reset()");
             noteRendered();
             py::array_t<std::uint8_t> out({height, width, 3});
             {
               py::gil_scoped_release nogil;
               const render::Image& img = e.picture(view == "chase" ? View::kChase : View::kCamera, width, height);
               std::copy(img.rgb.begin(), img.rgb.end(), out.mutable_data());
             }
             return out;
           }, py::arg("view"), py::arg("width"), py::arg("height"),
           "The chase view or the upward camera now: (height, width, 3) uint8.")
      .def("set_image_observation", [](EnvCore& e, int size, bool sky) {
             if (size > 0) noteRendered();
             e.setImageObservation(size, sky);
           }, py::arg("size"), py::arg("sky") = true)
      .def_property_readonly("image", [](EnvCore& e) {
             e.busy().checkRead("image");
             const int n = e.imageSize();
             py::array_t<std::uint8_t> out({n, n, 3});
             std::copy(e.image().begin(), e.image().end(), out.mutable_data());
             return out;
           }, "The image observation (size, size, 3) uint8 of the last reset/step.")
      .def_property_readonly("image_renders", [](EnvCore& e) {
             e.busy().checkRead("image_renders");
             return e.imageRenders();
           }, "Pictures drawn for the image observation since the env was made (one per new camera frame).");
}

/// VecEnv: n environments stepped in threads.
void bindVecEnv(py::module_& m) {
  py::class_<VecEnv>(m, "VecEnv")
      .def(py::init([](int n, int threads, const std::optional<std::string>& scenario, const std::vector<std::string>& sets,
                       double max_episode_s, const std::string& action, const std::string& reward, bool normalized) {
             return std::make_unique<VecEnv>(n, threads, scenario, sets, max_episode_s, actionKindArg(action),
                                             rewardKindArg(reward), normalized);
           }), py::arg("n"), py::arg("threads"), py::arg("scenario"), py::arg("sets"), py::arg("max_episode_s"),
           py::arg("action") = "acceleration", py::arg("reward") = "catch", py::arg("normalized_actions") = false)
      .def("reset", &VecEnv::reset, py::arg("seeds"), py::arg("mask") = std::vector<bool>{},
           py::arg("sets") = py::none())
      .def("step", &VecEnv::step, py::arg("actions"))
      .def_property_readonly("n", &VecEnv::size)
      .def_property_readonly("threads", &VecEnv::threads)
      .def_property_readonly("envelope", [](VecEnv& v) { return envelopeDict(v.readEnv("envelope").envelope()); })
      .def_property_readonly("action", [](VecEnv& v) { return actionKindName(v.env(0).actionKind()); })
      .def_property_readonly("action_low", [](VecEnv& v) { return actionArray(v.env(0).actionLow(), v.env(0).actionSize()); })
      .def_property_readonly("action_high",
                             [](VecEnv& v) { return actionArray(v.env(0).actionHigh(), v.env(0).actionSize()); })
      .def_property_readonly("action_period_s", [](VecEnv& v) { return v.env(0).actionPeriod_s(); })
      .def_property_readonly("episode_limit_s", [](VecEnv& v) { return v.env(0).episodeLimit_s(); })
      .def_property_readonly("seeds", [](VecEnv& v) {
             v.readEnv("seeds");
             std::vector<std::uint64_t> s;
             for (int i = 0; i < v.size(); ++i) s.push_back(v.env(i).seed());
             return s;
           })
      .def_property_readonly("scenario_seed", [](VecEnv& v) { return v.env(0).scenario().seed; });
}

}  // namespace

void bindEnv(py::module_& m) {
  m.def("observation_layout", [] {
    py::list l;
    for (const auto& e : observationLayout()) l.append(py::make_tuple(e.name, e.unit, e.low, e.high));
    return l;
  }, "The observation vector's elements: (name, unit, low, high).");
  m.def("next_episode_seed", &nextEpisodeSeed, py::arg("seed"), "The seed of the episode after one flown with `seed`.");
  m.attr("CAUGHT_BONUS") = kCaughtBonus;
  m.attr("FAILURE_PENALTY") = kFailurePenalty;
  {
    py::list names;
    for (const char* t : rewardTermNames()) names.append(t);
    m.attr("REWARD_TERMS") = py::tuple(names);
    py::dict w;
    w["scale_m"] = CatchReward::kScale_m;
    w["progress_per_m"] = CatchReward::kProgressPerM;
    w["distance_per_s"] = CatchReward::kDistancePerS;
    w["tracking_per_s"] = CatchReward::kTrackingPerS;
    w["catch_bonus"] = CatchReward::kCatchBonus;
    w["failure_penalty"] = CatchReward::kFailurePenalty;
    w["time_left_per_s"] = CatchReward::kTimeLeftPerS;
    m.attr("CATCH_REWARD") = w;
  }

  bindOneEnv(m);
  bindVecEnv(m);
}

}  // namespace rmpcatch::python
