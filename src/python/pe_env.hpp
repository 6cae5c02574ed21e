#pragma once
// The C++ side of rmpcatch.pursuit_evasion.PursuitEvasionEnv (docs/PYTHON.md
// "Pursuit-evasion"): a CatchEnv flight (EnvCore) whose target is the evader
// of target.path: evader (sim/evader.hpp), commanded by a second agent: its
// action is a desired velocity flown by the evader's own kinematics (the
// scripted strategies' velocities go through the same code), and its
// observation is what the evader senses. The pursuer is EnvCore's agent, or
// the scenario's own pilot (a built-in pursuer). Nothing here touches Python.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "env.hpp"

namespace rmpcatch::python {

/// The evader agent's observation layout (docs/PYTHON.md has the table).
inline constexpr int kEvaderObsSize = 15;
const std::array<ObsElement, kEvaderObsSize>& evaderObservationLayout();

/// The evader's rewards: "zero_sum" (minus the pursuer's reward, term by
/// term) or "survival" (+1 per second flown, + the time left when the pursuer
/// fails, -100 when caught).
enum class EvaderReward { kZeroSum, kSurvival };
/// Throws std::invalid_argument naming both otherwise.
EvaderReward evaderRewardOf(const std::string& name);
const char* evaderRewardName(EvaderReward kind);
/// The terms of each: zero_sum has the pursuer's (rewardTermNames), negated;
/// survival "survival", "caught", "pursuer_failure".
const std::vector<const char*>& evaderTermNames(EvaderReward kind);

/// The survival reward's weights.
struct SurvivalReward {
  static constexpr double kPerS = 1.0;          ///< per second flown (and per second left when the pursuer fails)
  static constexpr double kCaughtPenalty = 100.0;
};

class PursuitEvasionCore {
 public:
  /// `sets` must make target.path evader (else std::invalid_argument);
  /// step_rate_hz > 0: the scenario's pilot is the pursuer (EnvCore's built-in mode).
  PursuitEvasionCore(const std::optional<std::string>& scenario, const std::vector<std::string>& sets,
                     double max_episode_s, ActionKind action, RewardKind reward, bool normalized_actions,
                     double step_rate_hz, EvaderReward evader_reward);

  /// Reset options "set": refused (std::invalid_argument) when the evader's
  /// speed limit or path would change; otherwise EnvCore::configure.
  void configure(const std::vector<std::string>& extra);
  void reset(std::uint64_t seed);
  /// The evader's command (a desired velocity, world, m/s; with normalized
  /// actions each element in [-1, 1] times speed_max_mps), then one step.
  void step(const Action& pursuer, const Vec3& evader);

  EnvCore& env() { return env_; }
  const EnvCore& env() const { return env_; }
  bool builtinPursuer() const { return env_.builtinPilot(); }
  const sim::EvaderParams& evaderParams() const { return env_.scenario().target_evader; }
  double evaderSpeedMax() const { return env_.scenario().target_evader.speed_max_mps; }
  const std::array<double, kEvaderObsSize>& evaderObs() const { return eobs_; }
  double evaderReward() const { return ereward_; }
  /// The evader reward's terms (evaderTermNames), summing to evaderReward().
  const std::vector<double>& evaderTerms() const { return eterms_; }
  double evaderReturn() const { return ereturn_; }
  EvaderReward evaderRewardKind() const { return ereward_kind_; }
  /// The command flown in the last step (zero after reset: the evader cruises until commanded).
  const Vec3& evaderCommand() const { return ecommand_; }
  bool evaderCommanded() const { return commanded_; }
  Vec3 evaderPosition() const;
  Vec3 evaderVelocity() const;
  bool evaderAware() const { return eobs_[6] > 0.0; }
  BusyFlag& busy() { return busy_; }

 private:
  const sim::Evader& evader() const;
  void observeEvader();
  void rewardEvader(double flown_s);

  EnvCore env_;
  EvaderReward ereward_kind_;
  std::optional<std::string> scenario_file_;
  std::vector<std::string> sets_;
  std::array<double, kEvaderObsSize> eobs_{};
  double ereward_ = 0.0, ereturn_ = 0.0;
  std::vector<double> eterms_;
  Vec3 ecommand_ = Vec3::Zero();
  bool commanded_ = false;
  BusyFlag busy_{"PursuitEvasionEnv"};
};

}  // namespace rmpcatch::python
