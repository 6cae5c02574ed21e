// The target estimator in the loop: fed by every delivered detection (with the
// pose of its frame time, after the camera latency), handed to pilots as
// PilotInput::target, and measured against the truth by the MetricsObserver.
#include <gtest/gtest.h>

#include <iostream>
#include <vector>

#include "rmpcatch/flight/flight.hpp"
#include "rmpcatch/flight/metrics.hpp"

using namespace rmpcatch;
using namespace rmpcatch::flight;

namespace {

FlightParams followParams(const char* path, double speed, double duration_s) {
  FlightParams p;
  p.duration_s = duration_s;
  p.catch_enabled = false;
  p.perception.detector = PerceptionParams::Detector::kAnalytic;
  p.target_path.kind = sim::parsePathKind(path);
  p.target_path.speed_mps = speed;
  p.planner.target_speed_mps = speed;
  return p;
}

// Hovers and records the estimate it is given.
class EstimateRecordingPilot : public Pilot {
 public:
  std::string kind() const override { return "estimate-recording"; }
  bool usesCamera() const override { return true; }
  void reset(const PilotSetup& setup) override {
    calls.clear();
    start_ = setup.start.p_world;
  }
  bool plan(const PilotInput& in, Trajectory& out) override {
    Call c;
    c.t_s = in.t_s;
    c.has_target = in.target != nullptr;
    if (in.target) c.track = *in.target;
    calls.push_back(c);
    out = holdTrajectory(start_, 0.0, in.t_s);
    return true;
  }
  struct Call {
    double t_s = 0.0;
    bool has_target = false;
    estimation::TargetTrack track;
  };
  std::vector<Call> calls;
  Vec3 start_ = Vec3::Zero();
};

}  // namespace

TEST(TargetEstimate, PilotsGetTheEstimatePredictedToTheCallTimeOnceADetectionArrived) {
  FlightParams p = followParams("stationary", 0.0, 2.0);
  p.perception.timing.latency_s = 0.05;
  auto pilot = std::make_unique<EstimateRecordingPilot>();
  EstimateRecordingPilot* rec = pilot.get();
  Flight f(p, std::move(pilot));
  f.reset(3);
  f.run();
  ASSERT_GE(rec->calls.size(), 10u);
  EXPECT_FALSE(rec->calls[0].has_target) << "no detection delivered at t = 0";
  for (std::size_t i = 1; i < rec->calls.size(); ++i) {
    ASSERT_TRUE(rec->calls[i].has_target) << i;
    EXPECT_EQ(rec->calls[i].track.t_s, rec->calls[i].t_s) << i;
    EXPECT_TRUE(rec->calls[i].track.valid()) << i;
  }
  // A still target, hovering carrier: the estimate ends within 3 of its own
  // position std of the truth (the depth noise is ~1 m at 15 m), and slow.
  const estimation::TargetTrack& last = rec->calls.back().track;
  EXPECT_LT((last.p_world - f.targetPosition()).norm(), 3.0 * last.position_std_m);
  EXPECT_LT(last.position_std_m, 1.5);
  EXPECT_LT(last.v_world.norm(), 1.0);
  EXPECT_GT(f.targetEstimator()->counters().accepted, 50u);
}

TEST(TargetEstimate, MetricsReportTheEstimateErrorAgainstTheTruth) {
  for (const char* path : {"linear", "random"}) {
    FlightParams p = followParams(path, 2.0, 20.0);
    p.perception.timing.latency_s = 0.05;
    p.estimator_always = true;  // the thesis pilot (FlightParams' default) does not read it
    Flight f(p);
    MetricsObserver m;
    f.attach(m);
    f.reset(5);
    f.run();
    f.detach(m);
    const FlightMetrics& r = m.metrics();
    std::cout << "[ flight estimate ] " << path << " 2 m/s, rmp pilot, 50 ms latency: outcome " << outcomeName(r.outcome)
              << ", RMSE position " << r.estimate_rmse_position_m << " m, velocity " << r.estimate_rmse_velocity_m_s
              << " m/s over " << r.estimate_ticks << " samples; gated " << f.targetEstimator()->counters().gated
              << ", starts " << f.targetEstimator()->counters().initialisations << "\n";
    ASSERT_EQ(r.outcome, Outcome::kFollowed) << path;
    EXPECT_GT(r.estimate_ticks, 1900) << path;  // 100 Hz over ~20 s
    EXPECT_LT(r.estimate_rmse_position_m, 0.6) << path;
    EXPECT_LT(r.estimate_rmse_velocity_m_s, 0.8) << path;
  }
}

