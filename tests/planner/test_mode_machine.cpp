// The mode state machine, one table row per switch rule, hysteresis band and
// priority of SPEC "Flight modes" (thesis §3.5.4). Image 2048 x 1536 px:
// inner fifth |u| < 204.8, |v| < 153.6; inner three fifths |u| < 614.4,
// |v| < 460.8; outer fifth |u| > 819.2 or |v| > 614.4.
#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "rmpcatch/planner/mode_machine.hpp"

namespace rmpcatch::planner {

// For readable failures.
void PrintTo(Mode m, std::ostream* os) { *os << modeName(m); }

namespace {

struct Row {
  const char* name;
  Mode from;
  double u_px, v_px;
  double d_m;
  double altitude_m;
  Mode expected;
  bool target_known = true;
  bool in_front = true;
  bool catching = true;
  bool recover_distance = true;
};

std::ostream& operator<<(std::ostream& os, const Row& r) {
  return os << r.name << ": from " << modeName(r.from) << " uv=(" << r.u_px << ", " << r.v_px
            << ") d=" << r.d_m << " alt=" << r.altitude_m << " known=" << r.target_known
            << " in_front=" << r.in_front << " catching=" << r.catching
            << " rd=" << r.recover_distance;
}

Row R(const char* name, Mode from, double u, double v, double d, double alt, Mode expected) {
  Row r;
  r.name = name;
  r.from = from;
  r.u_px = u;
  r.v_px = v;
  r.d_m = d;
  r.altitude_m = alt;
  r.expected = expected;
  return r;
}
Row noCatch(Row r) { r.catching = false; return r; }
Row noRd(Row r) { r.recover_distance = false; return r; }
Row notInFront(Row r) { r.in_front = false; return r; }
Row noTarget(Row r) { r.target_known = false; return r; }

constexpr Mode F = Mode::kFollow, C = Mode::kCatch, RC = Mode::kRecover,
               G = Mode::kPreventGroundCrash, RD = Mode::kRecoverDistance;

const std::vector<Row> kRows = {
    // follow → recover: outer fifth
    R("FollowSwitchesToRecoverInOuterFifthOfU", F, 900, 0, 8, 10, RC),
    R("FollowSwitchesToRecoverInOuterFifthOfNegativeV", F, 0, -650, 8, 10, RC),
    R("FollowStaysJustInsideOuterFifth", F, 819, 614, 8, 10, F),
    R("FollowStaysBetweenInnerAndOuterFifth", F, 500, 300, 8, 10, F),
    notInFront(R("FollowTreatsLevelTargetAsOuterFifth", F, 0, 0, 8, 10, RC)),
    // follow → catch: inner fifth, only when catching is enabled
    R("FollowSwitchesToCatchInInnerFifth", F, 200, -150, 8, 10, C),
    R("FollowDoesNotCatchJustOutsideInnerFifthInU", F, 205, 0, 8, 10, F),
    R("FollowDoesNotCatchJustOutsideInnerFifthInV", F, 0, 154, 8, 10, F),
    noCatch(R("FollowDoesNotCatchWhenCatchingDisabled", F, 0, 0, 8, 10, F)),
    // follow → recover distance: d > 17 m, image rules first
    R("FollowSwitchesToRecoverDistanceBeyond17m", F, 500, 0, 17.01, 10, RD),
    R("FollowStaysAtExactly17m", F, 500, 0, 17.0, 10, F),
    noRd(R("FollowIgnoresDistanceWhenRecoverDistanceDisabled", F, 500, 0, 25, 10, F)),
    R("FollowPrefersRecoverOverRecoverDistance", F, 900, 0, 25, 10, RC),
    R("FollowPrefersCatchOverRecoverDistance", F, 0, 0, 25, 10, C),
    // recover distance: follow's image rules, back to follow below 12 m
    R("RecoverDistanceReturnsToFollowBelow12m", RD, 500, 0, 11.99, 10, F),
    R("RecoverDistanceStaysAtExactly12m", RD, 500, 0, 12.0, 10, RD),
    R("RecoverDistanceStaysInHysteresisBandBetween12And17m", RD, 500, 0, 14, 10, RD),
    R("RecoverDistanceSwitchesToRecoverInOuterFifth", RD, 900, 0, 20, 10, RC),
    R("RecoverDistanceSwitchesToCatchInInnerFifth", RD, 0, 0, 20, 10, C),
    noCatch(R("RecoverDistanceDoesNotCatchWhenCatchingDisabled", RD, 0, 0, 20, 10, RD)),
    noRd(R("RecoverDistanceWhenDisabledBehavesAsFollow", RD, 500, 0, 20, 10, F)),
    // recover → follow: inner three fifths (hysteresis against the outer fifth)
    R("RecoverReturnsToFollowInInnerThreeFifths", RC, 614, 460, 8, 10, F),
    R("RecoverStaysInBandBetweenThreeFifthsAndOuterFifth", RC, 700, 0, 8, 10, RC),
    R("RecoverStaysWhenVOutsideInnerThreeFifths", RC, 0, 461, 8, 10, RC),
    R("RecoverStaysInOuterFifth", RC, 900, 0, 8, 10, RC),
    R("RecoverGoesToFollowNotCatchInInnerFifth", RC, 0, 0, 8, 10, F),
    notInFront(R("RecoverStaysWhileTargetIsLevel", RC, 0, 0, 8, 10, RC)),
    // catch → recover: outer fifth only, never when very close
    R("CatchSwitchesToRecoverInOuterFifth", C, 900, 0, 3, 10, RC),
    R("CatchStaysOutsideInnerFifthWithoutGoingBackToFollow", C, 700, 500, 3, 10, C),
    R("CatchStaysInInnerFifth", C, 0, 0, 3, 10, C),
    R("CatchNeverSwitchesToRecoverWhenVeryClose", C, 900, 700, 1.49, 10, C),
    R("CatchSwitchesToRecoverAtExactlyTheVeryCloseDistance", C, 900, 0, 1.5, 10, RC),
    notInFront(R("CatchKeepsLevelTargetWhenVeryClose", C, 0, 0, 1.0, 10, C)),
    notInFront(R("CatchRecoversFromLevelTargetWhenNotClose", C, 0, 0, 4.0, 10, RC)),
    noCatch(R("CatchWhenDisabledBehavesAsFollow", C, 0, 0, 3, 10, F)),
    // any → prevent ground crash below 2 m: highest priority
    R("FollowEntersGroundCrashBelow2m", F, 0, 0, 8, 1.99, G),
    R("CatchEntersGroundCrashBelow2m", C, 0, 0, 8, 1.99, G),
    R("RecoverEntersGroundCrashBelow2m", RC, 900, 0, 8, 1.99, G),
    R("RecoverDistanceEntersGroundCrashBelow2m", RD, 500, 0, 20, 1.99, G),
    R("GroundCrashBeatsVeryCloseCatch", C, 900, 0, 1.0, 1.0, G),
    R("GroundCrashBeatsRecoverDistance", F, 500, 0, 30, 0.5, G),
    R("GroundCrashBeatsOuterFifth", F, 900, 0, 8, -1.0, G),
    noTarget(R("GroundCrashEntersWithoutATarget", F, 0, 0, 0, 1.5, G)),
    R("FollowStaysAtExactly2m", F, 500, 0, 8, 2.0, F),
    // leaving prevent ground crash above 2.2 m: the image rule picks
    R("GroundCrashStaysInHysteresisBand", G, 500, 0, 8, 2.1, G),
    R("GroundCrashStaysAtExactly2p2m", G, 500, 0, 8, 2.2, G),
    R("GroundCrashLeavesToFollowAbove2p2m", G, 500, 0, 8, 2.21, F),
    R("GroundCrashLeavesToRecoverInOuterFifth", G, 900, 0, 8, 2.21, RC),
    R("GroundCrashLeavesToCatchInInnerFifth", G, 0, 0, 8, 2.21, C),
    noCatch(R("GroundCrashLeavesToFollowInInnerFifthWhenCatchingDisabled", G, 0, 0, 8, 2.21, F)),
    R("GroundCrashLeavesToFollowNotRecoverDistanceWhenFar", G, 500, 0, 25, 2.21, F),
    noTarget(R("GroundCrashWithoutTargetStaysAbove2p2m", G, 0, 0, 0, 5, G)),
    // no target: nothing but the ground rule fires
    noTarget(R("NoTargetKeepsFollow", F, 900, 0, 30, 10, F)),
    noTarget(R("NoTargetKeepsCatch", C, 900, 0, 30, 10, C)),
    noTarget(R("NoTargetKeepsRecover", RC, 0, 0, 30, 10, RC)),
};

class ModeMachineRule : public ::testing::TestWithParam<Row> {};

TEST_P(ModeMachineRule, GivesTheExpectedMode) {
  const Row& r = GetParam();
  PlannerParams p;
  p.catching_enabled = r.catching;
  p.recover_distance_enabled = r.recover_distance;
  ModeInputs in;
  in.target_known = r.target_known;
  in.target_in_front = r.in_front;
  in.uv_zero_tilt_px = Eigen::Vector2d(r.u_px, r.v_px);
  in.d_m = r.d_m;
  in.altitude_m = r.altitude_m;
  const Mode got = nextMode(r.from, in, p, CameraIntrinsics{});
  EXPECT_EQ(got, r.expected) << r << " → got " << modeName(got) << ", expected "
                             << modeName(r.expected);
}

INSTANTIATE_TEST_SUITE_P(Spec, ModeMachineRule, ::testing::ValuesIn(kRows),
                         [](const ::testing::TestParamInfo<Row>& info) {
                           return std::string(info.param.name);
                         });

TEST(ModeMachine, RegionThresholdsComeFromTheParameters) {
  PlannerParams p;
  p.recover_region_fraction = 0.5;  // outer boundary now at |u| > 512
  ModeInputs in;
  in.target_known = in.target_in_front = true;
  in.uv_zero_tilt_px = Eigen::Vector2d(600.0, 0.0);
  in.d_m = 8.0;
  in.altitude_m = 10.0;
  EXPECT_EQ(nextMode(Mode::kFollow, in, p, CameraIntrinsics{}), Mode::kRecover);
  p.recover_region_fraction = 0.8;
  EXPECT_EQ(nextMode(Mode::kFollow, in, p, CameraIntrinsics{}), Mode::kFollow);
}

// The with/without comparison of docs/SAFETY.md: disabled, the ground rule
// never fires (even at or below the ground), the mode is never kept, and the
// other rules run as if it did not exist.
TEST(ModeMachine, GroundRuleNeverFiresWhenPreventGroundCrashDisabled) {
  PlannerParams p;
  p.prevent_ground_crash_enabled = false;
  ModeInputs in;
  in.target_known = in.target_in_front = true;
  in.d_m = 8.0;
  const struct {
    Mode from;
    double u_px, altitude_m;
    bool target_known;
    Mode expected;
  } cases[] = {
      {Mode::kFollow, 500.0, 1.99, true, Mode::kFollow},
      {Mode::kFollow, 500.0, -1.0, true, Mode::kFollow},
      {Mode::kFollow, 900.0, 0.5, true, Mode::kRecover},
      {Mode::kCatch, 0.0, 1.0, true, Mode::kCatch},
      {Mode::kFollow, 0.0, 1.5, false, Mode::kFollow},
      {Mode::kPreventGroundCrash, 500.0, 1.0, true, Mode::kFollow},
      {Mode::kPreventGroundCrash, 900.0, 1.0, true, Mode::kRecover},
      {Mode::kPreventGroundCrash, 0.0, 1.0, false, Mode::kFollow},
  };
  for (const auto& c : cases) {
    in.uv_zero_tilt_px = Eigen::Vector2d(c.u_px, 0.0);
    in.altitude_m = c.altitude_m;
    in.target_known = c.target_known;
    const Mode got = nextMode(c.from, in, p, CameraIntrinsics{});
    EXPECT_EQ(got, c.expected) << "from " << modeName(c.from) << " u=" << c.u_px
                               << " alt=" << c.altitude_m << " known=" << c.target_known
                               << " → got " << modeName(got);
  }
  // Enabled (the default), the same inputs enter it.
  p.prevent_ground_crash_enabled = true;
  in.uv_zero_tilt_px = Eigen::Vector2d(500.0, 0.0);
  in.altitude_m = 1.99;
  in.target_known = true;
  EXPECT_EQ(nextMode(Mode::kFollow, in, p, CameraIntrinsics{}), Mode::kPreventGroundCrash);
}

// The braking look-ahead (ours): a carrier sinking at v enters prevent ground
// crash v²/(2b) above the thesis's 2 m, and leaves only 2.2 m + the same margin
// up; off (b = 0) it is the thesis's rule, whatever the descent rate.
TEST(ModeMachine, BrakingLookAheadRaisesTheGroundBandBySinkRateSquaredOverTwoB) {
  PlannerParams p;
  ModeInputs in;
  in.target_known = in.target_in_front = true;
  in.d_m = 8.0;
  in.uv_zero_tilt_px = Eigen::Vector2d(300.0, 0.0);  // follow stays follow by the image rules
  in.descent_rate_mps = 6.0;
  in.altitude_m = 4.0;
  EXPECT_EQ(nextMode(Mode::kFollow, in, p, CameraIntrinsics{}), Mode::kFollow);  // b = 0: thesis
  p.ground_braking_decel_mps2 = 4.0;  // margin 36 / 8 = 4.5 m → band below 6.5 m
  EXPECT_NEAR(groundBrakingMargin(in, p), 4.5, 1e-12);
  in.altitude_m = 6.4;
  EXPECT_EQ(nextMode(Mode::kFollow, in, p, CameraIntrinsics{}), Mode::kPreventGroundCrash);
  in.altitude_m = 6.6;
  EXPECT_EQ(nextMode(Mode::kFollow, in, p, CameraIntrinsics{}), Mode::kFollow);
  // Leaving needs altitude > 2.2 + margin: still sinking at 6 m/s at 6.6 m → stay.
  EXPECT_EQ(nextMode(Mode::kPreventGroundCrash, in, p, CameraIntrinsics{}), Mode::kPreventGroundCrash);
  in.altitude_m = 6.8;
  EXPECT_EQ(nextMode(Mode::kPreventGroundCrash, in, p, CameraIntrinsics{}), Mode::kFollow);
  // Climbing: no margin, the thesis's 2.0 / 2.2 m band.
  in.descent_rate_mps = 0.0;
  in.altitude_m = 2.1;
  EXPECT_EQ(nextMode(Mode::kFollow, in, p, CameraIntrinsics{}), Mode::kFollow);
  EXPECT_EQ(nextMode(Mode::kPreventGroundCrash, in, p, CameraIntrinsics{}), Mode::kPreventGroundCrash);
}

TEST(ModeMachine, ModeNamesAreTheConfigNames) {
  EXPECT_STREQ(modeName(Mode::kFollow), "follow");
  EXPECT_STREQ(modeName(Mode::kCatch), "catch");
  EXPECT_STREQ(modeName(Mode::kRecover), "recover");
  EXPECT_STREQ(modeName(Mode::kPreventGroundCrash), "prevent_ground_crash");
  EXPECT_STREQ(modeName(Mode::kRecoverDistance), "recover_distance");
}

}  // namespace
}  // namespace rmpcatch::planner
