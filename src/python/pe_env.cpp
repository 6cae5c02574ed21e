#include "pe_env.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "bindings.hpp"
#include "convert.hpp"

namespace rmpcatch::python {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

const std::array<ObsElement, kEvaderObsSize>& evaderObservationLayout() {
  static const std::array<ObsElement, kEvaderObsSize> layout = {{
      {"evader_x", "m", -kInf, kInf},
      {"evader_y", "m", -kInf, kInf},
      {"evader_z", "m", -kInf, kInf},
      {"evader_vx", "m/s", -kInf, kInf},
      {"evader_vy", "m/s", -kInf, kInf},
      {"evader_vz", "m/s", -kInf, kInf},
      {"carrier_sensed", "1", 0.0, 1.0},
      {"carrier_rel_x", "m", -kInf, kInf},
      {"carrier_rel_y", "m", -kInf, kInf},
      {"carrier_rel_z", "m", -kInf, kInf},
      {"carrier_rel_vx", "m/s", -kInf, kInf},
      {"carrier_rel_vy", "m/s", -kInf, kInf},
      {"carrier_rel_vz", "m/s", -kInf, kInf},
      {"floor_room_m", "m", -kInf, kInf},
      {"ceiling_room_m", "m", -kInf, kInf},
  }};
  return layout;
}

EvaderReward evaderRewardOf(const std::string& name) {
  if (name == "zero_sum") return EvaderReward::kZeroSum;
  if (name == "survival") return EvaderReward::kSurvival;
  throw std::invalid_argument("evader_reward: must be 'zero_sum' or 'survival' (or a reward_fn), got '" + name + "'");
}

const char* evaderRewardName(EvaderReward kind) { return kind == EvaderReward::kZeroSum ? "zero_sum" : "survival"; }

const std::vector<const char*>& evaderTermNames(EvaderReward kind) {
  static const std::vector<const char*> zero_sum(rewardTermNames().begin(), rewardTermNames().end());
  static const std::vector<const char*> survival = {"survival", "caught", "pursuer_failure"};
  return kind == EvaderReward::kZeroSum ? zero_sum : survival;
}

PursuitEvasionCore::PursuitEvasionCore(const std::optional<std::string>& scenario, const std::vector<std::string>& sets,
                                       double max_episode_s, ActionKind action, RewardKind reward,
                                       bool normalized_actions, double step_rate_hz, EvaderReward evader_reward)
    : env_(scenario, sets, max_episode_s, action, reward, normalized_actions, step_rate_hz),
      ereward_kind_(evader_reward), scenario_file_(scenario), sets_(sets),
      eterms_(evaderTermNames(evader_reward).size(), 0.0) {
  if (env_.scenario().target_path.kind != sim::PathKind::kEvader) {
    throw std::invalid_argument("PursuitEvasionEnv: target.path must be evader (the intruder is the evader agent), got '" +
                                std::string(sim::pathKindName(env_.scenario().target_path.kind)) + "'");
  }
}

void PursuitEvasionCore::configure(const std::vector<std::string>& extra) {
  if (extra == env_.extraSets()) return;
  std::vector<std::string> all = sets_;
  all.insert(all.end(), extra.begin(), extra.end());
  const config::ScenarioParams s = config::loadScenario(scenarioArg(scenario_file_), all);  // ConfigError first
  if (s.target_path.kind != sim::PathKind::kEvader) {
    throw std::invalid_argument("options: set makes target.path '" + std::string(sim::pathKindName(s.target_path.kind)) +
                                "': PursuitEvasionEnv's target is the evader agent");
  }
  if (s.target_evader.speed_max_mps != evaderSpeedMax()) {
    throw std::invalid_argument(
        "options: set changes target.evader.speed_max_mps, the evader's action space; set it when the env is made "
        "(overrides=)");
  }
  env_.configure(extra);
}

const sim::Evader& PursuitEvasionCore::evader() const {
  const sim::Evader* e = env_.flight().scene().evader();
  if (!e) throw std::logic_error("PursuitEvasionEnv: no evader (reset first)");
  return *e;
}

Vec3 PursuitEvasionCore::evaderPosition() const { return evader().position(); }
Vec3 PursuitEvasionCore::evaderVelocity() const { return evader().velocity(); }

void PursuitEvasionCore::reset(std::uint64_t seed) {
  env_.reset(seed);
  ereward_ = ereturn_ = 0.0;
  std::fill(eterms_.begin(), eterms_.end(), 0.0);
  ecommand_ = Vec3::Zero();
  commanded_ = false;
  observeEvader();
}

void PursuitEvasionCore::step(const Action& pursuer, const Vec3& cmd) {
  if (!env_.started()) throw std::logic_error("env: step() before reset()");
  if (env_.done()) throw std::logic_error("env: step() after the episode ended (terminated or truncated): call reset()");
  sim::Evader* e = env_.mutableFlight().mutableScene().mutableEvader();
  const double vmax = evaderSpeedMax();
  Vec3 v = cmd;
  if (env_.normalizedActions()) {
    for (int i = 0; i < 3; ++i) v[i] = std::clamp(cmd[i], -1.0, 1.0) * vmax;
  }
  e->setCommand(v);
  ecommand_ = e->command();
  commanded_ = true;
  const std::uint64_t k0 = env_.flight().tick();
  env_.step(pursuer);
  observeEvader();
  rewardEvader(static_cast<double>(env_.flight().tick() - k0) * env_.flight().timestep_s());
  ereturn_ += ereward_;
}

void PursuitEvasionCore::observeEvader() {
  const flight::Flight& f = env_.flight();
  const sim::Evader& e = evader();
  const CarrierState c = f.world().carrierState();  // what the evader's next step is told
  Vec3 sp = Vec3::Zero(), sv = Vec3::Zero();
  const bool aware = e.sense(f.scene().time_s(), c.p_world, c.v_world, sp, sv);
  double* o = eobs_.data();
  for (int i = 0; i < 3; ++i) {
    o[i] = e.position()[i];
    o[3 + i] = e.velocity()[i];
    o[7 + i] = aware ? sp[i] - e.position()[i] : 0.0;
    o[10 + i] = aware ? sv[i] - e.velocity()[i] : 0.0;
  }
  o[6] = aware ? 1.0 : 0.0;
  o[13] = e.position().z() - e.params().floor_z_m;
  o[14] = e.params().ceiling_z_m - e.position().z();
  for (double& x : eobs_) {
    if (!std::isfinite(x)) x = 0.0;  // a diverged flight's carrier; it has ended
  }
}

void PursuitEvasionCore::rewardEvader(double flown_s) {
  std::fill(eterms_.begin(), eterms_.end(), 0.0);
  if (ereward_kind_ == EvaderReward::kZeroSum) {
    const RewardTerms& t = env_.rewardTerms();
    for (int k = 0; k < kRewardTerms; ++k) eterms_[static_cast<std::size_t>(k)] = -t[k];
  } else {
    const bool ended = env_.terminated();
    const bool caught = ended && env_.flight().outcome() == flight::Outcome::kCaught;
    eterms_[0] = SurvivalReward::kPerS * flown_s;
    if (caught) eterms_[1] = -SurvivalReward::kCaughtPenalty;
    if (ended && !caught) {
      eterms_[2] = SurvivalReward::kPerS * std::max(0.0, env_.episodeLimit_s() - env_.time_s());
    }
  }
  ereward_ = 0.0;
  for (double t : eterms_) ereward_ += t;
}

}  // namespace rmpcatch::python
