// The learned pilot (registry name "learned"; docs/PILOTS.md "learned"): a
// policy trained on rmpcatch.env (examples/python/train_ppo.py), read from its
// JSON file (pilot.learned.weights) and evaluated with Eigen. At each pilot
// call it takes the env's observation (PilotInput::observation, policy_io.hpp:
// the same function the env calls, at the same moment of the tick), runs the
// network, maps its output onto the acceleration box as the env's
// normalize_actions does, clamps it into the envelope and holds it as the
// env's action pilot does. One file: the policy's reader, the settings, their
// loader, the pilot and its registry entry.
#include "rmpcatch/flight/learned_pilot.hpp"

#include <any>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "rmpcatch/common/number_format.hpp"
#include "rmpcatch/flight/pilot.hpp"

namespace rmpcatch::flight {

namespace {

using nlohmann::json;

[[noreturn]] void bad(const std::string& key, const std::string& message) {
  throw std::invalid_argument(key + ": " + message);
}

const json& member(const json& doc, const std::string& key, const std::string& where) {
  const auto it = doc.find(key);
  if (it == doc.end()) bad(where + key, "missing key");
  return *it;
}

double finiteNumber(const json& v, const std::string& key) {
  if (!v.is_number()) bad(key, "must be a number, got " + v.dump());
  const double x = v.get<double>();
  if (!std::isfinite(x)) bad(key, "must be finite");
  return x;
}

Eigen::VectorXd vectorOf(const json& v, const std::string& key, long size) {
  if (!v.is_array()) bad(key, "must be a list of numbers");
  if (size >= 0 && static_cast<long>(v.size()) != size) {
    bad(key, "must hold " + std::to_string(size) + " numbers, got " + std::to_string(v.size()));
  }
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) out[static_cast<Eigen::Index>(i)] = finiteNumber(v[i], key + "[" + std::to_string(i) + "]");
  return out;
}

LearnedPolicy::Layer layerOf(const json& l, const std::string& key, long inputs) {
  if (!l.is_object()) bad(key, "must be a map with weight, bias and activation");
  LearnedPolicy::Layer layer;
  const json& w = member(l, "weight", key + ".");
  if (!w.is_array() || w.empty()) bad(key + ".weight", "must be a non-empty list of rows");
  const long rows = static_cast<long>(w.size());
  layer.weight.resize(rows, inputs);
  for (long r = 0; r < rows; ++r) {
    const std::string rk = key + ".weight[" + std::to_string(r) + "]";
    const json& row = w[static_cast<std::size_t>(r)];
    if (!row.is_array() || static_cast<long>(row.size()) != inputs) {
      bad(rk, "must hold " + std::to_string(inputs) + " numbers (the layer's inputs), got " +
                  (row.is_array() ? std::to_string(row.size()) : row.dump()));
    }
    layer.weight.row(r) = vectorOf(row, rk, inputs).transpose();
  }
  layer.bias = vectorOf(member(l, "bias", key + "."), key + ".bias", rows);
  const json& act = member(l, "activation", key + ".");
  if (act == "tanh") {
    layer.tanh = true;
  } else if (act != "none") {
    bad(key + ".activation", "must be tanh or none, got " + act.dump());
  }
  return layer;
}

std::string text(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

}  // namespace

Eigen::Vector3d LearnedPolicy::act(const PolicyObservation& observation) const {
  Eigen::VectorXd x(kPolicyObservationSize);
  for (int i = 0; i < kPolicyObservationSize; ++i) x[i] = (observation[static_cast<std::size_t>(i)] - input_offset[i]) * input_scale[i];
  for (const Layer& l : layers) {
    Eigen::VectorXd y = l.weight * x + l.bias;
    if (l.tanh) y = y.array().tanh().matrix();
    x = std::move(y);
  }
  return Eigen::Vector3d(x[0], x[1], x[2]);
}

LearnedPolicy parseLearnedPolicy(const std::string& json_text) {
  json doc;
  try {
    doc = json::parse(json_text);
  } catch (const json::parse_error& e) {
    bad("(document)", std::string("not JSON: ") + e.what());
  }
  if (!doc.is_object()) bad("(document)", "must be a JSON map");
  LearnedPolicy p;
  const json& format = member(doc, "format", "");
  if (format != kLearnedPolicyFormat) bad("format", std::string("must be ") + kLearnedPolicyFormat + ", got " + text(format));
  const json& action = member(doc, "action", "");
  if (action != "acceleration") bad("action", "must be acceleration (the env's action the pilot flies), got " + text(action));
  const json& normalized = member(doc, "normalize_actions", "");
  if (normalized != true) bad("normalize_actions", "must be true (the network's output is the normalised action), got " + normalized.dump());
  p.action_rate_hz = finiteNumber(member(doc, "action_rate_hz", ""), "action_rate_hz");
  if (!(p.action_rate_hz > 0.0)) bad("action_rate_hz", "must be > 0, got " + formatNumber(p.action_rate_hz));
  p.input_offset = vectorOf(member(doc, "input_offset", ""), "input_offset", kPolicyObservationSize);
  p.input_scale = vectorOf(member(doc, "input_scale", ""), "input_scale", kPolicyObservationSize);
  const json& layers = member(doc, "layers", "");
  if (!layers.is_array() || layers.empty()) bad("layers", "must be a non-empty list of layers");
  long inputs = kPolicyObservationSize;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    p.layers.push_back(layerOf(layers[i], "layers[" + std::to_string(i) + "]", inputs));
    inputs = static_cast<long>(p.layers.back().bias.size());
  }
  if (inputs != 3) {
    bad("layers[" + std::to_string(layers.size() - 1) + "]", "must have 3 outputs (the action ax, ay, az), got " + std::to_string(inputs));
  }
  const auto checks = doc.find("checks");
  if (checks != doc.end()) {
    if (!checks->is_array()) bad("checks", "must be a list of {observation, action}");
    for (std::size_t i = 0; i < checks->size(); ++i) {
      const std::string key = "checks[" + std::to_string(i) + "]";
      const json& c = (*checks)[i];
      if (!c.is_object()) bad(key, "must be a map with observation and action");
      const Eigen::VectorXd o = vectorOf(member(c, "observation", key + "."), key + ".observation", kPolicyObservationSize);
      const Eigen::VectorXd a = vectorOf(member(c, "action", key + "."), key + ".action", 3);
      PolicyObservation obs{};
      for (int k = 0; k < kPolicyObservationSize; ++k) obs[static_cast<std::size_t>(k)] = o[k];
      const Eigen::Vector3d got = p.act(obs);
      for (int k = 0; k < 3; ++k) {
        if (!(std::abs(got[k] - a[k]) <= 1e-6 * (1.0 + std::abs(a[k])))) {
          bad(key + ".action", "the weights give " + formatNumber(got[k]) + " for element " + std::to_string(k) +
                                   ", the file records " + formatNumber(a[k]) + " (weights edited or not this policy's checks)");
        }
      }
      p.checks.emplace_back(obs, Eigen::Vector3d(a[0], a[1], a[2]));
    }
  }
  return p;
}