TEST(TargetEstimate, WithoutTheCameraThereIsNoEstimatorAndNoEstimateMetric) {
  FlightParams p = followParams("stationary", 0.0, 1.0);
  p.pilot.kind = "hover";
  Flight f(p);
  MetricsObserver m;
  f.attach(m);
  f.reset(1);
  f.run();
  f.detach(m);
  EXPECT_EQ(f.targetEstimator(), nullptr);
  EXPECT_EQ(f.targetTrack(0.5).status, estimation::TrackStatus::kNone);
  EXPECT_TRUE(std::isnan(m.metrics().estimate_rmse_position_m));
  EXPECT_EQ(m.metrics().estimate_ticks, 0);
}

// estimator.run: auto runs the estimator only for pilots that read it (or with
// decoys, which the association needs); the thesis's rmp pilot flies on
// detections, so its flights have none unless estimator.run is always. The
// flight itself is the same either way (the thesis pilot never sees it).
TEST(TargetEstimate, TheThesisPilotRunsNoEstimatorUnlessAskedAndFliesTheSame) {
  FlightParams p = followParams("linear", 2.0, 3.0);
  p.planner.profile = planner::Profile::kThesis;
  auto fly = [](const FlightParams& fp, FlightMetrics& out, Vec3& end) {
    Flight f(fp);
    MetricsObserver m;
    f.attach(m);
    f.reset(11);
    f.run();
    f.detach(m);
    out = m.metrics();
    end = f.world().carrierState().p_world;
    return f.targetEstimator() != nullptr;
  };
  FlightMetrics a, b, c;
  Vec3 end_a, end_b, end_c;
  EXPECT_FALSE(fly(p, a, end_a));
  EXPECT_TRUE(std::isnan(a.estimate_rmse_position_m));
  EXPECT_EQ(a.estimate_ticks, 0);
  p.estimator_always = true;
  EXPECT_TRUE(fly(p, b, end_b));
  EXPECT_GT(b.estimate_ticks, 250);
  EXPECT_LT(b.estimate_rmse_position_m, 1.5);
  EXPECT_EQ(end_a, end_b) << "the estimator must not change the thesis pilot's flight";
  EXPECT_EQ(a.physics_steps, b.physics_steps);
  // Decoys need it for the association, whatever the pilot.
  p.estimator_always = false;
  p.decoys.count = 1;
  EXPECT_TRUE(fly(p, c, end_c));
  // The interceptor reads it.
  FlightParams q = followParams("linear", 2.0, 1.0);
  q.planner.profile = planner::Profile::kInterceptor;
  Flight fi(q);
  fi.reset(11);
  EXPECT_NE(fi.targetEstimator(), nullptr);
}

// estimator.oracle: once the estimator has a track, the pilot is handed the
// target's truth at the call time instead of the estimate (an ablation); the
// estimator itself still runs on the detections.
TEST(TargetEstimate, TheOracleHandsThePilotTheTruthWhileTheEstimatorTracks) {
  for (const bool oracle : {false, true}) {
    FlightParams p = followParams("linear", 4.0, 3.0);
    p.estimator_oracle = oracle;
    auto pilot = std::make_unique<EstimateRecordingPilot>();
    EstimateRecordingPilot* rec = pilot.get();
    Flight f(p, std::move(pilot));
    f.reset(5);
    std::size_t seen = 0, compared = 0;
    double worst_p = 0.0, worst_v = 0.0, worst_a = 0.0;
    // The pilot is called at a tick's start, before its physics step: the
    // truth of that moment is the one before the step that follows.
    Vec3 p_before = f.targetPosition(), v_before = f.targetVelocity();
    while (f.step()) {
      if (rec->calls.size() > seen) {
        seen = rec->calls.size();
        const auto& c = rec->calls.back();
        if (c.has_target && c.t_s > 0.5) {
          ++compared;
          worst_p = std::max(worst_p, (c.track.p_world - p_before).norm());
          worst_v = std::max(worst_v, (c.track.v_world - v_before).norm());
          worst_a = std::max(worst_a, c.track.a_world.norm());
          EXPECT_EQ(c.track.t_s, c.t_s);
        }
      }
      p_before = f.targetPosition(), v_before = f.targetVelocity();
    }
    ASSERT_GT(compared, 10u);
    EXPECT_GT(f.targetEstimator()->counters().accepted, 10u) << "the estimator runs either way";
    if (oracle) {
      EXPECT_LT(worst_p, 1e-9);
      EXPECT_LT(worst_v, 1e-9);
      EXPECT_LT(worst_a, 1e-6) << "a straight line at constant speed";
    } else {
      EXPECT_GT(worst_p, 0.01) << "the estimate is not the truth";
    }
  }
}
