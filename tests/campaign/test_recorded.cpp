// Recorded real flights as targets (issue 23): reading the CSV (every bad file
// is one line naming the file and the line), loading target.recorded, and
// flights on a recorded path.
#include <gtest/gtest.h>

#include "util/config_error.hpp"

#include "util/temp_dir.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "rmpcatch/campaign/campaign.hpp"
#include "rmpcatch/runner/flight.hpp"
#include "rmpcatch/config/recording.hpp"
#include "rmpcatch/config/scenario.hpp"

using namespace rmpcatch;
using namespace rmpcatch::config;
using namespace rmpcatch::runner;
using namespace rmpcatch::campaign;
namespace fs = std::filesystem;

namespace {

const auto& errorOf = test_util::configErrorOf;

class RecordedCsv : public test_util::TempDirTest {
 protected:
  RecordedCsv() : TempDirTest("rmpcatch_recorded_") {}
  // The error of reading `text` with the default columns; it must be one line.
  std::string errorReading(const std::string& text, double max_gap_s = 0.5) {
    const std::string f = write("bad.csv", text);
    const std::string e = errorOf([&] { readRecordingCsv(f, RecordingColumns{}, max_gap_s); });
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    return e;
  }
  std::string file() const { return (dir_ / "bad.csv").string(); }
};

const std::string kHeader = "timestamp,tx,ty,tz,qx,qy,qz,qw\n";
std::string row(double t, double x) {
  std::ostringstream os;
  os << t << "," << x << ",0,0,0,0,0,1\n";
  return os.str();
}

// A straight line at `v` (m/s, horizontal direction `dir`), 10 Hz, columns t,x,y,z.
std::string lineCsv(double v, const Vec3& dir, double duration_s) {
  std::ostringstream os;
  os.precision(17);
  os << "t,x,y,z\n";
  for (int i = 0; i * 0.1 <= duration_s + 1e-9; ++i) {
    const double t = 0.1 * i;
    const Vec3 p = Vec3(40, -3, -0.8) + v * t * dir;
    os << 1000.0 + t << "," << p.x() << "," << p.y() << "," << p.z() << "\n";
  }
  return os.str();
}

}  // namespace

TEST_F(RecordedCsv, ReadsTimesPositionsAndQuaternions) {
  const std::string f = write("ok.csv", kHeader + "1.0,1,2,3,0,0,0,2\n1.1,1.5,2,3,0,0,0,1\r\n\n");
  const sim::Recording r = readRecordingCsv(f, RecordingColumns{}, 0.5);
  ASSERT_EQ(r.t_s.size(), 2u);
  EXPECT_EQ(r.p[1], Vec3(1.5, 2, 3));
  ASSERT_EQ(r.q.size(), 2u);
  EXPECT_EQ(r.q[0].w(), 2.0);  // normalised later, by the track
}

TEST_F(RecordedCsv, WithoutQuaternionColumnsHasNoAttitude) {
  const std::string f = write("ok.csv", "timestamp,tx,ty,tz\n0,0,0,0\n0.1,1,0,0\n");
  EXPECT_TRUE(readRecordingCsv(f, RecordingColumns{}, 0.5).q.empty());
}

TEST_F(RecordedCsv, MissingColumnNamesFileAndHeaderLine) {
  EXPECT_EQ(errorReading("timestamp,tx,tz\n0,0,0\n0.1,0,0\n"),
            file() + ":1: column 'ty' missing (header: timestamp,tx,tz)");
  EXPECT_EQ(errorReading("timestamp,tx,ty,tz,qx,qy,qw\n0,0,0,0,0,0,1\n"),
            file() + ":1: quaternion column 'qz' missing (the file has some of them; all four or none)");
  EXPECT_EQ(errorReading(""), file() + ":1: empty file (no header line)");
}

