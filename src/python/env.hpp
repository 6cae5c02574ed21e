#pragma once
// The C++ side of rmpcatch.env (docs/PYTHON.md "Environment"): one flight
// flown by an ActionPilot, stepped one action period (= pilot period) at a
// time, with its observation vector and reward computed here; and N of them
// stepped on C++ threads. Nothing here touches Python: the bindings release
// the GIL around reset()/step().
#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "action_pilot.hpp"
#include "busy.hpp"
#include "rmpcatch/runner/flight.hpp"
#include "rmpcatch/config/scenario.hpp"
#include "rmpcatch/flight/observer.hpp"
#include "rmpcatch/flight/policy_io.hpp"
#include "rmpcatch/flight/resources.hpp"
#include "rmpcatch/render/small_picture.hpp"
#include "rmpcatch/render/video.hpp"

namespace rmpcatch::python {

/// Observation layout (docs/PYTHON.md has the table): the flight layer's
/// policy observation (flight/policy_io.hpp), which the learned pilot reads too.
inline constexpr int kObsSize = flight::kPolicyObservationSize;
using ObsElement = flight::PolicyObservationElement;
const std::array<ObsElement, kObsSize>& observationLayout();

/// The named rewards (docs/PYTHON.md "Reward"): "catch" (the default) and
/// "distance" (the first one, kept to compare against).
enum class RewardKind { kCatch, kDistance };
/// "catch" or "distance"; throws std::invalid_argument naming both otherwise.
RewardKind rewardKindOf(const std::string& name);
const char* rewardKindName(RewardKind kind);

/// The reward's terms, in this order (info["reward_terms"]); the reward is their sum.
inline constexpr int kRewardTerms = 5;
const std::array<const char*, kRewardTerms>& rewardTermNames();
using RewardTerms = std::array<double, kRewardTerms>;

/// The "catch" reward's weights (docs/PYTHON.md "Reward").
struct CatchReward {
  static constexpr double kScale_m = 20.0;        ///< D: distances are clipped to it
  static constexpr double kProgressPerM = 1.0;    ///< w_p: per metre closed (potential -w_p min(d, D))
  static constexpr double kDistancePerS = 1.0;    ///< w_d: per second at d >= D (-w_d min(d/D, 1) dt)
  static constexpr double kTrackingPerS = 1.0;    ///< w_v: per second while the estimator tracks
  static constexpr double kCatchBonus = 100.0;    ///< B
  static constexpr double kFailurePenalty = 100.0;  ///< P
  /// c: the time left is paid (catch) or charged (failure) at the spread of the per-second terms.
  static constexpr double kTimeLeftPerS = kDistancePerS + kTrackingPerS;
};

/// The "distance" reward's terminal rewards.
inline constexpr double kCaughtBonus = 100.0;
inline constexpr double kFailurePenalty = -100.0;

/// What render() draws: the chase video's view or the upward camera (with the camera video's overlay).
enum class View { kChase, kCamera };
/// The image observation's tessellation (render::SmallPictureParams; the scene's own is 28/16/4).
inline constexpr int kImageSlices = 8, kImageStacks = 4, kImageQuads = 1;

class EnvCore {
 public:
  /// The scenario's flight (None: the embedded default) with an ActionPilot of `action`; sets must already
  /// hold sim.planner_rate_hz (the action rate). max_episode_s <= 0: the
  /// scenario's duration only. Throws ConfigError.
  ///
  /// step_rate_hz > 0 (PursuitEvasionEnv's built-in pursuer): the scenario's
  /// own pilot (pilot.kind) flies instead of an ActionPilot, at its own rate,
  /// and a step is 1/step_rate_hz (which must divide the physics rate, else
  /// std::invalid_argument naming action_rate_hz); the action is ignored.
  EnvCore(const std::optional<std::string>& scenario, const std::vector<std::string>& sets, double max_episode_s,
          ActionKind action = ActionKind::kAcceleration, RewardKind reward = RewardKind::kCatch,
          bool normalized_actions = false, double step_rate_hz = 0.0);

  /// Rebuilds the flight with the constructor's sets followed by `extra`
  /// (reset options "set"), unless `extra` is what it flies already. Throws
  /// ConfigError for a bad key or value, std::invalid_argument when the action
  /// box would change (keys of the envelope or the rate limits).
  void configure(const std::vector<std::string>& extra);
  const std::vector<std::string>& extraSets() const { return extra_; }

  /// Starts an episode with `seed`; the observation is that at t = 0.
  void reset(std::uint64_t seed);
  /// Sets the action, flies one action period (or until the flight ends) and
  /// computes observation, reward, terminated and truncated.
  void step(const Action& action);