LearnedPolicy readLearnedPolicy(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::invalid_argument(file + ": cannot open file (" + std::strerror(errno) + ")");
  std::ostringstream ss;
  ss << in.rdbuf();
  try {
    LearnedPolicy p = parseLearnedPolicy(ss.str());
    p.file = file;
    return p;
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(file + ": " + e.what());
  }
}

namespace {

/// Its settings: the section pilot.learned.
struct LearnedSettings {
  std::string weights;  ///< the policy file ("" : none; pilot.kind learned needs one)
  std::shared_ptr<const LearnedPolicy> policy;  ///< read when pilot.kind is learned
};

std::any loadLearnedSettings(const PilotSection& s) {
  LearnedSettings p;
  p.weights = s.text("weights", p.weights);
  if (!s.chosen()) return p;
  if (p.weights.empty()) {
    s.fail("weights", "must name a policy file with pilot.kind learned (e.g. data/policies/catch_linear_2ms.json)");
  }
  const std::string file = s.file("weights");
  try {
    p.policy = std::make_shared<const LearnedPolicy>(readLearnedPolicy(file));
  } catch (const std::invalid_argument& e) {
    s.fail("weights", e.what());
  }
  return p;
}

/// Its modes (Pilot::modeNames), by index: the estimator tracks the target or not (observation element 19).
enum Mode { kNoTrack, kTrack };

class LearnedPilot : public Pilot {
 public:
  explicit LearnedPilot(const FlightParams& params) : policy_(pilotSettings<LearnedSettings>(params, "learned").policy) {
    if (!policy_) {
      throw std::invalid_argument("pilot.learned.weights: no policy read (name a policy file, e.g. "
                                  "data/policies/catch_linear_2ms.json)");
    }
    if (std::abs(params.planner_rate_hz - policy_->action_rate_hz) > 1e-9 * policy_->action_rate_hz) {
      throw ParamError("sim.planner_rate_hz", "must be " + formatNumber(policy_->action_rate_hz) +
                                                  " Hz with pilot.kind learned (the action rate the policy " +
                                                  policy_->file + " was trained at), got " +
                                                  formatNumber(params.planner_rate_hz));
    }
  }
  std::string kind() const override { return "learned"; }
  bool usesCamera() const override { return true; }
  bool readsPolicyObservation() const override { return true; }
  std::vector<std::string> modeNames() const override { return {"no_track", "track"}; }
  int mode() const override { return mode_; }
  std::vector<std::string> logColumns() const override { return {"learned_ax", "learned_ay", "learned_az"}; }
  void logValues(std::vector<double>& out) const override { out.insert(out.end(), applied_.data(), applied_.data() + 3); }

  void reset(const PilotSetup& setup) override {
    envelope_ = setup.envelope;
    accelerationActionBox(envelope_, low_, high_);  // the env's box: the nominal envelope's
    applied_.setZero();
    mode_ = kNoTrack;
  }
  void onEnvelopeChange(const AccelerationEnvelope& envelope) override { envelope_ = envelope; }

  bool plan(const PilotInput& in, Trajectory& out) override {
    const PolicyObservation& obs = *in.observation;
    const Eigen::Vector3d y = policy_->act(obs);
    Vec3 a;
    for (int i = 0; i < 3; ++i) a[i] = fromNormalizedAction(y[i], low_[i], high_[i]);
    applied_ = envelope_.clamp(a);
    mode_ = obs[19] > 0.0 ? kTrack : kNoTrack;
    holdAcceleration(in.t_s, *in.carrier, applied_, out);
    return true;
  }

 private:
  std::shared_ptr<const LearnedPolicy> policy_;
  AccelerationEnvelope envelope_;
  Vec3 low_ = Vec3::Zero(), high_ = Vec3::Zero();
  Vec3 applied_ = Vec3::Zero();
  int mode_ = kNoTrack;
};

}  // namespace

PilotEntry learnedPilot() {
  return {"learned", [](const FlightParams& params) { return std::make_unique<LearnedPilot>(params); },
          loadLearnedSettings};
}

}  // namespace rmpcatch::flight
