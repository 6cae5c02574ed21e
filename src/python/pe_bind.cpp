// rmpcatch._core.PursuitEvasion: the C++ half of
// rmpcatch.pursuit_evasion.PursuitEvasionEnv (docs/PYTHON.md "Pursuit-evasion").
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "convert.hpp"
#include "env_values.hpp"
#include "pe_env.hpp"

namespace rmpcatch::python {

namespace {

/// n finite numbers from `h`, or a ValueError naming the agent and the layout.
Eigen::VectorXd vectorOf(const py::handle& h, int n, const std::string& what) {
  const Array a = Array::ensure(h);
  if (!a || a.size() != n) throw py::value_error(what + ": expected shape (" + std::to_string(n) + ",)");
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = a.data()[i];
  if (!v.allFinite()) {
    std::string list;
    for (int i = 0; i < n; ++i) list += (i ? ", " : "") + std::to_string(v(i));
    throw py::value_error(what + ": must be finite, got [" + list + "]");
  }
  return v;
}

template <class F>
auto argErrors(const F& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}

/// A numpy.uint64 (exact; as CatchEnv's info["seed"]).
py::object uint64Of(std::uint64_t v) {
  static auto* uint64 = new py::object(py::module_::import("numpy").attr("uint64"));  // never freed, as env_bind's
  return (*uint64)(v);
}

py::dict termsDict(const std::vector<const char*>& names, const double* values) {
  py::dict d;
  for (std::size_t k = 0; k < names.size(); ++k) d[names[k]] = values[k];
  return d;
}

/// The pursuer's info: CatchEnv's keys (docs/PYTHON.md "Reward, termination, info").
py::dict pursuerInfo(const EnvCore& e) {
  py::dict d;
  d["outcome"] = e.outcome();
  d["time_s"] = e.time_s();
  d["target_position"] = vec3(e.targetPosition());
  d["carrier_position"] = vec3(e.carrierPosition());
  d["distance_m"] = e.distance_m();
  const Action a = e.appliedAction();
  d["applied_action"] = py::array_t<double>(e.actionSize(), a.data());
  d["seed"] = uint64Of(e.seed());
  d["episode_steps"] = e.episodeSteps();
  d["episode_return"] = e.episodeReturn();
  std::vector<const char*> names(rewardTermNames().begin(), rewardTermNames().end());
  d["reward_terms"] = termsDict(names, e.rewardTerms().data());
  if (!e.error().empty()) d["error"] = e.error();
  return d;
}

py::dict evaderInfo(const PursuitEvasionCore& c) {
  const EnvCore& e = c.env();
  py::dict d;
  d["outcome"] = e.outcome();
  d["time_s"] = e.time_s();
  d["evader_position"] = vec3(c.evaderPosition());
  d["evader_velocity"] = vec3(c.evaderVelocity());
  d["carrier_position"] = vec3(e.carrierPosition());
  d["distance_m"] = e.distance_m();
  d["applied_action"] = vec3(c.evaderCommand());
  d["commanded"] = c.evaderCommanded();
  d["aware"] = c.evaderAware();
  d["seed"] = uint64Of(e.seed());
  d["episode_steps"] = e.episodeSteps();
  d["episode_return"] = c.evaderReturn();
  d["reward_terms"] = termsDict(evaderTermNames(c.evaderRewardKind()), c.evaderTerms().data());
  if (!e.error().empty()) d["error"] = e.error();
  return d;
}

py::array_t<double> pursuerObs(const EnvCore& e) { return py::array_t<double>(kObsSize, e.obs().data()); }
py::array_t<double> evaderObs(const PursuitEvasionCore& c) {
  return py::array_t<double>(kEvaderObsSize, c.evaderObs().data());
}

// The module's constants: the evader's observation layout and reward terms.
void bindConstants(py::module_& m) {
  m.def("evader_observation_layout", [] {
    py::list l;
    for (const auto& e : evaderObservationLayout()) l.append(py::make_tuple(e.name, e.unit, e.low, e.high));
    return l;
  }, "The evader agent's observation vector: (name, unit, low, high).");
  {
    py::dict terms;
    for (EvaderReward k : {EvaderReward::kZeroSum, EvaderReward::kSurvival}) {
      py::list names;
      for (const char* t : evaderTermNames(k)) names.append(t);
      terms[evaderRewardName(k)] = py::tuple(names);
    }
    m.attr("EVADER_REWARD_TERMS") = terms;
    py::dict w;
    w["per_s"] = SurvivalReward::kPerS;
    w["caught_penalty"] = SurvivalReward::kCaughtPenalty;
    m.attr("SURVIVAL_REWARD") = w;
  }
}

// The read-only properties of PursuitEvasion.
void bindProperties(py::class_<PursuitEvasionCore>& cls) {
  cls.def_property_readonly("builtin_pursuer", &PursuitEvasionCore::builtinPursuer)
      .def_property_readonly("evader_speed_max", &PursuitEvasionCore::evaderSpeedMax)
      .def_property_readonly("evader_params", [](const PursuitEvasionCore& c) {
             const sim::EvaderParams& p = c.evaderParams();
             py::dict d;
             d["speed_max_mps"] = p.speed_max_mps;
             d["accel_max_mps2"] = p.accel_max_mps2;
             d["velocity_gain_per_s"] = p.velocity_gain_per_s;
             d["cruise_speed_mps"] = c.env().scenario().target_path.speed_mps;
             d["reaction_s"] = p.reaction_s;
             d["sense_range_m"] = p.sense_range_m;
             d["sense_half_angle_deg"] = p.sense_half_angle_rad * 180.0 / M_PI;
             d["flee_up_weight"] = p.flee_up_weight;
             d["ceiling_above_ground_m"] = p.ceiling_above_ground_m;
             d["floor_clearance_m"] = c.env().scenario().target_path.floor_clearance_m;
             d["strategy"] = sim::strategyName(p.strategy);
             return d;
           })
      .def_property_readonly("action_low", [](const PursuitEvasionCore& c) {
             return py::array_t<double>(c.env().actionSize(), c.env().actionLow().data());
           })
      .def_property_readonly("action_high", [](const PursuitEvasionCore& c) {
             return py::array_t<double>(c.env().actionSize(), c.env().actionHigh().data());
           })
      .def_property_readonly("envelope", [](PursuitEvasionCore& c) {
             c.busy().checkRead("envelope");
             return envelopeDict(c.env().envelope());  // the pursuer's, as CatchEnv.envelope
           })
      .def_property_readonly("action", [](const PursuitEvasionCore& c) { return actionKindName(c.env().actionKind()); })
      .def_property_readonly("action_period_s", [](const PursuitEvasionCore& c) { return c.env().actionPeriod_s(); })
      .def_property_readonly("episode_limit_s", [](const PursuitEvasionCore& c) { return c.env().episodeLimit_s(); })
      .def_property_readonly("scenario_seed", [](const PursuitEvasionCore& c) { return c.env().scenario().seed; })
      .def_property_readonly("scenario_name", [](const PursuitEvasionCore& c) { return c.env().scenario().name; })
      .def_property_readonly("pilot_kind", [](const PursuitEvasionCore& c) { return c.env().scenario().pilot.kind; })
      .def_property_readonly("started", [](const PursuitEvasionCore& c) { return c.env().started(); })
      .def_property_readonly("done", [](PursuitEvasionCore& c) {
             c.busy().checkRead("done");
             return c.env().done();
           })
      .def_property_readonly("state", [](PursuitEvasionCore& c) {
             c.busy().checkRead("state");
             const EnvCore& e = c.env();
             const CarrierState s = e.flight().world().carrierState();
             py::array_t<double> a(13);
             double* o = a.mutable_data();
             for (int i = 0; i < 3; ++i) {
               o[i] = s.p_world[i], o[3 + i] = s.v_world[i];
               o[6 + i] = c.evaderPosition()[i], o[9 + i] = c.evaderVelocity()[i];
             }
             o[12] = e.time_s();
             return a;
           });
}

}  // namespace

void bindPursuitEvasion(py::module_& m) {
  bindConstants(m);
  py::class_<PursuitEvasionCore> cls(m, "PursuitEvasion");
  cls.def(py::init([](const std::optional<std::string>& scenario, const std::vector<std::string>& sets,
                       double max_episode_s, const std::string& action, const std::string& reward, bool normalized,
                       double step_rate_hz, const std::string& evader_reward) {
             return argErrors([&] {
               return std::make_unique<PursuitEvasionCore>(scenario, sets, max_episode_s, actionKindOf(action),
                                                           rewardKindOf(reward), normalized, step_rate_hz,
                                                           evaderRewardOf(evader_reward));
             });
           }), py::arg("scenario"), py::arg("sets"), py::arg("max_episode_s"), py::arg("action"), py::arg("reward"),
           py::arg("normalized_actions"), py::arg("step_rate_hz"), py::arg("evader_reward"))
      .def("reset", [](PursuitEvasionCore& c, std::uint64_t seed, const std::optional<std::vector<std::string>>& sets) {
             BusyGuard busy(c.busy(), "reset");
             {
               py::gil_scoped_release nogil;
               if (sets) {
                 try {
                   c.configure(*sets);
                 } catch (const config::ConfigError& e) {
                   std::string msg = e.what();
                   if (msg.rfind("--set: ", 0) == 0) msg.replace(0, 5, "reset options['set']");
                   throw config::ConfigError(msg);
                 } catch (const std::invalid_argument& e) {
                   throw py::value_error(e.what());
                 }
               }
               c.reset(seed);
             }
             return py::make_tuple(pursuerObs(c.env()), evaderObs(c), pursuerInfo(c.env()), evaderInfo(c));
           }, py::arg("seed"), py::arg("sets") = py::none())
      .def("step", [](PursuitEvasionCore& c, const py::handle& pursuer, const py::handle& evader) {
             BusyGuard busy(c.busy(), "step");
             Action pa = Action::Zero();
             if (!c.builtinPursuer()) {
               const int n = c.env().actionSize();
               const Eigen::VectorXd v = vectorOf(pursuer, n, "actions['pursuer']");
               for (int i = 0; i < n; ++i) pa(i) = v(i);
             }
             const Eigen::VectorXd ev = vectorOf(evader, 3, "actions['evader']");
             if (!c.env().started()) throw py::value_error("PursuitEvasionEnv: step() before reset()");
             if (c.env().done()) {
               throw py::value_error("PursuitEvasionEnv: step() after the episode ended (terminated or truncated): call reset()");
             }
             {
               py::gil_scoped_release nogil;
               c.step(pa, Vec3(ev(0), ev(1), ev(2)));
             }
             const EnvCore& e = c.env();
             return py::make_tuple(pursuerObs(e), evaderObs(c), e.reward(), c.evaderReward(), e.terminated(),
                                   e.truncated(), pursuerInfo(e), evaderInfo(c));
           }, py::arg("pursuer"), py::arg("evader"));
  bindProperties(cls);
}

}  // namespace rmpcatch::python
