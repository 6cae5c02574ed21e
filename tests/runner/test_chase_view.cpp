// The demo's chase video, checked from projected positions: the demo flight's
// log replayed through the chase framing at the video's frame rate.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "rmpcatch/flight/flight.hpp"
#include "rmpcatch/flight/video_observer.hpp"
#include "rmpcatch/runner/flight.hpp"
#include "rmpcatch/render/video.hpp"
#include "rmpcatch/sim/world.hpp"

using namespace rmpcatch;
using namespace rmpcatch::config;
using namespace rmpcatch::runner;
namespace fs = std::filesystem;

namespace {

struct PairSample {
  double t_s;
  Vec3 carrier_world, target_world;
};

/// Time, carrier and target position of every row of a flight's log.csv (columns by name).
std::vector<PairSample> readPairLog(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  if (!std::getline(in, line)) return {};
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string name; std::getline(hs, name, ',');) names.push_back(name);
  const auto col = [&](const std::string& name) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<int>(i);
    ADD_FAILURE() << csv << ": no column " << name;
    return 0;
  };
  const int t = col("t_s"), x = col("x_m"), y = col("y_m"), z = col("z_m");
  const int tx = col("target_x_m"), ty = col("target_y_m"), tz = col("target_z_m");
  std::vector<PairSample> out;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ls(line);
    for (std::string field; std::getline(ls, field, ',');) v.push_back(std::strtod(field.c_str(), nullptr));
    if (static_cast<int>(v.size()) != static_cast<int>(names.size())) continue;
    out.push_back({v[t], Vec3(v[x], v[y], v[z]), Vec3(v[tx], v[ty], v[tz])});
  }
  return out;
}

/// Linear interpolation of the log at t_s (within its time span).
PairSample sampleAt(const std::vector<PairSample>& log, double t_s) {
  std::size_t i = 1;
  while (i + 1 < log.size() && log[i].t_s < t_s) ++i;
  const PairSample &a = log[i - 1], &b = log[i];
  const double s = std::clamp((t_s - a.t_s) / (b.t_s - a.t_s), 0.0, 1.0);
  return {t_s, a.carrier_world + s * (b.carrier_world - a.carrier_world),
          a.target_world + s * (b.target_world - a.target_world)};
}

}  // namespace

