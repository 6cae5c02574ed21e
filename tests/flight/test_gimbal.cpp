// The pointed camera (camera.gimbal) in the flight: a carrier holding still
// under a target that flies away sideways loses it with the fixed upward
// camera and keeps it with the gimbal, whose estimate (back-projected through
// the gimbal's known angles) stays on the truth; pilots that fly on the
// body-frame pixels refuse it.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "flight_helpers.hpp"

using namespace rmpcatch;
using namespace rmpcatch::flight;

namespace {

// The carrier holds (0, 0, 10); the target starts 5 m above it, 0.5 m aside,
// and flies along +x at 3 m/s, level: it leaves the fixed camera's ±34 deg
// (SPEC camera) after ~1 s and reaches 72 deg off the vertical at 5 s.
FlightParams sideways(bool gimbal) {
  FlightParams p;
  p.duration_s = 5.0;
  p.perception.detector = PerceptionParams::Detector::kAnalytic;
  p.perception.noise.enabled = false;
  p.perception.gimbal.enabled = gimbal;
  p.target_start = FlightParams::TargetStart::kAbsolute;
  p.target_position = Vec3(0.5, 0, 15);
  p.target_path.kind = sim::PathKind::kLinear;
  p.target_path.speed_mps = 3.0;
  p.target_path.phi_min_rad = p.target_path.phi_max_rad = 0.0;
  p.target_path.theta_min_rad = p.target_path.theta_max_rad = M_PI / 2.0;
  p.catch_enabled = false;
  return p;
}

}  // namespace

TEST(GimbalFlight, KeepsASidewaysTargetInViewThatTheFixedCameraLoses) {
  {
    Flight fixed(sideways(false), std::make_unique<flight_test::RecordingPilot>());
    const FlightMetrics m = flight_test::fly(fixed, 1);
    EXPECT_EQ(m.outcome, Outcome::kLost);
    EXPECT_LT(m.sim_time_s, 3.0);
  }
  Flight pointed(sideways(true), std::make_unique<flight_test::RecordingPilot>());
  pointed.reset(1);
  double worst_error_m = 0.0, last_t = 0.0;
  while (pointed.step()) {
    const double t = pointed.time_s();
    const estimation::TargetTrack tr = pointed.targetTrackMean(t);
    if (t > 1.0 && tr.valid()) worst_error_m = std::max(worst_error_m, (tr.p_world - pointed.targetPosition()).norm());
    last_t = t;
  }
  EXPECT_EQ(pointed.outcome(), Outcome::kFollowed) << outcomeName(pointed.outcome());  // catching is off
  EXPECT_NEAR(last_t, 5.0, 0.01);
  EXPECT_GT(pointed.lastValidDetection_s(), 4.9);  // in view to the end, 72 deg off the vertical
  // Through the gimbal's known angles the estimate stays on the truth (a frame
  // back-projected as if the camera looked up would put it metres off).
  EXPECT_LT(worst_error_m, 0.2);
  RecordProperty("worst_error_m", std::to_string(worst_error_m));
}

TEST(GimbalFlight, PilotsFlyingOnBodyFramePixelsRefuseIt) {
  FlightParams p = sideways(true);
  p.pilot.kind = "rmp";
  try {
    Flight f(p);
    FAIL() << "expected a ParamError";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), "camera.gimbal.enabled");
  }
  p.pilot.kind = "interceptor";
  EXPECT_NO_THROW(Flight f(p));
}
