// The sensors as objects on their own, without a flight: the camera pipeline's
// frame clock, latency and dropouts (delivery in frame order, whole ticks
// late), the odometry's truth when its noise is off, the designation's
// report ticks.
#include <gtest/gtest.h>

#include <vector>

#include "rmpcatch/flight/sensors.hpp"

using namespace rmpcatch;
using namespace rmpcatch::flight;

namespace {

// A detector that sees the target at every frame, stamped with the frame's time.
class StampDetector : public render::Detector {
 public:
  Detection detect(const sim::World&, double t_s) override {
    Detection d;
    d.t_s = t_s;
    d.u_px = 100.0;
    d.v_px = 50.0;
    d.d_m = 10.0;
    d.valid = true;
    return d;
  }
  std::string kind() const override { return "stamp"; }
};

struct Truth {
  Truth() : world(sim::WorldParams{}), scene(sim::TargetSceneParams{}, nullptr) {
    world.reset(Vec3(0, 0, 10), 0.0, Vec3(3, 4, 22));
    scene.reset(Vec3(3, 4, 22), 1);
    carrier = world.carrierState();
  }
  SensorInput at(std::uint64_t k, double dt = 0.002) {
    SensorInput in{k, static_cast<double>(k) * dt, carrier, world, scene};
    in.odometry = &carrier;
    return in;
  }
  sim::World world;
  sim::TargetScene scene;
  CarrierState carrier;
};

PerceptionParams camera30Hz(double latency_s) {
  PerceptionParams p;
  p.timing.rate_hz = 30.0;
  p.timing.latency_s = latency_s;
  p.noise.enabled = false;
  return p;
}

}  // namespace

TEST(CameraSensor, FramesAreDeliveredInFrameOrderLatencyTicksLater) {
  Truth truth;
  StampDetector det;
  CameraSensor cam(camera30Hz(0.1), 0.002, 1, det, nullptr);  // 50 ticks of latency
  std::vector<std::uint64_t> frame_ticks, delivery_ticks;
  std::vector<double> delivered_t;
  for (std::uint64_t k = 0; k < 200; ++k) {
    CameraFrame f;
    if (cam.measure(truth.at(k), f)) frame_ticks.push_back(k);
    CameraSensor::Delivery d;
    while (cam.deliver(k, d)) {
      delivery_ticks.push_back(k);
      delivered_t.push_back(d.det.t_s);
    }
  }
  // Frame j on tick ceil(j x 500 / 30): 0, 17, 34, 50, ...
  ASSERT_GE(frame_ticks.size(), 4u);
  EXPECT_EQ(frame_ticks[0], 0u);
  EXPECT_EQ(frame_ticks[1], 17u);
  EXPECT_EQ(frame_ticks[2], 34u);
  EXPECT_EQ(frame_ticks[3], 50u);
  EXPECT_EQ(cam.frames(), static_cast<long>(frame_ticks.size()));
  ASSERT_FALSE(delivery_ticks.empty());
  for (std::size_t i = 0; i < delivery_ticks.size(); ++i) {
    EXPECT_EQ(delivery_ticks[i], frame_ticks[i] + 50) << "frame " << i;
    EXPECT_DOUBLE_EQ(delivered_t[i], static_cast<double>(frame_ticks[i]) * 0.002) << "frame " << i;
  }
  EXPECT_EQ(delivery_ticks.size(), frame_ticks.size() - 3);  // the frames of ticks 150+ are still on their way
}

TEST(CameraSensor, ADroppedFrameIsDeliveredAsAFrameWithoutTheTarget) {
  Truth truth;
  StampDetector det;
  PerceptionParams p = camera30Hz(0.0);
  p.dropouts.rate = 0.5;
  p.dropouts.mean_burst_frames = 1.0;
  CameraSensor cam(p, 0.002, 3, det, nullptr);
  int dropped = 0, frames = 0;
  for (std::uint64_t k = 0; k < 5000; ++k) {
    CameraFrame f;
    if (!cam.measure(truth.at(k), f)) continue;
    ++frames;
    EXPECT_TRUE(f.raw.valid);
    CameraSensor::Delivery d;
    ASSERT_TRUE(cam.deliver(k, d)) << "no latency: delivered on its own tick";
    EXPECT_EQ(d.det.valid, f.measured.valid);
    EXPECT_EQ(d.det.t_s, f.raw.t_s);
    if (!d.det.valid) ++dropped;
  }
  EXPECT_NEAR(static_cast<double>(dropped) / frames, 0.5, 0.1) << dropped << " of " << frames;
}

TEST(OdometrySensor, WithoutNoiseItReadsTheTruth) {
  Truth truth;
  perception::OdometryNoiseParams off;
  off.enabled = false;
  OdometrySensor odo(off, 0.002, 1);
  CarrierState s;
  ASSERT_TRUE(odo.measure(truth.at(0), s));
  EXPECT_EQ(s.p_world, truth.carrier.p_world);
  perception::OdometryNoiseParams on;
  on.enabled = true;
  OdometrySensor noisy(on, 0.002, 1);
  ASSERT_TRUE(noisy.measure(truth.at(0), s));
  EXPECT_GT((s.p_world - truth.carrier.p_world).norm(), 0.0);
}

TEST(DesignationSensor, ReportsAtTheStartAndEveryPeriodWithItsNoise) {
  Truth truth;
  DecoyParams p;
  p.designation_std_m = 0.0;  // exact: the target's true position
  p.designation_period_s = 0.5;
  DesignationSensor radar(p, 0.002, 1);
  std::vector<std::uint64_t> ticks;
  for (std::uint64_t k = 0; k < 1001; ++k) {
    DesignationReport r;
    if (!radar.measure(truth.at(k), r)) continue;
    ticks.push_back(k);
    EXPECT_EQ(r.p_world, truth.world.targetPosition());
    EXPECT_DOUBLE_EQ(r.t_s, static_cast<double>(k) * 0.002);
  }
  EXPECT_EQ(ticks, (std::vector<std::uint64_t>{0, 250, 500, 750, 1000}));
  p.designation_period_s = 0.0;  // once, at t = 0
  DesignationSensor once(p, 0.002, 1);
  int reports = 0;
  for (std::uint64_t k = 0; k < 1000; ++k) {
    DesignationReport r;
    reports += once.measure(truth.at(k), r) ? 1 : 0;
  }
  EXPECT_EQ(reports, 1);
}