// Issue item: the chase view keeps carrier and target inside the middle 80 % of
// the frame (|x_ndc|, |y_ndc| <= 0.8, whole bodies, not only their origins) for
// the whole demo: the embedded default scenario, flown with the analytic detector
// (the same flight as the demo's), its log replayed at the video's 30 fps.
TEST(ChaseView, ChaseViewKeepsCarrierAndTargetInMiddle80PercentOfDemo) {
  const ScenarioParams s = loadScenario("", {"detector.kind=analytic"});
  const fs::path dir = fs::temp_directory_path() / ("rmpcatch_chase_view_" + std::to_string(getpid()));
  fs::remove_all(dir);
  FlightOptions o;
  o.out_dir = dir.string();
  const FlightMetrics m = runFlight(s, o);
  const std::vector<PairSample> log = readPairLog(dir / "log.csv");
  fs::remove_all(dir);
  ASSERT_GT(log.size(), 100u);

  const sim::World world(s.world);  // the demo's model: its free-camera fovy
  const render::VideoParams& vp = s.perception.video;
  const render::ChaseFraming framing = render::chaseFraming(vp, world.model());
  const double r_m = framing.params().body_radius_m;

  struct Worst {
    double reach = 0.0;
    int frame = -1;
    PairSample at{};
    render::FreeCamera cam;
    Eigen::Vector2d carrier_ndc, target_ndc;
  } worst;
  std::optional<render::FreeCamera> cam;
  double max_separation_m = 0.0, max_vertical_m = 0.0;
  int frames = 0;
  constexpr double kBig = 1e9;
  double min_fill_last_2s = kBig, min_fill_t_s = 0.0, worst_reach_last_2s = 0.0;
  for (int k = 0; k / vp.fps <= log.back().t_s + 1e-9; ++k, ++frames) {
    const PairSample p = sampleAt(log, k / vp.fps);
    cam = framing.at(p.carrier_world, p.target_world, cam, 1.0 / vp.fps);
    const Eigen::Vector2d c = framing.projection().ndcReach(*cam, p.carrier_world, r_m);
    const Eigen::Vector2d t = framing.projection().ndcReach(*cam, p.target_world, r_m);
    const double reach = std::max(c.maxCoeff(), t.maxCoeff());
    if (reach > worst.reach) worst = {reach, k, p, *cam, c, t};
    // The pair's vertical extent on screen: both bodies' spheres, from the lowest
    // point either reaches to the highest, as a fraction of the frame's height.
    if (p.t_s >= m.sim_time_s - 2.0) {
      double top = -kBig, bottom = kBig;
      for (const Vec3& b : {p.carrier_world, p.target_world}) {
        const Vec3 q = framing.projection().cameraFromWorld(*cam, b);
        const double y = framing.projection().ndc(*cam, b).y();
        const double r_ndc = q.z() > r_m ? r_m / (std::sqrt(q.z() * q.z() - r_m * r_m) *
                                                   framing.projection().tanHalfY())
                                         : kBig;
        top = std::max(top, y + r_ndc);
        bottom = std::min(bottom, y - r_ndc);
      }
      const double fill = 0.5 * (top - bottom);
      if (fill < min_fill_last_2s) min_fill_last_2s = fill, min_fill_t_s = p.t_s;
      worst_reach_last_2s = std::max(worst_reach_last_2s, reach);
    }
    max_separation_m = std::max(max_separation_m, (p.target_world - p.carrier_world).norm());
    max_vertical_m = std::max(max_vertical_m, p.target_world.z() - p.carrier_world.z());
  }
  std::printf("  demo: %s after %.2f s, %d chase frames, separation up to %.1f m (%.1f m above)\n",
              outcomeName(m.outcome), m.sim_time_s, frames, max_separation_m, max_vertical_m);
  std::printf("  worst frame %d (t %.3f s): carrier (%.2f %.2f %.2f) reaches ndc (%.3f, %.3f), "
              "target (%.2f %.2f %.2f) reaches ndc (%.3f, %.3f); camera %.1f m, elevation %.1f deg; "
              "margin to the 0.8 box %.3f ndc\n",
              worst.frame, worst.at.t_s, worst.at.carrier_world.x(), worst.at.carrier_world.y(),
              worst.at.carrier_world.z(), worst.carrier_ndc.x(), worst.carrier_ndc.y(), worst.at.target_world.x(),
              worst.at.target_world.y(), worst.at.target_world.z(), worst.target_ndc.x(), worst.target_ndc.y(),
              worst.cam.distance_m, worst.cam.elevation_deg, 0.8 - worst.reach);
  std::printf("  last 2 s before capture: the pair fills at least %.3f of the frame height (t %.3f s), "
              "reaches ndc %.3f at most\n",
              min_fill_last_2s, min_fill_t_s, worst_reach_last_2s);
  EXPECT_GT(frames, 30);
  EXPECT_EQ(m.outcome, flight::Outcome::kCaught);
  EXPECT_GE(min_fill_last_2s, 0.25) << "pair fills " << min_fill_last_2s << " of the frame height at t "
                                    << min_fill_t_s << " s (capture at " << m.sim_time_s << " s)";
  EXPECT_LE(worst_reach_last_2s, 0.8);
  EXPECT_LE(worst.reach, 0.8) << "frame " << worst.frame << " at t " << worst.at.t_s << " s: carrier ndc reach ("
                              << worst.carrier_ndc.transpose() << "), target (" << worst.target_ndc.transpose()
                              << ")";
}

namespace {

/// After the video observer (attach order), on each new chase frame: renders the
/// carrier's and the target's geom groups alone (no sky, no terrain) from the
/// very camera of that frame and segments them by depth (a drawn pixel is
/// nearer than the far plane), so that what is measured is what is drawn.
class DrawnPairProbe : public flight::FlightObserver {
 public:
  struct Frame {
    double t_s;
    render::Roi carrier, target;  // drawn pixel boxes (width 0 = not drawn)
    double distance_m;            // the chase camera's
  };
  DrawnPairProbe(flight::Flight& f, const flight::VideoObserver& video, const render::VideoParams& vp)
      : flight_(f), video_(video), vp_(vp) {}
  void onTick(const flight::Flight& f) override {
    const render::FlightVideo* v = video_.video();
    if (!v || v->frames() == seen_ || !v->lastChaseCamera()) return;
    seen_ = v->frames();
    const mjData* d = mirror_.update(f.world());
    Frame fr{f.time_s(), box(d, *v->lastChaseCamera(), 1), box(d, *v->lastChaseCamera(), 2),
             v->lastChaseCamera()->distance_m};
    frames.push_back(fr);
  }
  std::vector<Frame> frames;

