// The recorded path's maths (issue 23): the smoothing spline against
// independent checks (a line it must reproduce, the interpolating and the
// least-squares limits, finite differences, the documented gain) and the
// placement of a recording on the target's start.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "rmpcatch/sim/recorded_track.hpp"
#include "rmpcatch/sim/target_path.hpp"

using namespace rmpcatch;
using namespace rmpcatch::sim;

namespace {

// Irregular times around 10 Hz (the recordings' first steps are 0.058-0.065 s).
std::vector<double> irregularTimes(int n, double t0 = 3.0) {
  std::vector<double> t;
  double x = t0;
  for (int i = 0; i < n; ++i) {
    t.push_back(x);
    x += 0.1 + 0.03 * std::sin(1.7 * i);
  }
  return t;
}

Recording lineRecording(const Vec3& p0, const Vec3& v, double duration_s, double step_s = 0.1) {
  Recording r;
  for (double t = 0.0; t <= duration_s + 1e-9; t += step_s) {
    r.t_s.push_back(100.0 + t);
    r.p.push_back(p0 + v * t);
  }
  return r;
}

}  // namespace

TEST(SmoothingSpline, ReproducesAStraightLineExactlyAtAnySmoothing) {
  // A line has no curvature: it minimises the penalty and the misfit at once.
  const auto t = irregularTimes(40);
  std::vector<double> y;
  for (double x : t) y.push_back(2.0 - 1.5 * x);
  for (double lambda : {0.0, 1e-3, 1.0, 1e4}) {
    const SmoothingSpline s(t, y, lambda);
    for (double x = t.front(); x <= t.back(); x += 0.0137) {
      EXPECT_NEAR(s.value(x), 2.0 - 1.5 * x, 1e-9) << lambda;
      EXPECT_NEAR(s.derivative(x), -1.5, 1e-8) << lambda;
      EXPECT_NEAR(s.secondDerivative(x), 0.0, 1e-7) << lambda;
    }
  }
}

TEST(SmoothingSpline, WithoutSmoothingInterpolatesTheSamples) {
  const auto t = irregularTimes(30);
  std::vector<double> y;
  for (double x : t) y.push_back(std::cos(x) + 0.1 * x * x);
  const SmoothingSpline s(t, y, 0.0);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(s.value(t[i]), y[i], 1e-12);
  // Natural end conditions.
  EXPECT_NEAR(s.secondDerivative(t.front()), 0.0, 1e-12);
  EXPECT_NEAR(s.secondDerivative(t.back()), 0.0, 1e-12);
}

TEST(SmoothingSpline, HeavySmoothingTendsToTheLeastSquaresLine) {
  const auto t = irregularTimes(50);
  std::vector<double> y;
  for (std::size_t i = 0; i < t.size(); ++i) y.push_back(std::sin(3.0 * t[i]) + 0.5 * t[i]);
  // The least-squares line by the normal equations, by hand.
  double st = 0, sy = 0, stt = 0, sty = 0;
  const double n = static_cast<double>(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) st += t[i], sy += y[i], stt += t[i] * t[i], sty += t[i] * y[i];
  const double b = (n * sty - st * sy) / (n * stt - st * st), a = (sy - b * st) / n;
  const SmoothingSpline s(t, y, 1e12);
  for (double x : t) EXPECT_NEAR(s.value(x), a + b * x, 1e-4);
}

TEST(SmoothingSpline, DerivativesAreThoseOfItsValues) {
  const auto t = irregularTimes(25);
  std::vector<double> y;
  for (double x : t) y.push_back(std::sin(2.0 * x) + 0.3 * std::cos(5.0 * x));
  const SmoothingSpline s(t, y, 1e-3);
  const double h = 1e-6;
  for (double x = t.front() + 0.01; x < t.back() - 0.01; x += 0.0311) {
    EXPECT_NEAR(s.derivative(x), (s.value(x + h) - s.value(x - h)) / (2 * h), 1e-6);
    EXPECT_NEAR(s.secondDerivative(x), (s.derivative(x + h) - s.derivative(x - h)) / (2 * h), 1e-5);
  }
}