TEST_F(RecordedCsv, NonMonotonicTimeNamesBothLines) {
  EXPECT_EQ(errorReading(kHeader + row(1.0, 0) + row(1.1, 0) + row(1.05, 0)),
            file() + ":4: column 'timestamp': 1.05 does not increase (line 3 has 1.1)");
  EXPECT_EQ(errorReading(kHeader + row(1.0, 0) + row(1.0, 0)),
            file() + ":3: column 'timestamp': 1 does not increase (line 2 has 1)");
}

TEST_F(RecordedCsv, NaNAndTextAreRejectedWithTheirLine) {
  EXPECT_EQ(errorReading(kHeader + row(1.0, 0) + "1.1,nan,0,0,0,0,0,1\n"), file() + ":3: column 'tx': 'nan' is not finite");
  EXPECT_EQ(errorReading(kHeader + row(1.0, 0) + "1.1,0,-inf,0,0,0,0,1\n"), file() + ":3: column 'ty': '-inf' is not finite");
  EXPECT_EQ(errorReading(kHeader + "1.0,0,0,abc,0,0,0,1\n" + row(1.1, 0)), file() + ":2: column 'tz': 'abc' is not a number");
  EXPECT_EQ(errorReading(kHeader + "1.0,0,0,,0,0,0,1\n" + row(1.1, 0)), file() + ":2: column 'tz': '' is not a number");
  EXPECT_EQ(errorReading(kHeader + row(1.0, 0) + "1.1,0,0,0\n"), file() + ":3: expected 8 fields (as the header), got 4");
  EXPECT_EQ(errorReading(kHeader + row(1.0, 0) + "1.1,0,0,0,0,0,0,0\n"), file() + ":3: the quaternion is zero");
}

TEST_F(RecordedCsv, FewerThanTwoSamplesIsAnError) {
  EXPECT_EQ(errorReading(kHeader + row(1.0, 0)), file() + ":2: 1 sample(s); a recording needs at least 2");
  EXPECT_EQ(errorReading(kHeader), file() + ":1: 0 sample(s); a recording needs at least 2");
}

TEST_F(RecordedCsv, GapLongerThanMaxGapIsAnError) {
  EXPECT_EQ(errorReading(kHeader + row(1.0, 0) + row(1.1, 0) + row(1.7, 0) + row(1.8, 0)),
            file() + ":4: a gap of 0.6 s after line 3 (target.recorded.max_gap_s is 0.5)");
  EXPECT_EQ(errorReading(kHeader + row(1.0, 0) + row(1.1, 0) + row(1.7, 0), 1.0), "");  // allowed when configured
}

TEST_F(RecordedCsv, ColumnsAreConfigurable) {
  const std::string f = write("ok.csv", "x,time,y,z\n5,0,0,0\n6,0.1,0,0\n");
  const sim::Recording r = readRecordingCsv(f, parseRecordingColumns("time, x, y, z"), 0.5);
  EXPECT_EQ(r.p[1].x(), 6.0);
  EXPECT_THROW(parseRecordingColumns("t,x,y"), std::invalid_argument);
  EXPECT_THROW(parseRecordingColumns("t,x,y,z,qx"), std::invalid_argument);
}

TEST_F(RecordedCsv, ScenarioErrorsNameTheKey) {
  const std::string f = write("line.csv", lineCsv(2.0, Vec3(1, 0, 0), 5.0));
  EXPECT_EQ(errorOf([&] { loadScenario("", {"target.path=recorded"}); }),
            "config/sim.yaml: target.recorded.file: must name a CSV file when target.path is recorded");
  EXPECT_NE(errorOf([&] { loadScenario("", {"target.path=recorded", "target.recorded.file=/nonexistent/r.csv"}); })
                .find("--set: target.recorded.file: file not found (tried "
                      "/nonexistent/r.csv)"),
            std::string::npos);
  EXPECT_EQ(errorOf([&] {
              loadScenario("", {"target.path=recorded", "target.recorded.file=" + f, "target.recorded.columns=t,x,y,z",
                                "target.recorded.time_offset_s=5.0"});
            }),
            "--set: target.recorded.time_offset_s: must be in [0, 5) s (the "
            "duration of " + f + "), got 5");
  EXPECT_NE(errorOf([&] { loadScenario("", {"target.path=recorded", "target.recorded.file=" + f}); })
                .find(f + ":1: column 'timestamp' missing"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { loadScenario("", {"target.recorded.columns=a,b"}); }).find("target.recorded.columns: must name 4"),
            std::string::npos);
  // Other paths do not read the file.
  EXPECT_EQ(errorOf([&] { loadScenario("", {"target.path=linear", "target.recorded.file=/nonexistent/r.csv"}); }), "");
}

