// The target feed without a flight: association among a frame's candidates,
// and the designation track standing in for the camera's while fresh.
#include <gtest/gtest.h>

#include "rmpcatch/estimation/target_feed.hpp"

using namespace rmpcatch;

TEST(TargetFeed, WithoutATrackTheCandidateThatLooksClosestIsTaken) {
  estimation::TargetFeedParams p;
  p.run_estimator = false;
  estimation::TargetFeed feed(p);
  Detection target, near_decoy, hidden;
  target.valid = near_decoy.valid = true;
  target.d_m = 12.0;
  near_decoy.d_m = 4.0;
  hidden.d_m = 1.0;  // invalid: never taken
  const CarrierState pose;
  const Detection chosen = feed.associate({target, near_decoy, hidden}, pose, 0.0);
  EXPECT_TRUE(chosen.valid);
  EXPECT_EQ(chosen.d_m, 4.0);
  EXPECT_EQ(feed.decoyFrames(), 1);
  target.d_m = 3.0;
  EXPECT_EQ(feed.associate({target, near_decoy}, pose, 0.1).d_m, 3.0);
  EXPECT_EQ(feed.decoyFrames(), 1);  // the target's own detection is not a decoy frame
  Detection none;
  EXPECT_FALSE(feed.associate({none}, pose, 0.2).valid);
}

TEST(TargetFeed, TheDesignationTrackStandsInWhileFreshAndTheCameraHasNoTrack) {
  estimation::TargetFeedParams p;
  p.designation = true;
  p.designation_track.position_std_m = 1.0;
  p.designation_fresh_s = 1.0;
  estimation::TargetFeed feed(p);
  EXPECT_EQ(feed.track(0.0).status, estimation::TrackStatus::kNone);
  feed.onDesignation(0.0, Vec3(5, 6, 20));
  EXPECT_TRUE(feed.designationFresh(1.0));
  EXPECT_FALSE(feed.designationFresh(1.001));
  const estimation::TargetTrack tr = feed.track(0.5);
  EXPECT_EQ(tr.status, estimation::TrackStatus::kTracking);
  EXPECT_NEAR((tr.p_world - Vec3(5, 6, 20)).norm(), 0.0, 1e-9);
  EXPECT_NE(feed.track(1.5).status, estimation::TrackStatus::kTracking);  // stale: the camera's (none)
}
