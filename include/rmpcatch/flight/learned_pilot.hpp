#pragma once
// The learned pilot's policy (pilot.kind: learned; docs/PILOTS.md "learned"):
// a small multilayer perceptron trained on rmpcatch.env
// (examples/python/train_ppo.py) and read from its JSON file, evaluated here
// with Eigen (no torch at run time). Its input is the env's observation
// (policy_io.hpp), its output the env's normalised acceleration action.
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "rmpcatch/flight/policy_io.hpp"

namespace rmpcatch::flight {

/// The policy file's format name (its "format" key).
inline constexpr const char* kLearnedPolicyFormat = "rmpcatch-mlp-policy-1";

struct LearnedPolicy {
  struct Layer {
    Eigen::MatrixXd weight;  ///< outputs x inputs
    Eigen::VectorXd bias;
    bool tanh = false;  ///< activation: tanh, else none
  };
  std::string file;              ///< where it was read from (messages)
  double action_rate_hz = 10.0;  ///< the env's action rate it was trained at (= sim.planner_rate_hz)
  Eigen::VectorXd input_offset, input_scale;  ///< x = (observation - offset) * scale, element by element
  std::vector<Layer> layers;
  /// Observations recorded in training and the trainer's actions for them
  /// (the file's "checks": torch's float64 evaluation of the same weights).
  std::vector<std::pair<PolicyObservation, Eigen::Vector3d>> checks;

  /// The network's output for `observation`: the normalised action (each
  /// element meant in [-1, 1]; the pilot clips it, as the env does).
  Eigen::Vector3d act(const PolicyObservation& observation) const;
};

/// A policy document (JSON text). Throws std::invalid_argument "KEY: MESSAGE"
/// naming the first bad key (format, action, shapes, non-finite numbers) and a
/// check whose recorded action the weights do not reproduce (to 1e-6).
LearnedPolicy parseLearnedPolicy(const std::string& json_text);
/// Reads and parses `file`; throws std::invalid_argument "FILE: KEY: MESSAGE"
/// (or "FILE: cannot open file (...)").
LearnedPolicy readLearnedPolicy(const std::string& file);

}  // namespace rmpcatch::flight