  bool started() const { return started_; }
  bool done() const { return terminated_ || truncated_; }
  const std::array<double, kObsSize>& obs() const { return obs_; }
  double reward() const { return reward_; }
  const RewardTerms& rewardTerms() const { return terms_; }
  RewardKind rewardKind() const { return reward_kind_; }
  bool normalizedActions() const { return normalized_; }
  bool terminated() const { return terminated_; }
  bool truncated() const { return truncated_; }
  std::uint64_t seed() const { return seed_; }
  double time_s() const { return flight_->time_s(); }
  const char* outcome() const { return flight::outcomeName(flight_->outcome()); }
  const std::string& error() const { return error_; }
  Vec3 targetPosition() const { return flight_->targetPosition(); }
  Vec3 carrierPosition() const { return flight_->world().carrierState().p_world; }
  double distance_m() const { return distance_m_; }
  Action appliedAction() const { return pilot_ ? pilot_->appliedAction() : Action::Zero(); }
  ActionKind actionKind() const { return action_kind_; }
  /// The scenario's own pilot flies (step_rate_hz > 0), not the action.
  bool builtinPilot() const { return step_rate_hz_ > 0.0; }
  int actionSize() const { return python::actionSize(actionKind()); }
  /// The action space's box (first actionSize() elements), from the nominal envelope.
  const Action& actionLow() const { return action_low_; }
  const Action& actionHigh() const { return action_high_; }
  /// The envelope the pilot was last told (before the first reset: the nominal one).
  const AccelerationEnvelope& envelope() const { return flight_->envelope(); }
  double actionPeriod_s() const { return static_cast<double>(period_ticks_) * flight_->timestep_s(); }
  double episodeLimit_s() const;
  long episodeSteps() const { return steps_; }
  double episodeReturn() const { return return_; }
  const config::ScenarioParams& scenario() const { return scenario_; }
  const flight::Flight& flight() const { return *flight_; }
  /// The same, for PursuitEvasionEnv's evader command (between steps only).
  flight::Flight& mutableFlight() { return *flight_; }
  /// The picture of `view` now, `width` x `height` RGB8, top row first (the
  /// chase view decorated as chase.mp4, the upward camera with camera.mp4's
  /// overlay; video.* keys as for videos). The chase framing's filter starts
  /// again at each reset, so a seed gives the same pictures. Throws RenderError.
  const render::Image& picture(View view, int width, int height);
  /// The image observation from the next reset on: the upward camera, no
  /// overlay, size x size (top row first, RGB8; 0: none), drawn by a
  /// render::SmallPicture (its own small context: directly at size x size, coarse
  /// tessellation kImageSlices/kImageStacks/kImageQuads, geoms outside the view
  /// culled, the sky painted on the CPU from the skybox texture where nothing was
  /// drawn). The picture is that of the newest camera frame (the pose when the
  /// frame was taken), drawn once per observation that has a new frame and held
  /// between frames; at reset, and when the flight has no camera, the pose now at
  /// every observation. sky false: black where nothing was drawn.
  void setImageObservation(int size, bool sky = true);
  /// Pictures drawn for the image observation since the env was made.
  long imageRenders() const { return image_renders_; }
  int imageSize() const { return image_size_; }
  const std::vector<std::uint8_t>& image() const { return image_; }
  /// Claimed by the bindings' reset/step (CatchEnv; busy.hpp).
  BusyFlag& busy() { return busy_; }

 private:
  void observe();
  void observeImage();
  void build(const std::vector<std::string>& sets);
  void computeReward(double flown_s);

  std::optional<std::string> scenario_file_;
  std::vector<std::string> sets_, extra_;
  double max_episode_s_ = 0.0;
  ActionKind action_kind_;
  RewardKind reward_kind_;
  bool normalized_ = false;
  double step_rate_hz_ = 0.0;  // > 0: the scenario's pilot flies, a step is 1/step_rate_hz_
  config::ScenarioParams scenario_;
  // The compiled scenes (and renderer) kept across rebuilds by configure(): a
  // scenario key that leaves the model as it is does not compile it again.
  // Declared before flight_, so it outlives it.
  flight::FlightResources resources_;
  std::unique_ptr<flight::Flight> flight_;
  ActionPilot* pilot_ = nullptr;  // owned by flight_; null with a built-in pilot
  std::uint64_t period_ticks_ = 1;
  Action action_low_ = Action::Zero(), action_high_ = Action::Zero();
  std::uint64_t limit_ticks_ = 0;  // 0: none but the scenario's
  bool started_ = false, terminated_ = false, truncated_ = false;
  std::uint64_t seed_ = 0;
  std::array<double, kObsSize> obs_{};
  double reward_ = 0.0, distance_m_ = 0.0, return_ = 0.0;
  RewardTerms terms_{};
  double potential_ = 0.0;  // the catch reward's -w_p min(d, D) after the last step
  long steps_ = 0;
  std::string error_;
  // Pictures (render()) and the image observation.
  std::unique_ptr<render::FlightVideo> pictures_;  // remade at each reset (the chase framing's state)
  render::Image picture_;
  int image_size_ = 0;
  bool image_sky_ = true;
  render::KinematicsMirror image_mirror_;
  // Poses image_mirror_ at each camera frame (attached to every flight built).
  struct FrameMirror : flight::FlightObserver {
    EnvCore* env = nullptr;
    void onCameraFrame(const flight::Flight& f, const Detection& raw, const Detection& measured) override;
  } frame_mirror_;
  bool image_frame_due_ = false;  // a camera frame posed image_mirror_ since the last picture
  bool image_now_ = false;        // reset: draw the pose now
  long image_renders_ = 0;
  std::unique_ptr<render::SmallPicture> image_picture_;  // made with the image observation
  std::vector<std::uint8_t> image_;
  BusyFlag busy_{"CatchEnv"};
};

/// Runs job(w) for w = 0..n-1 on n threads (w = 0 on the caller's), waits for
/// all. Threads are kept between calls; between two calls a thread spins for a
/// short while (kSpin) before it sleeps, so that a caller stepping at a high
/// rate does not pay a wake-up per call.
class ThreadTeam {
 public:
  explicit ThreadTeam(int n);
  ~ThreadTeam();
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;
  int size() const { return n_; }
  void run(const std::function<void(int)>& job);

 private:
  void loop(int w);
  int n_;
  std::vector<std::thread> threads_;
  std::mutex mu_;
  std::condition_variable start_cv_, done_cv_;
  std::atomic<const std::function<void(int)>*> job_{nullptr};
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> quit_{false};
  std::vector<std::exception_ptr> errors_;
};

/// The seed of the episode after one flown with `seed` (reset() without a seed, auto-reset).
std::uint64_t nextEpisodeSeed(std::uint64_t seed);

}  // namespace rmpcatch::python
