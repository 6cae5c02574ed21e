#pragma once
// The engagement from a pad (issue 24 item 2; docs/FLIGHT.md "Pad, take-off
// and landing"): the phases of a flight that starts on the landing pad, and
// the reference the carrier flies in the phases that are not the pilot's.
// The flight asks it at each pilot period; it knows no MuJoCo (the flight
// hands it the carrier state, whether the cue has designated a track, the
// target estimate and whether the camera has its own track).
//
//   on_pad    motors idle, until the cue's first designation (or launch_at_s)
//   takeoff   straight up takeoff_height_m over the pad
//   outbound  at cruise speed to standoff_m under the designated track (its
//             estimate at its velocity), until the camera has the target or
//             the aim point is within handover_range_m
//   pursuit   the pilot flies (reset at the hand-over with the carrier's state)
//   capture   net physics: the target met the net, the flight brakes and holds
//   return    (return_home) back to return_height_m over the pad
//   landing   straight down onto the pad at landing_speed_mps
//   landed    the carrier touched the pad: the flight ends `landed`
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "rmpcatch/common/types.hpp"
#include "rmpcatch/estimation/target_estimator.hpp"
#include "rmpcatch/flight/approach_law.hpp"
#include "rmpcatch/flight/load_release.hpp"
#include "rmpcatch/flight/params.hpp"

namespace rmpcatch::flight {

enum class EngagementPhase { kOnPad, kTakeoff, kOutbound, kPursuit, kCapture, kReturn, kLanding, kLanded };
const char* engagementPhaseName(EngagementPhase p);

/// What the engagement records (docs/METRICS.md "Engagement"); NaN until it happens.
struct EngagementRecord {
  double cruise_speed_mps = 0.0;   ///< the outward flight's speed (auto: the top speed)
  double top_speed_mps = 0.0;      ///< levelTopSpeed_mps of the airframe
  double first_designation_s = std::numeric_limits<double>::quiet_NaN();
  double launch_s = std::numeric_limits<double>::quiet_NaN();
  double handover_s = std::numeric_limits<double>::quiet_NaN();
  bool handover_on_camera = false;  ///< the hand-over came from the camera's track (else the range)
  double capture_s = std::numeric_limits<double>::quiet_NaN();  ///< `caught` (net physics: held in the pocket)
  double touchdown_s = std::numeric_limits<double>::quiet_NaN();
  double touchdown_speed_mps = std::numeric_limits<double>::quiet_NaN();
  double touchdown_vertical_speed_mps = std::numeric_limits<double>::quiet_NaN();
  double pad_error_m = std::numeric_limits<double>::quiet_NaN();  ///< horizontal, carrier centre to pad centre
  /// The release (docs/FLIGHT.md "Release"): when the net let its load go, and the carried mass estimated then, kg.
  double released_s = std::numeric_limits<double>::quiet_NaN();
  double release_mass_estimate_kg = std::numeric_limits<double>::quiet_NaN();  ///< NaN before a full window
  ReleaseRule release_rule = ReleaseRule::kNone;  ///< which rule let it go (mass, distress)
};

class Engagement {
 public:
  /// `pad_rest` is the carrier's origin resting on the pad's centre; `top_speed_mps` the airframe's.
  Engagement(const MissionParams& params, const Vec3& pad_rest, double top_speed_mps);

  void reset(double yaw_rad);
  EngagementPhase phase() const { return phase_; }
  const EngagementRecord& record() const { return record_; }
  const MissionParams& params() const { return params_; }
  const Vec3& padRest() const { return pad_rest_; }
  /// On the pad: motors idle, the `lost` rule does not apply.
  bool onPad() const { return phase_ == EngagementPhase::kOnPad; }
  /// After the capture with return_home: the flight carries on (its `caught` is not the end).
  bool carriesHome() const { return params_.return_home; }

  /// What the engagement sees at a pilot period.
  struct Input {
    double t_s = 0.0;
    const CarrierState* carrier = nullptr;
    bool designated = false;                          ///< the cue has a designated track
    const estimation::TargetTrack* target = nullptr;  ///< the feed's estimate (camera or cue), or null
    bool camera_track = false;                        ///< the camera's own track is valid
    /// The reference the controller flies now, at t_s: the engagement's laws
    /// go on from it while the carrier is within kReanchor_m of it (so the
    /// controller's position error, and its feedback, carry over: a carried
    /// target's weight is held by them), else from the carrier's state.
    const TrajectoryPoint* reference = nullptr;
  };
  static constexpr double kReanchor_m = 1.0;
  /// Advances the phases; true when the engagement flies this period (`out`
  /// then holds its reference, or stays empty on the pad), false when the
  /// pilot does. `handed_over` is set on the period the pilot takes over.
  bool steer(const Input& in, Trajectory& out, bool& handed_over);
  /// The flight's `caught` (net physics: the target held in the pocket): the
  /// return begins at the next period when return_home.
  void onCaught(double t_s);
  /// The target met the net (net physics): the flight brakes, the pilot stops.
  void onNetEntry() {
    if (phase_ == EngagementPhase::kPursuit) phase_ = EngagementPhase::kCapture;
  }
  /// Caught and carried home, not released: the release rule watches (the return and the landing).
  bool carrying() const {
    return params_.return_home && !std::isnan(record_.capture_s) && std::isnan(record_.released_s) &&
           (phase_ == EngagementPhase::kReturn || phase_ == EngagementPhase::kLanding);
  }
  /// The distress rule watches from the net entry (the capture, where a wedged
  /// target first tips the carrier) while carrying, until a release.
  bool distressWatched() const {
    return params_.return_home && std::isnan(record_.released_s) &&
           (phase_ == EngagementPhase::kCapture || carrying());
  }
  bool released() const { return !std::isnan(record_.released_s); }
  /// The net let its load go at t_s (the carrier flies on home alone).
  void onRelease(double t_s, double mass_estimate_kg, ReleaseRule rule) {
    record_.released_s = t_s;
    record_.release_mass_estimate_kg = mass_estimate_kg;
    record_.release_rule = rule;
  }
  /// The carrier touched the pad at t_s with `carrier` (after the step): true
  /// when that is the landing (the flight ends `landed`).
  bool onPadContact(double t_s, const CarrierState& carrier);

 private:
  MissionParams params_;
  Vec3 pad_rest_;
  double yaw_ = 0.0;
  EngagementPhase phase_ = EngagementPhase::kOnPad;
  EngagementRecord record_;
  ApproachLimits outbound_, back_, landing_;
};

}  // namespace rmpcatch::flight