 private:
  render::Roi box(const mjData* d, const render::FreeCamera& cam, int group) {
    render::RenderOptions o;
    o.geom_groups.fill(false);
    o.geom_groups[static_cast<std::size_t>(group)] = true;
    o.skybox = false;
    flight_.renderer().render(d, cam.toMjv(), vp_.chase_width_px, vp_.chase_height_px, o, &rgb_, &depth_);
    int x0 = depth_.width, x1 = -1, y0 = depth_.height, y1 = -1;
    for (int r = 0; r < depth_.height; ++r) {
      for (int c = 0; c < depth_.width; ++c) {
        if (!(depth_.z_m[static_cast<std::size_t>(r * depth_.width + c)] < 50.0f)) continue;  // zfar 60 m
        const int y = depth_.bottom_up ? depth_.height - 1 - r : r;
        x0 = std::min(x0, c), x1 = std::max(x1, c), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
    }
    if (x1 < 0) return {};
    return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
  }
  flight::Flight& flight_;
  const flight::VideoObserver& video_;
  render::VideoParams vp_;
  render::KinematicsMirror mirror_;
  render::Image rgb_;
  render::DepthImage depth_;
  int seen_ = 0;
};

bool inside(const render::Roi& b, int w, int h, double box) {
  const double mx = 0.5 * (1.0 - box) * w, my = 0.5 * (1.0 - box) * h;
  return b.width > 0 && b.col0 >= mx && b.row0 >= my && b.col0 + b.width <= w - mx && b.row0 + b.height <= h - my;
}

bool overlaps(const render::Roi& a, const render::Roi& b) {
  return a.width > 0 && b.width > 0 && a.col0 < b.col0 + b.width && b.col0 < a.col0 + a.width &&
         a.row0 < b.row0 + b.height && b.row0 < a.row0 + a.height;
}

}  // namespace

// Issue item (chase video that shows the catch), measured on what is drawn:
// the demo flown with its chase video; every chase frame's camera re-renders
// carrier and target alone and their drawn pixels are segmented. In the last
// 2 s before capture the pair (from the topmost to the lowest drawn pixel of
// either) fills >= 25 % of the frame's height; both stay inside the middle
// 80 % (their whole drawn boxes) all flight; neither is under the inset.
TEST(ChaseView, DrawnPairFillsAQuarterOfTheHeightInTheLast2sOfTheDemo) {
  const ScenarioParams s = loadScenario("", {"detector.kind=analytic"});
  const fs::path dir = fs::temp_directory_path() / ("rmpcatch_chase_drawn_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  render::VideoParams vp = s.perception.video;
  vp.camera_enabled = false;  // the chase video alone (its inset still renders the upward camera)
  const std::unique_ptr<flight::Flight> f = makeFlight(s, true);
  flight::VideoObserver video(*f, vp, dir.string());
  f->attach(video);
  DrawnPairProbe probe(*f, video, vp);
  f->attach(probe);
  f->reset(s.seed);
  f->run();
  video.close();
  EXPECT_TRUE(video.error().empty()) << video.error();
  EXPECT_TRUE(fs::exists(dir / "chase.mp4"));
  EXPECT_FALSE(fs::exists(dir / "camera.mp4"));
  fs::remove_all(dir);
  ASSERT_EQ(f->outcome(), flight::Outcome::kCaught);
  ASSERT_GT(probe.frames.size(), 60u);

  const int w = vp.chase_width_px, h = vp.chase_height_px;
  const render::Roi inset = video.video() ? video.video()->insetRect() : render::Roi{};
  double min_fill = 1e9, min_fill_t = 0.0, min_fill_distance_m = 0.0;
  int outside = 0, under_inset = 0, last2 = 0;
  double first_outside_t = -1.0;
  for (const DrawnPairProbe::Frame& fr : probe.frames) {
    const bool in = inside(fr.carrier, w, h, 0.8) && inside(fr.target, w, h, 0.8);
    if (!in && outside++ == 0) first_outside_t = fr.t_s;
    if (overlaps(fr.carrier, inset) || overlaps(fr.target, inset)) ++under_inset;
    if (fr.t_s < f->simTime_s() - 2.0) continue;
    ++last2;
    const int top = std::min(fr.carrier.row0, fr.target.row0);
    const int bottom = std::max(fr.carrier.row0 + fr.carrier.height, fr.target.row0 + fr.target.height);
    const double fill = static_cast<double>(bottom - top) / h;
    if (fill < min_fill) min_fill = fill, min_fill_t = fr.t_s, min_fill_distance_m = fr.distance_m;
  }
  const DrawnPairProbe::Frame& last = probe.frames.back();
  std::printf("  %zu chase frames, %d in the last 2 s before capture (%.2f s): drawn pair fills >= %.3f of the "
              "height (t %.3f s, camera %.2f m away); at the last frame carrier %dx%d px, target %dx%d px; frames with a drone "
              "outside the middle 80 %%: %d (first t %.3f s); under the inset: %d\n",
              probe.frames.size(), last2, f->simTime_s(), min_fill, min_fill_t, min_fill_distance_m, last.carrier.width,
              last.carrier.height, last.target.width, last.target.height, outside, first_outside_t, under_inset);
  EXPECT_GE(last2, 55);
  EXPECT_GE(min_fill, 0.25) << "at t " << min_fill_t << " s";
  EXPECT_EQ(outside, 0) << "first at t " << first_outside_t << " s";
  EXPECT_EQ(under_inset, 0);
}
