// The direct rate path (issue 11): a rate pilot's body-rate + collective-thrust
// set point flown by the controller's rate loop and allocation alone, in the
// MuJoCo world. The rates are measured from the carrier's true angular velocity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "rmpcatch/flight/flight.hpp"

using namespace rmpcatch;
using namespace rmpcatch::flight;

namespace {

/// Flies one fixed set point; thrust_per_weight scales the airframe's weight m g.
class FixedRatePilot : public Pilot {
 public:
  FixedRatePilot(const Vec3& rate_body_radps, double thrust_per_weight)
      : rate_(rate_body_radps), thrust_per_weight_(thrust_per_weight) {}
  std::string kind() const override { return "fixed-rate"; }
  bool usesCamera() const override { return false; }
  bool fliesRates() const override { return true; }
  void reset(const PilotSetup& setup) override {
    weight_n_ = setup.envelope.mass_kg * setup.envelope.gravity_mps2;
    calls = 0;
  }
  bool plan(const PilotInput&, Trajectory&) override {
    ADD_FAILURE() << "plan() called on a rate pilot";
    return false;
  }
  bool command(const PilotInput&, control::RateThrustCommand& out) override {
    ++calls;
    out.rate_body_radps = rate_;
    out.collective_thrust_n = thrust_per_weight_ * weight_n_;
    return true;
  }
  int calls = 0;

 private:
  Vec3 rate_;
  double thrust_per_weight_;
  double weight_n_ = 0.0;
};

FlightParams rateParams(double duration_s) {
  FlightParams p;
  p.duration_s = duration_s;
  p.catch_enabled = false;
  return p;
}

struct RateRun {
  double max_dz_m = 0.0;       ///< |z - z0| over the flight
  double max_tilt_rad = 0.0;
  Vec3 mean_omega = Vec3::Zero();  ///< mean body rate over [from_s, to_s]
  Vec3 max_abs_omega = Vec3::Zero();
};

RateRun flyRates(Flight& f, double from_s, double to_s) {
  f.reset(1);
  RateRun r;
  const double z0 = f.world().carrierState().p_world.z();
  long n = 0;
  while (f.step()) {
    const CarrierState s = f.world().carrierState();
    r.max_dz_m = std::max(r.max_dz_m, std::fabs(s.p_world.z() - z0));
    const Vec3 up = s.q_world_body.toRotationMatrix().col(2);
    r.max_tilt_rad = std::max(r.max_tilt_rad, std::acos(std::clamp(up.z(), -1.0, 1.0)));
    r.max_abs_omega = r.max_abs_omega.cwiseMax(s.omega_body.cwiseAbs());
    if (f.time_s() >= from_s && f.time_s() <= to_s) {
      r.mean_omega += s.omega_body;
      ++n;
    }
  }
  if (n > 0) r.mean_omega /= static_cast<double>(n);
  return r;
}

}  // namespace

TEST(RatePilot, ZeroRatesWithHoverThrustHoldAltitudeForTwoSeconds) {
  auto owned = std::make_unique<FixedRatePilot>(Vec3::Zero(), 1.0);
  FixedRatePilot* pilot = owned.get();
  Flight f(rateParams(2.0), std::move(owned));
  ASSERT_TRUE(f.fliesRates());
  const RateRun r = flyRates(f, 0.0, 2.0);
  std::printf("[ rate hover ] max |dz| %.3g m, max tilt %.3g deg, max |w| %.3g rad/s\n", r.max_dz_m,
              r.max_tilt_rad * 180.0 / M_PI, r.max_abs_omega.maxCoeff());
  EXPECT_EQ(f.outcome(), Outcome::kFollowed);
  EXPECT_LT(r.max_dz_m, 0.01);
  EXPECT_LT(r.max_tilt_rad, 0.01 * M_PI / 180.0);
  EXPECT_EQ(pilot->calls, 20);  // 10 Hz pilot over 2 s
  // The controller flew the set point, not a trajectory.
  EXPECT_NEAR(f.control().collective_thrust_n, f.world().vehicle().mass_kg * f.world().vehicle().gravity_mps2, 1e-9);
  EXPECT_EQ(f.control().rate_cmd_body, Vec3::Zero());
}

TEST(RatePilot, ConstantRollRateCommandGivesThatRollRate) {
  const double p_cmd = 1.0;  // rad/s, inside the 5 rad/s limit
  Flight f(rateParams(0.8), std::make_unique<FixedRatePilot>(Vec3(p_cmd, 0.0, 0.0), 1.0));
  const RateRun r = flyRates(f, 0.3, 0.8);  // after the rate loop (20 /s) and the motors have settled
  std::printf("[ roll rate ] mean body rate (%.4f, %.4f, %.4f) rad/s for p = %.1f\n", r.mean_omega.x(),
              r.mean_omega.y(), r.mean_omega.z(), p_cmd);
  EXPECT_NEAR(r.mean_omega.x(), p_cmd, 0.03 * p_cmd);
  EXPECT_NEAR(r.mean_omega.y(), 0.0, 0.02);
  EXPECT_NEAR(r.mean_omega.z(), 0.0, 0.02);
  EXPECT_EQ(f.control().rate_cmd_body, Vec3(p_cmd, 0.0, 0.0));
}

TEST(RatePilot, RatesBeyondTheLimitAreClampedToIt) {
  FlightParams p = rateParams(0.6);
  const Vec3 limit = p.controller.rate_limit_radps;  // (5, 5, 2) by default
  Flight f(p, std::make_unique<FixedRatePilot>(Vec3(3.0 * limit.x(), 0.0, -3.0 * limit.z()), 1.0));
  const RateRun r = flyRates(f, 0.35, 0.6);
  std::printf("[ clamped ] mean body rate (%.4f, %.4f, %.4f) rad/s, limit (%.1f, %.1f, %.1f)\n", r.mean_omega.x(),
              r.mean_omega.y(), r.mean_omega.z(), limit.x(), limit.y(), limit.z());
  EXPECT_EQ(f.control().rate_cmd_body, Vec3(limit.x(), 0.0, -limit.z()));
  EXPECT_NEAR(r.mean_omega.x(), limit.x(), 0.05 * limit.x());
  EXPECT_LT(r.max_abs_omega.x(), 1.1 * limit.x());  // never near the 3x asked for
  EXPECT_LT(r.max_abs_omega.z(), 1.1 * limit.z());
}

TEST(RatePilot, ThrustIsClampedIntoZeroToTheCollectiveLimit) {
  Flight f(rateParams(0.1), std::make_unique<FixedRatePilot>(Vec3::Zero(), -1.0));
  f.reset(1);
  f.step();
  EXPECT_EQ(f.control().collective_thrust_n, 0.0);
  EXPECT_TRUE(f.control().thrust_limited);
  Flight g(rateParams(0.1), std::make_unique<FixedRatePilot>(Vec3::Zero(), 10.0));
  g.reset(1);
  g.step();
  EXPECT_EQ(g.control().collective_thrust_n, g.controller().thrustLimits().collective_max_n);
}