TEST(SmoothingSpline, VelocityAndAccelerationAreContinuousAtTheKnots) {
  const auto t = irregularTimes(25);
  std::vector<double> y;
  for (std::size_t i = 0; i < t.size(); ++i) y.push_back((i % 3 == 0 ? 1.0 : -0.5) * 0.2 + t[i]);  // rough data
  const SmoothingSpline s(t, y, 1e-4);
  const double e = 1e-9;
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    EXPECT_NEAR(s.value(t[i] - e), s.value(t[i] + e), 1e-7);
    EXPECT_NEAR(s.derivative(t[i] - e), s.derivative(t[i] + e), 1e-6) << "knot " << i;
    EXPECT_NEAR(s.secondDerivative(t[i] - e), s.secondDerivative(t[i] + e), 1e-4) << "knot " << i;
  }
}

TEST(SmoothingSpline, RejectsTooFewSamplesAndNonIncreasingTimes) {
  EXPECT_THROW(SmoothingSpline({1.0}, {2.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(SmoothingSpline({1.0, 1.0, 2.0}, {0, 0, 0}, 0.0), std::invalid_argument);
  EXPECT_THROW(SmoothingSpline({1.0, 2.0}, {0, NAN}, 0.0), std::invalid_argument);
  EXPECT_THROW(SmoothingSpline({1.0, 2.0}, {0, 1}, -1.0), std::invalid_argument);
}

TEST(RecordedTrack, RecoversASineWithItsAnalyticVelocity) {
  // 0.3 Hz, ±2 m, at 10 Hz, smoothing at 2 Hz: the documented gain
  // 1/(1 + (0.3/2)^4) = 0.9995 loses 1 mm; the ends are where sin'' = 0
  // (natural end conditions).
  const double w = 2 * M_PI * 0.3;
  Recording r;
  for (int i = 0; i <= 50; ++i) {
    const double t = 0.1 * i;  // [0, 5] s = 3 half-periods
    r.t_s.push_back(t);
    r.p.emplace_back(2 * std::sin(w * t), 0.5 * t, 0.0);
  }
  const RecordedTrack track(r, 2.0);
  for (double t = 0.0; t <= 5.0; t += 0.01) {
    // The velocity is least accurate at the ends (1 %: natural end conditions).
    const bool inside = t > 0.5 && t < 4.5;
    EXPECT_NEAR(track.position(t).x(), 2 * std::sin(w * t), 5e-3) << t;
    EXPECT_NEAR(track.velocity(t).x(), 2 * w * std::cos(w * t), inside ? 5e-3 : 5e-2) << t;
    EXPECT_NEAR(track.velocity(t).y(), 0.5, 1e-9);
  }
  EXPECT_LT(track.residualRms(), 3e-3);
  EXPECT_LT(track.residualMax(), 5e-3);
}

TEST(RecordedTrack, SmoothingGainMatchesTheDocumentedFormula) {
  // A sine of frequency f sampled at 10 Hz over 40 s: in the middle the fit's
  // amplitude is about 1/(1 + (f/f_c)^4) of the samples'.
  for (double f : {0.5, 1.0, 2.0}) {
    Recording r;
    for (int i = 0; i <= 400; ++i) {
      const double t = 0.1 * i;
      r.t_s.push_back(t);
      r.p.emplace_back(std::sin(2 * M_PI * f * t + 0.3), 0.0, 0.0);
    }
    const RecordedTrack track(r, 2.0);
    double a = 0.0;
    for (double t = 15.0; t <= 25.0; t += 0.005) a = std::max(a, std::abs(track.position(t).x()));
    const double expected = 1.0 / (1.0 + std::pow(f / 2.0, 4));
    EXPECT_NEAR(a, expected, 0.03) << f << " Hz";
  }
}

TEST(RecordedTrack, AccelerationIsBoundedByItsLargestKnotValue) {
  Recording r;
  const auto t = irregularTimes(80, 0.0);
  for (std::size_t i = 0; i < t.size(); ++i) {
    r.t_s.push_back(t[i]);
    r.p.emplace_back(3 * std::sin(t[i]) + 0.05 * ((i * 7) % 5), 2 * std::cos(1.3 * t[i]), 0.02 * ((i * 3) % 4));
  }
  const RecordedTrack track(r, 2.0);
  const double bound = track.maxAcceleration();
  EXPECT_GT(bound, 0.5);
  double most = 0.0;
  for (double x = t.front(); x <= t.back(); x += 0.001) most = std::max(most, track.acceleration(x).norm());
  EXPECT_LE(most, bound + 1e-9);
  EXPECT_GT(most, 0.95 * bound);  // and it is reached (at a knot)
}

TEST(RecordedTrack, RejectsBadArrays) {
  Recording one;
  one.t_s = {1.0};
  one.p = {Vec3::Zero()};
  EXPECT_THROW(RecordedTrack(one, 2.0), std::invalid_argument);
  Recording back = lineRecording(Vec3::Zero(), Vec3(1, 0, 0), 1.0);
  back.t_s[3] = back.t_s[2];
  EXPECT_THROW(RecordedTrack(back, 2.0), std::invalid_argument);
  Recording nan = lineRecording(Vec3::Zero(), Vec3(1, 0, 0), 1.0);
  nan.p[4].y() = NAN;
  EXPECT_THROW(RecordedTrack(nan, 2.0), std::invalid_argument);
  Recording q = lineRecording(Vec3::Zero(), Vec3(1, 0, 0), 1.0);
  q.q.assign(3, Quat::Identity());
  EXPECT_THROW(RecordedTrack(q, 2.0), std::invalid_argument);
}

TEST(RecordedPath, FirstPointLandsOnTheStartAndTheYawTurnsIt) {
  // 3 m/s along +x, climbing 0.5 m/s, recorded far from the origin.
  auto track = std::make_shared<const RecordedTrack>(lineRecording(Vec3(50, -20, -0.7), Vec3(3, 0, 0.5), 10.0), 2.0);
  TargetPathParams p;
  p.kind = sim::PathKind::kRecorded;
  p.recorded = track;
  p.recorded_yaw_rad = M_PI / 2;
  const Vec3 start(1, 2, 15);
  TargetPath path(p, start, 7);
  EXPECT_NEAR((path.position() - start).norm(), 0.0, 1e-12);
  EXPECT_NEAR((path.velocity() - Vec3(0, 3, 0.5)).norm(), 0.0, 1e-9);
  for (int i = 0; i < 1000; ++i) path.advance(0.002);  // 2 s
  EXPECT_NEAR((path.position() - (start + Vec3(0, 6, 1))).norm(), 0.0, 1e-9);
  EXPECT_FALSE(path.ended());
}

TEST(RecordedPath, TimeOffsetPlacesThatPointAndTimeScalePlaysFaster) {
  // x = t^2 / 2 over 10 s (acceleration 1): offset 4 s -> starts at 4 m/s; scale 2 -> 8 m/s.
  Recording r;
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.1 * i;
    r.t_s.push_back(t);
    r.p.emplace_back(0.5 * t * t, 0.0, 0.0);
  }
  auto track = std::make_shared<const RecordedTrack>(r, 50.0);  // nearly interpolating
  TargetPathParams p;
  p.kind = sim::PathKind::kRecorded;
  p.recorded = track;
  p.recorded_time_offset_s = 4.0;
  p.recorded_time_scale = 2.0;
  TargetPath path(p, Vec3(0, 0, 20), 1);
  EXPECT_NEAR(path.position().x(), 0.0, 1e-12);
  EXPECT_NEAR(path.velocity().x(), 8.0, 1e-3);
  for (int i = 0; i < 500; ++i) path.advance(0.002);  // 1 s of flight = recording 4 -> 6 s
  EXPECT_NEAR(path.position().x(), 0.5 * 36 - 0.5 * 16, 1e-3);
  EXPECT_NEAR(path.velocity().x(), 12.0, 1e-2);
}

TEST(RecordedPath, EndsWithTheRecordingAfterItsRemainingTimeOverTheScale) {
  auto track = std::make_shared<const RecordedTrack>(lineRecording(Vec3::Zero(), Vec3(1, 0, 0), 6.0), 2.0);
  TargetPathParams p;
  p.kind = sim::PathKind::kRecorded;
  p.recorded = track;
  p.recorded_time_offset_s = 2.0;
  p.recorded_time_scale = 2.0;  // 4 s left at twice the speed: ends after 2 s
  TargetPath path(p, Vec3::Zero(), 1);
  int steps = 0;
  while (!path.ended() && steps < 100000) path.advance(0.002), ++steps;
  EXPECT_NEAR(steps * 0.002, 2.0, 0.002 + 1e-9);
  EXPECT_NEAR(path.position().x(), 4.0, 1e-9);  // the recording's last point: 6 m - 2 m from the placed one
  const Vec3 last = path.position();
  path.advance(0.5);
  EXPECT_EQ(path.position(), last);  // it stays there
  EXPECT_EQ(path.velocity(), Vec3::Zero());
  // Other kinds never end.
  TargetPathParams lin;
  lin.kind = PathKind::kLinear;
  TargetPath l(lin, Vec3(0, 0, 30), 1);
  for (int i = 0; i < 5000; ++i) l.advance(0.002);
  EXPECT_FALSE(l.ended());
}

TEST(RecordedPath, AttitudeFollowsTheQuaternionTurnedByThePlacementYaw) {
  Recording r = lineRecording(Vec3::Zero(), Vec3(1, 0, 0), 2.0);
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    const double yaw = 0.2 * static_cast<double>(i);  // 2 rad/s about z
    r.q.push_back(Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())));
  }
  auto track = std::make_shared<const RecordedTrack>(r, 2.0);
  TargetPathParams p;
  p.kind = sim::PathKind::kRecorded;
  p.recorded = track;
  p.recorded_yaw_rad = 0.5;
  TargetPath path(p, Vec3::Zero(), 1);
  ASSERT_TRUE(path.hasAttitude());
  for (int i = 0; i < 375; ++i) path.advance(0.002);  // 0.75 s: between samples 7 and 8
  const Quat expected(Eigen::AngleAxisd(0.5 + 2.0 * 0.75, Vec3::UnitZ()));
  EXPECT_NEAR(path.attitude().angularDistance(expected), 0.0, 1e-9);
  // Without quaternions: upright.
  auto bare = std::make_shared<const RecordedTrack>(lineRecording(Vec3::Zero(), Vec3(1, 0, 0), 2.0), 2.0);
  p.recorded = bare;
  TargetPath b(p, Vec3::Zero(), 1);
  EXPECT_FALSE(b.hasAttitude());
  EXPECT_NEAR(b.attitude().angularDistance(Quat::Identity()), 0.0, 1e-12);
}

TEST(RecordedPath, OpticalFrameAttitudeIsTurnedIntoTheBodyFrame) {
  // An rdf frame (x right, y down, z forward) at rest with its z along world
  // +x: the body is upright, facing +x.
  Recording r = lineRecording(Vec3::Zero(), Vec3(0, 0, 0), 1.0);
  Mat3 cam;
  cam.col(0) = Vec3(0, -1, 0);  // right
  cam.col(1) = Vec3(0, 0, -1);  // down
  cam.col(2) = Vec3(1, 0, 0);   // forward
  r.q.assign(r.t_s.size(), Quat(cam));
  const RecordedTrack track(r, 2.0, RecordedFrame::kRdf);
  EXPECT_NEAR(track.attitude(100.5).angularDistance(Quat::Identity()), 0.0, 1e-9);
}
