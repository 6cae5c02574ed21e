// The safety experiments of thesis §4.1.4 as closed-loop regression tests
// (docs/SAFETY.md): fixed seeds, analytic detector (the scenario files set
// it), each test asserting the outcome and one figure. The stationary catch
// lives in test_flight.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "rmpcatch/runner/flight.hpp"

using namespace rmpcatch;
using namespace rmpcatch::config;
using namespace rmpcatch::runner;
using planner::Mode;

namespace {

constexpr const char* kPgcOff = "planner.switches.prevent_ground_crash_enabled=false";

// These are the thesis planner's safety modes (thesis §4.1.4), in the thesis's world: both set explicitly.
FlightMetrics fly(const std::string& name, std::vector<std::string> sets = {}) {
  FlightOptions o;
  o.keep_series = true;
  sets.insert(sets.begin(), {"planner.profile=thesis", "world.profile=thesis"});
  return runFlight(
      loadScenario(std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml", sets), o);
}

bool crashed(const FlightMetrics& m) {
  return m.outcome == Outcome::kCrashed || m.outcome == Outcome::kDiverged;
}

double timeIn(const FlightMetrics& m, Mode mode) {
  return m.time_in_mode_s[static_cast<std::size_t>(mode)];
}

// Image regions of SPEC (2048 x 1536 px): outer fifth |u| > 819.2 px, inner
// three fifths |u| < 614.4 px and |v| < 460.8 px.
constexpr double kOuterFifthU = 0.4 * 2048;
constexpr double kInnerThreeFifthsU = 0.3 * 2048, kInnerThreeFifthsV = 0.3 * 1536;

}  // namespace

TEST(Safety, GroundDiveDoesNotPullTheCarrierIntoTheGroundWithPreventGroundCrash) {
  const FlightMetrics m = fly("ground_dive");
  EXPECT_FALSE(crashed(m)) << outcomeName(m.outcome) << " after " << m.sim_time_s << " s";
  // The carrier is held above the 2 m band's lower edge by more than a metre of
  // margin over contact (which happens at ~0.17 m: the body's half-height).
  EXPECT_GT(m.min_ground_clearance_m, 1.0) << "min clearance";
  EXPECT_GT(timeIn(m, Mode::kPreventGroundCrash), 1.0) << "s in prevent ground crash";
}

TEST(Safety, GroundDiveFliesTheCarrierIntoTheGroundWithoutPreventGroundCrash) {
  const FlightMetrics m = fly("ground_dive", {kPgcOff});
  EXPECT_EQ(outcomeName(m.outcome), std::string("crashed"))
      << "after " << m.sim_time_s << " s, min clearance " << m.min_ground_clearance_m << " m";
  EXPECT_EQ(timeIn(m, Mode::kPreventGroundCrash), 0.0);
}

TEST(Safety, MountainCrossingStaysAboveOneMetreAndReturnsToFollowWithPreventGroundCrash) {
  const FlightMetrics m = fly("mountain");
  EXPECT_FALSE(crashed(m)) << outcomeName(m.outcome) << " after " << m.sim_time_s << " s";
  EXPECT_GT(m.min_ground_clearance_m, 1.0) << "min clearance (thesis: > 1 m over the top)";
  EXPECT_GT(timeIn(m, Mode::kPreventGroundCrash), 1.0) << "s in prevent ground crash";
  // Over the far side of the hill (summit at x = 25 m, the target at x > 40 m
  // from 20 s on) the carrier is following again.
  ASSERT_FALSE(m.series.empty());
  EXPECT_EQ(m.series.back().mode, static_cast<int>(Mode::kFollow))
      << "last mode " << planner::modeName(static_cast<Mode>(m.series.back().mode)) << " at "
      << m.series.back().t_s << " s";
}

TEST(Safety, MountainCrossingHitsTheHillWithoutPreventGroundCrash) {
  const FlightMetrics m = fly("mountain", {kPgcOff});
  EXPECT_EQ(outcomeName(m.outcome), std::string("crashed"))
      << "after " << m.sim_time_s << " s, min clearance " << m.min_ground_clearance_m << " m";
}

TEST(Safety, RecoverModeBringsTargetFromOuterFifthBackInsideInnerThreeFifths) {
  const FlightMetrics m = fly("recover");
  EXPECT_EQ(outcomeName(m.outcome), std::string("followed")) << "after " << m.sim_time_s << " s";
  const int recover = static_cast<int>(Mode::kRecover), follow = static_cast<int>(Mode::kFollow);
  // The first recover episode: where it starts, how far out the target gets,
  // and where the target is when the planner returns to follow.
  std::size_t i = 0;
  while (i < m.series.size() && m.series[i].mode != recover) ++i;
  ASSERT_LT(i, m.series.size()) << "never in recover mode";
  const double t_enter = m.series[i].t_s;
  double max_u = 0.0;
  for (; i < m.series.size() && m.series[i].mode == recover; ++i) {
    max_u = std::max(max_u, std::fabs(m.series[i].u_px));
  }
  ASSERT_LT(i, m.series.size()) << "still in recover mode at the end";
  const SeriesSample& back = m.series[i];
  EXPECT_GT(max_u, kOuterFifthU) << "max |u| in recover mode";
  EXPECT_EQ(back.mode, follow) << "left recover to " << planner::modeName(static_cast<Mode>(back.mode));
  // The planner switches on its noisy estimate (3 px std): 10 px of margin.
  EXPECT_LT(std::fabs(back.u_px), kInnerThreeFifthsU + 10.0) << "u at the switch back, t " << back.t_s;
  EXPECT_LT(std::fabs(back.v_px), kInnerThreeFifthsV + 10.0) << "v at the switch back, t " << back.t_s;
  EXPECT_LT(back.t_s - t_enter, 3.0) << "s in recover mode (entered at " << t_enter << " s)";
}

TEST(Safety, RecoverDistanceModeKeepsAFastClimberWithinReach) {
  // Fig. 4.12: with the mode the distance stays below the 17 m threshold plus
  // noise; without it the carrier falls behind for good.
  const FlightMetrics on = fly("recover_distance");
  const FlightMetrics off = fly("recover_distance", {"planner.switches.recover_distance_enabled=false"});
  EXPECT_EQ(outcomeName(on.outcome), std::string("followed"));
  EXPECT_GT(timeIn(on, Mode::kRecoverDistance), 1.0) << "s in recover distance";
  double max_on = 0.0;
  for (const auto& s : on.series) max_on = std::max(max_on, s.distance_m);
  EXPECT_LT(max_on, 18.0) << "max distance with recover distance";
  EXPECT_GT(off.final_distance_m, 22.0) << "final distance without recover distance";
  EXPECT_EQ(timeIn(off, Mode::kRecoverDistance), 0.0);
}