TEST_F(RecordedCsv, TheRepositoryRecordingsLoadFromTheRepository) {
  for (const char* name : {"uzh_fpv_indoor_forward_3", "uzh_fpv_indoor_forward_5", "uzh_fpv_indoor_forward_6"}) {
    const ScenarioParams s = loadScenario(
        "", {"target.path=recorded", std::string("target.recorded.file=data/trajectories/") + name + ".csv"});
    ASSERT_TRUE(s.target_path.recorded) << name;
    EXPECT_TRUE(s.target_path.recorded->hasAttitude());
    EXPECT_GT(s.target_path.recorded->duration(), 19.0);
  }
}

TEST_F(RecordedCsv, RecordedFlightEndsEscapedWhenTheRecordingEndsUncaught) {
  // A 2 s recording 6 m off: too short to be caught; the flight ends when it does.
  const std::string f = write("line.csv", lineCsv(1.0, Vec3(1, 0, 0), 2.0));
  const std::vector<std::string> sets = {"detector.kind=analytic", "target.path=recorded", "target.recorded.file=" + f,
                                         "target.recorded.columns=t,x,y,z"};
  const std::string base = std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/";
  const FlightMetrics caught = runFlight(loadScenario(base + "catch_stationary.yaml", sets));
  EXPECT_EQ(outcomeName(caught.outcome), std::string("escaped"));
  EXPECT_NEAR(caught.sim_time_s, 2.0, 0.0021);
  // Catching off: the recording's end plays the time limit's part.
  const FlightMetrics followed = runFlight(loadScenario(base + "follow_linear_2ms.yaml", sets));
  EXPECT_EQ(outcomeName(followed.outcome), std::string("followed"));
  EXPECT_NEAR(followed.sim_time_s, 2.0, 0.0021);
}

TEST_F(RecordedCsv, RecordedStraightLineFliesLikeTheLinearPath) {
  // The linear path at 2 m/s, azimuth 30°, level, against a recording of the
  // same line (a spline reproduces a line exactly): the same flight.
  const double phi = 30.0 * M_PI / 180.0;
  const std::string f = write("line.csv", lineCsv(2.0, Vec3(std::cos(phi), std::sin(phi), 0.0), 12.0));
  const std::string base = std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/follow_linear_2ms.yaml";
  const std::vector<std::string> common = {"detector.kind=analytic", "scenario.duration_s=8"};
  std::vector<std::string> lin = common, rec = common;
  for (const char* s : {"target.path=linear", "target.phi_min_deg=30", "target.phi_max_deg=30", "target.theta_min_deg=90",
                        "target.theta_max_deg=90"}) {
    lin.push_back(s);
  }
  for (const std::string& s : {std::string("target.path=recorded"), "target.recorded.file=" + f,
                               std::string("target.recorded.columns=t,x,y,z")}) {
    rec.push_back(s);
  }
  FlightOptions o;
  o.keep_series = true;
  const FlightMetrics a = runFlight(loadScenario(base, lin), o), b = runFlight(loadScenario(base, rec), o);
  EXPECT_EQ(outcomeName(a.outcome), std::string("followed"));
  EXPECT_EQ(outcomeName(b.outcome), std::string("followed"));
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
  ASSERT_EQ(a.series.size(), b.series.size());
  ASSERT_GT(a.series.size(), 70u);
  double most = 0.0;
  for (std::size_t i = 0; i < a.series.size(); ++i) most = std::max(most, std::abs(a.series[i].distance_m - b.series[i].distance_m));
  EXPECT_LT(most, 1e-6) << "largest difference of the carrier-target distance, m";
}

