// The ground cue sensor (flight::CueSensor) on its own: its noise against its
// parameters, its rate and latency counted by hand, its detection probability,
// maximum range, false targets and clutter; and in the closed loop: a target
// 25 m away, outside the camera's view, designated by the cue with no decoys.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flight_helpers.hpp"
#include "rmpcatch/flight/sensors.hpp"

using namespace rmpcatch;
using namespace rmpcatch::flight;

namespace {

struct Truth {
  explicit Truth(const Vec3& target) : world(sim::WorldParams{}), scene(sim::TargetSceneParams{}, nullptr) {
    world.reset(Vec3(0, 0, 10), 0.0, target);
    scene.reset(target, 1);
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

CueParams exactCue() {
  CueParams p;
  p.enabled = true;
  p.site = Vec3(0, 0, 0);
  p.rate_hz = 2.0;
  p.latency_s = 0.0;
  p.detection_probability = 1.0;
  p.range_std_m = p.range_std_per_km_m = 0.0;
  p.azimuth_std_rad = p.azimuth_std_per_km_rad = 0.0;
  p.elevation_std_rad = p.elevation_std_per_km_rad = 0.0;
  return p;
}

// Every delivered scan over `ticks` ticks (dt 2 ms).
std::vector<estimation::CueScan> scans(CueSensor& cue, Truth& truth, std::uint64_t ticks) {
  std::vector<estimation::CueScan> out;
  for (std::uint64_t k = 0; k < ticks; ++k) {
    estimation::CueScan s;
    if (cue.measure(truth.at(k), s)) out.push_back(s);
  }
  return out;
}

double stddev(const std::vector<double>& x) {
  double m = 0.0;
  for (double v : x) m += v;
  m /= static_cast<double>(x.size());
  double s = 0.0;
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(x.size() - 1));
}

}  // namespace

TEST(CueSensor, ExactReportsAreTheTargetsRangeAzimuthAndElevationFromTheSite) {
  Truth truth(Vec3(30, 40, 12));
  CueParams p = exactCue();
  p.site = Vec3(0, 0, 2);
  CueSensor cue(p, 0.002, 1, Vec3(30, 40, 12));
  const auto s = scans(cue, truth, 10);
  ASSERT_EQ(s.size(), 1u);
  ASSERT_EQ(s[0].reports.size(), 1u);
  const estimation::CueReport& r = s[0].reports[0];
  EXPECT_NEAR(r.range_m, std::sqrt(30.0 * 30 + 40 * 40 + 10 * 10), 1e-12);
  EXPECT_NEAR(r.azimuth_rad, std::atan2(40.0, 30.0), 1e-12);
  EXPECT_NEAR(r.elevation_rad, std::atan2(10.0, 50.0), 1e-12);
  EXPECT_EQ(r.truth_id, 0);
  EXPECT_LT((estimation::cuePoint(p.site, r) - Vec3(30, 40, 12)).norm(), 1e-9);
}

TEST(CueSensor, ScansAtItsRateDeliveredLatencyTicksLaterWithTheirMeasurementTime) {
  Truth truth(Vec3(30, 40, 12));
  CueParams p = exactCue();
  p.rate_hz = 2.0;      // a scan every 250 ticks
  p.latency_s = 0.201;  // rounded up: 101 ticks
  CueSensor cue(p, 0.002, 1, Vec3(30, 40, 12));
  std::vector<std::uint64_t> delivered;
  std::vector<double> stamps;
  for (std::uint64_t k = 0; k < 1000; ++k) {
    estimation::CueScan s;
    if (!cue.measure(truth.at(k), s)) continue;
    delivered.push_back(k);
    stamps.push_back(s.t_s);
  }
  EXPECT_EQ(delivered, (std::vector<std::uint64_t>{101, 351, 601, 851}));
  ASSERT_EQ(stamps.size(), 4u);
  for (std::size_t i = 0; i < stamps.size(); ++i) EXPECT_DOUBLE_EQ(stamps[i], 0.5 * static_cast<double>(i));
  // 3 Hz does not divide the 500 Hz clock: scans on ticks ceil(k 500 / 3), no latency.
  p.rate_hz = 3.0;
  p.latency_s = 0.0;
  CueSensor cue3(p, 0.002, 1, Vec3(30, 40, 12));
  delivered.clear();
  for (std::uint64_t k = 0; k < 700; ++k) {
    estimation::CueScan s;
    if (cue3.measure(truth.at(k), s)) delivered.push_back(k);
  }
  EXPECT_EQ(delivered, (std::vector<std::uint64_t>{0, 167, 334, 500, 667}));
}

TEST(CueSensor, NoiseStdGrowsWithRangeAsConfigured) {
  // 4000 reports at 300 m and at 1200 m: the sample std of range, azimuth and
  // elevation error is sigma0 + k range/km within 5 % (the std of a sample std
  // over n = 4000 is sigma / sqrt(2n) = 1.1 %).
  for (const double range : {300.0, 1200.0}) {
    const Vec3 site(0, 0, 0);
    const Vec3 dir = Vec3(0.6, 0.7, 0.3).normalized();
    const Vec3 target = site + range * dir;
    Truth truth(target);
    CueParams p = exactCue();
    p.rate_hz = 250.0;  // a scan every other tick
    p.range_std_m = 1.0;
    p.range_std_per_km_m = 4.0;
    p.azimuth_std_rad = 0.002;
    p.azimuth_std_per_km_rad = 0.003;
    p.elevation_std_rad = 0.001;
    p.elevation_std_per_km_rad = 0.004;
    CueSensor cue(p, 0.002, 7, target);
    const auto s = scans(cue, truth, 8000);
    ASSERT_EQ(s.size(), 4000u);
    std::vector<double> er, ea, ee;
    const double az = std::atan2(dir.y(), dir.x()), el = std::asin(dir.z());
    for (const auto& sc : s) {
      ASSERT_EQ(sc.reports.size(), 1u);
      er.push_back(sc.reports[0].range_m - range);
      ea.push_back(sc.reports[0].azimuth_rad - az);
      ee.push_back(sc.reports[0].elevation_rad - el);
    }
    const double km = range / 1000.0;
    const double sr = 1.0 + 4.0 * km, sa = 0.002 + 0.003 * km, se = 0.001 + 0.004 * km;
    EXPECT_NEAR(stddev(er) / sr, 1.0, 0.05) << range;
    EXPECT_NEAR(stddev(ea) / sa, 1.0, 0.05) << range;
    EXPECT_NEAR(stddev(ee) / se, 1.0, 0.05) << range;
    // The stated std is the one drawn from.
    EXPECT_DOUBLE_EQ(s[0].reports[0].range_std_m, sr);
    EXPECT_DOUBLE_EQ(s[0].reports[0].azimuth_std_rad, sa);
    EXPECT_DOUBLE_EQ(s[0].reports[0].elevation_std_rad, se);
  }
}

TEST(CueSensor, DetectionProbabilityAndMaximumRange) {
  Truth truth(Vec3(100, 0, 20));
  CueParams p = exactCue();
  p.rate_hz = 250.0;
  p.detection_probability = 0.7;
  CueSensor cue(p, 0.002, 3, Vec3(100, 0, 20));
  const auto s = scans(cue, truth, 8000);
  ASSERT_EQ(s.size(), 4000u);
  long seen = 0;
  for (const auto& sc : s) seen += static_cast<long>(sc.reports.size());
  // Binomial(4000, 0.7): std 0.0072 of the fraction; 5 std.
  EXPECT_NEAR(static_cast<double>(seen) / 4000.0, 0.7, 0.036);
  // Beyond the maximum range: nothing; just inside: every scan.
  p.detection_probability = 1.0;
  p.max_range_m = 100.0;  // the target is 102 m away
  CueSensor far(p, 0.002, 3, Vec3(100, 0, 20));
  for (const auto& sc : scans(far, truth, 1000)) EXPECT_TRUE(sc.reports.empty());
  p.max_range_m = 102.5;
  CueSensor near(p, 0.002, 3, Vec3(100, 0, 20));
  for (const auto& sc : scans(near, truth, 1000)) EXPECT_EQ(sc.reports.size(), 1u);
}

TEST(CueSensor, FalseTargetsFlyAroundTheTargetsStartAndClutterIsPoisson) {
  Truth truth(Vec3(100, 0, 20));
  CueParams p = exactCue();
  p.rate_hz = 250.0;
  p.false_targets = 3;
  p.false_distance_min_m = 10.0;
  p.false_distance_max_m = 30.0;
  p.false_speed_mps = 8.0;
  p.clutter_per_scan = 0.5;
  CueSensor cue(p, 0.002, 5, Vec3(100, 0, 20));
  ASSERT_EQ(cue.falseTargets().size(), 3u);
  for (const Vec3& b : cue.falseTargets()) {
    const double d = (b - Vec3(100, 0, 20)).norm();
    EXPECT_GE(d, 10.0 - 1e-9);
    EXPECT_LE(d, std::sqrt(30.0 * 30.0 + 25.0));  // ±5 m in height
  }
  const std::vector<Vec3> start = cue.falseTargets();
  const auto s = scans(cue, truth, 8000);  // 4000 scans over 16 s
  long clutter = 0;
  std::vector<long> per_id(4, 0);
  for (const auto& sc : s) {
    for (const auto& r : sc.reports) {
      if (r.truth_id < 0) {
        ++clutter;
      } else {
        ++per_id[static_cast<std::size_t>(r.truth_id)];
      }
    }
  }
  for (long n : per_id) EXPECT_EQ(n, 4000);  // detection probability 1
  // Poisson(0.5) per scan: mean over 4000 scans within 5 std (0.011 each).
  EXPECT_NEAR(static_cast<double>(clutter) / 4000.0, 0.5, 0.056);
  // Level flight at 8 m/s: 16 s later each bird moved at most 128 m, in height not at all.
  for (std::size_t i = 0; i < 3; ++i) {
    const Vec3 d = cue.falseTargets()[i] - start[i];
    EXPECT_DOUBLE_EQ(d.z(), 0.0);
    EXPECT_LE(d.norm(), 8.0 * 16.0 + 1e-9);
    EXPECT_GT(d.norm(), 1.0);
  }
}

TEST(CueSensor, SameSeedSameScans) {
  Truth truth(Vec3(100, 0, 20));
  CueParams p;  // the defaults: noise, false targets off, clutter off
  p.enabled = true;
  p.false_targets = 2;
  p.clutter_per_scan = 1.0;
  CueSensor a(p, 0.002, 11, Vec3(100, 0, 20)), b(p, 0.002, 11, Vec3(100, 0, 20)), c(p, 0.002, 12, Vec3(100, 0, 20));
  const auto sa = scans(a, truth, 3000), sb = scans(b, truth, 3000), sc = scans(c, truth, 3000);
  ASSERT_EQ(sa.size(), sb.size());
  bool differs = false;
  for (std::size_t i = 0; i < sa.size(); ++i) {
    ASSERT_EQ(sa[i].reports.size(), sb[i].reports.size());
    for (std::size_t j = 0; j < sa[i].reports.size(); ++j) EXPECT_EQ(sa[i].reports[j].range_m, sb[i].reports[j].range_m);
    differs = differs || sa[i].reports.size() != sc[i].reports.size() ||
              (!sa[i].reports.empty() && sa[i].reports[0].range_m != sc[i].reports[0].range_m);
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(a.handover(), b.handover());
  EXPECT_NE(a.handover(), c.handover());
}

namespace {

// The interceptor at (0, 0, 10) and a target 25 m away (24 m out, 7 m up): far
// outside the upward camera's view (it sees about 37 deg off its axis).
FlightParams farTarget() {
  FlightParams p;
  p.duration_s = 30.0;
  p.pilot.kind = "interceptor";
  p.perception.detector = PerceptionParams::Detector::kAnalytic;
  p.target_start = FlightParams::TargetStart::kAbsolute;
  p.target_position = Vec3(24, 0, 17);
  p.target_path.kind = sim::PathKind::kStationary;
  p.outcome.catch_rule = OutcomeParams::CatchRule::kNet;
  p.world.aero.enabled = true;
  return p;
}

}  // namespace

TEST(CueFlight, ATargetOutsideTheCamerasViewIsCaughtOnTheCuesDesignationWithoutDecoys) {
  FlightParams p = farTarget();
  for (std::uint64_t seed : {1, 2, 3}) {
    // Without the cue: nothing in view, lost after 1 s (main's behaviour also
    // with decoys.designation_std_m set, which needed decoys).
    p.cue.enabled = false;
    Flight plain(p);
    const FlightMetrics m0 = flight_test::fly(plain, seed);
    EXPECT_EQ(m0.outcome, Outcome::kLost) << seed;
    EXPECT_NEAR(m0.sim_time_s, 1.0, 0.01) << seed;
    // With it (its default noise, latency 0.2 s, 2 Hz, detection probability 0.95).
    p.cue.enabled = true;
    Flight cued(p);
    const FlightMetrics m = flight_test::fly(cued, seed);
    EXPECT_EQ(m.outcome, Outcome::kCaught) << seed << " " << outcomeName(m.outcome) << " at " << m.sim_time_s;
    EXPECT_TRUE(m.cue);
    EXPECT_DOUBLE_EQ(m.cue_designated_target_fraction, 1.0) << seed;
    EXPECT_EQ(m.cue_target_at_handover, 1) << seed;
  }
}

TEST(CueFlight, TheOldDesignationWithoutDecoysFailsWithAMigrationMessage) {
  FlightParams p = farTarget();
  p.decoys.designation_std_m = 2.0;  // decoys.count 0: used to be ignored silently
  try {
    Flight f(p);
    FAIL() << "expected a ParamError";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), "decoys.designation_std_m");
    EXPECT_NE(std::string(e.what()).find("cue.enabled"), std::string::npos) << e.what();
  }
  p.decoys.count = 1;
  p.cue.enabled = true;  // two designations
  try {
    Flight f(p);
    FAIL() << "expected a ParamError";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), "cue.enabled");
  }
}