TEST_F(RecordedCsv, TheRepositoryRecordingsStayCloseToTheirSamples) {
  // docs/CONFIG.md "Recorded flights" quotes what this prints (smoothing_hz 2).
  for (const char* name : {"uzh_fpv_indoor_forward_3", "uzh_fpv_indoor_forward_5", "uzh_fpv_indoor_forward_6"}) {
    const std::string f = std::string(RMPCATCH_SOURCE_DIR) + "/data/trajectories/" + name + ".csv";
    const sim::Recording r = readRecordingCsv(f, RecordingColumns{}, 0.5);
    const sim::RecordedTrack track(r, 2.0, sim::RecordedFrame::kRdf);
    std::printf("| %s | %zu | %.4f m | %.4f m | %.1f m/s² |\n", name, track.samples(), track.residualRms(),
                track.residualMax(), track.maxAcceleration());
    // The recorded flight (not a bound on the noise): within a few centimetres.
    EXPECT_LT(track.residualRms(), 0.05) << name;
    EXPECT_LT(track.residualMax(), 0.25) << name;
    EXPECT_LT(track.maxAcceleration(), 60.0) << name;
    // At rest on the floor at the start: the rdf frame makes the body upright.
    const Vec3 up = track.attitude(track.startTime()) * Vec3::UnitZ();
    EXPECT_GT(up.z(), 0.99) << name;
  }
}

TEST(RecordedCampaign, CoversEachRecordingEveryTwoSecondsWhileEightSecondsRemain) {
  const Campaign c = loadCampaign(std::string(RMPCATCH_SOURCE_DIR) + "/config/campaigns/recorded.yaml");
  ASSERT_EQ(c.info.cells.size(), c.scenarios.size());
  // Per recording: the offsets flown, each with 2 heights x 4 yaws x 4 pilots.
  std::map<std::string, std::set<double>> offsets;
  std::map<std::string, double> duration;
  std::set<double> yaws, heights;
  std::set<std::string> pilots;
  for (std::size_t i = 0; i < c.scenarios.size(); ++i) {
    const ScenarioParams& s = c.scenarios[i];
    ASSERT_EQ(s.target_path.kind, sim::PathKind::kRecorded) << c.info.cells[i].name;
    ASSERT_TRUE(s.target_path.recorded);
    EXPECT_TRUE(s.target_path.recorded->hasAttitude());
    EXPECT_TRUE(s.catch_enabled);
    EXPECT_EQ(c.info.cells[i].success, SuccessCriterion::kCaught);
    // The recording ends the flight, never the time limit.
    EXPECT_GT(s.duration_s, s.target_path.recorded->duration() - s.target_path.recorded_time_offset_s);
    const std::string file = std::to_string(s.target_path.recorded->samples());  // tells the three apart
    offsets[file].insert(s.target_path.recorded_time_offset_s);
    duration[file] = s.target_path.recorded->duration();
    yaws.insert(s.target_path.recorded_yaw_rad);
    heights.insert(s.target_distance_min_m);
    EXPECT_EQ(s.target_distance_min_m, s.target_distance_max_m);
    pilots.insert(s.pilot.kind);
  }
  EXPECT_EQ(offsets.size(), 3u);
  EXPECT_EQ(yaws.size(), 4u);
  EXPECT_EQ(heights.size(), 2u);
  EXPECT_EQ(pilots, (std::set<std::string>{"rmp", "interceptor", "pn", "pursuit"}));
  std::size_t n_offsets = 0;
  for (const auto& [file, set] : offsets) {
    // 0, 2, 4, ... up to the last start that leaves at least 8 s.
    const int expected = static_cast<int>(std::floor((duration[file] - 8.0) / 2.0)) + 1;
    EXPECT_EQ(static_cast<int>(set.size()), expected) << file << " samples";
    int k = 0;
    for (double o : set) EXPECT_EQ(o, 2.0 * k++);
    n_offsets += set.size();
  }
  EXPECT_EQ(c.info.cells.size(), n_offsets * 2 * 4 * 4);
  EXPECT_EQ(c.info.flightCount(), 2 * c.info.cells.size());
}

TEST_F(RecordedCsv, TheTargetBodyFollowsTheRecordedAttitude) {
  // A level recording whose quaternion turns 1 rad/s about z, placed with a
  // 30° yaw: the world's target body turns with it; without quaternion
  // columns it stays upright.
  std::ostringstream os;
  os.precision(17);
  os << "timestamp,tx,ty,tz,qx,qy,qz,qw\n";
  for (int i = 0; i <= 30; ++i) {
    const double t = 0.1 * i, yaw = 1.0 * t;
    os << 50.0 + t << "," << 0.5 * t << ",0,0,0,0," << std::sin(0.5 * yaw) << "," << std::cos(0.5 * yaw) << "\n";
  }
  const std::string f = write("turning.csv", os.str());
  const std::string base = std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/follow_linear_2ms.yaml";
  const ScenarioParams s = loadScenario(base, {"detector.kind=analytic", "target.path=recorded",
                                               "target.recorded.file=" + f, "target.recorded.yaw_deg=30"});
  auto flight = makeFlight(s);
  flight->reset(s.seed);
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(flight->step());  // 2 s
  const Quat expected(Eigen::AngleAxisd(30.0 * M_PI / 180.0 + 2.0, Vec3::UnitZ()));
  EXPECT_NEAR(flight->world().targetOrientation().angularDistance(expected), 0.0, 1e-9);
  const ScenarioParams bare = loadScenario(
      base, {"detector.kind=analytic", "target.path=recorded", "target.recorded.file=" + write("bare.csv", lineCsv(1.0, Vec3(1, 0, 0), 3.0)),
             "target.recorded.columns=t,x,y,z", "target.recorded.yaw_deg=30"});
  auto upright = makeFlight(bare);
  upright->reset(bare.seed);
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(upright->step());
  EXPECT_NEAR(upright->world().targetOrientation().angularDistance(Quat::Identity()), 0.0, 1e-12);
}

TEST_F(RecordedCsv, ATiltedTargetMeetingTheNetsPocketOverTheRingIsCaught) {
  // A still target tilted 40° about x (a racing quadrotor's attitude), its
  // centre 0.16 m above the carrier's origin: its lower edge reaches below
  // the ring's plane (0.12 m) into the net's pocket before its centre crosses
  // the plane. Over the ring (0.05 m off the axis) that is the net catching
  // it; beside the ring (0.40 m off, outside the 0.32 m radius) it is the
  // carrier's body.
  std::ostringstream os;
  os.precision(17);
  os << "timestamp,tx,ty,tz,qx,qy,qz,qw\n";
  const double half = 20.0 * M_PI / 180.0;
  for (int i = 0; i <= 20; ++i) os << 0.1 * i << ",0,0,0," << std::sin(half) << ",0,0," << std::cos(half) << "\n";
  const std::string f = write("tilted.csv", os.str());
  const std::string base = std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/catch_stationary.yaml";
  auto fly = [&](const std::string& where) {
    return runFlight(loadScenario(base, {"detector.kind=analytic", "world.profile=field", "pilot.kind=interceptor",
                                         "planner.switches.catching_enabled=true", "carrier.start=[0,0,10]",
                                         "target.path=recorded", "target.recorded.file=" + f, "target.start=absolute",
                                         "target.position=" + where}));
  };
  const FlightMetrics over = fly("[0.05,0,10.16]");
  EXPECT_EQ(outcomeName(over.outcome), std::string("caught"));
  EXPECT_LT(over.sim_time_s, 0.01);
  EXPECT_NEAR(over.capture_horizontal_miss_m, 0.05, 0.01);
  EXPECT_LT(over.capture_relative_speed_mps, 0.5);
  const FlightMetrics beside = fly("[0.40,0,10.08]");
  EXPECT_EQ(outcomeName(beside.outcome), std::string("collision"));
  EXPECT_TRUE(beside.collision_contact);
  EXPECT_LT(beside.sim_time_s, 0.01);
}
