// The rendered detector's windows in closed-loop flights: every frame the
// flight's detector sees (window renders, the default) is detected again by a
// full-frame detector on the same world state; detections and pixels must be
// the same. Flights: a 4 m/s linear target caught by the RMP pilot (the target
// grows from a few dozen pixels to most of the image), and a hovering carrier
// whose target flies out of the image (frames with nothing to render, then lost).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "rmpcatch/flight/flight.hpp"

using namespace rmpcatch;
using namespace rmpcatch::flight;

namespace {

FlightParams renderedParams(double duration_s, const std::string& path, double speed_mps) {
  FlightParams p;
  p.duration_s = duration_s;
  p.perception.detector = PerceptionParams::Detector::kRendered;
  p.world = cameraWorld(p, false);
  p.target_path.kind = sim::parsePathKind(path);
  p.target_path.speed_mps = speed_mps;
  p.planner.target_speed_mps = speed_mps;
  return p;
}

// On each camera frame: the same world through a window detector (as the
// flight's) and a full-frame one; compares them and the flight's raw detection.
class WindowVsFullObserver : public FlightObserver {
 public:
  explicit WindowVsFullObserver(Flight& flight) : flight_(flight) {}
  void onCameraFrame(const Flight& f, const Detection& raw, const Detection&) override {
    if (!window_) {
      render::RenderedDetectorParams wp = f.params().perception.rendered;
      wp.roi = true;
      render::RenderedDetectorParams fp = wp;
      fp.roi = false;
      window_ = std::make_unique<render::RenderedDetector>(flight_.renderer(), wp);
      full_ = std::make_unique<render::RenderedDetector>(flight_.renderer(), fp);
    }
    const Detection a = window_->detect(f.world(), raw.t_s);
    const Detection b = full_->detect(f.world(), raw.t_s);
    ++frames;
    const render::RenderedFrameInfo& info = window_->lastFrame();
    windows += info.used_roi ? 1 : 0;
    skipped += info.skipped_render ? 1 : 0;
    fallbacks += info.roi_fallback ? 1 : 0;
    valid += b.valid ? 1 : 0;
    if (a.valid != b.valid || raw.valid != b.valid) ++valid_mismatch;
    if (b.valid) {
      max_du = std::max({max_du, std::fabs(a.u_px - b.u_px), std::fabs(raw.u_px - b.u_px)});
      max_dv = std::max({max_dv, std::fabs(a.v_px - b.v_px), std::fabs(raw.v_px - b.v_px)});
      if (a.u_px != b.u_px || a.v_px != b.v_px || a.d_m != b.d_m || raw.u_px != b.u_px || raw.d_m != b.d_m) {
        ++not_identical;
      }
    }
    if (info.used_roi) {
      // The window's pixels are the full frame's crop.
      const render::Image& part = window_->lastImage();
      const render::Image& whole = full_->lastImage();
      const render::Roi& roi = info.window;
      for (int y = 0; y < roi.height; ++y) {
        const int fy = whole.height - roi.row0 - roi.height + y;
        for (int x = 0; x < roi.width; ++x) {
          const std::uint8_t* p = &part.rgb[static_cast<std::size_t>(3 * (y * roi.width + x))];
          const std::uint8_t* q = &whole.rgb[static_cast<std::size_t>(3 * (fy * whole.width + x + roi.col0))];
          if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2]) ++pixels_differing;
        }
      }
      // ... and the full frame has no target pixel outside the window.
      const perception::Blob& bb = full_->lastBlob();
      if (bb.found && (bb.col_min < roi.col0 || bb.row_min < roi.row0 || bb.col_max >= roi.col0 + roi.width ||
                       bb.row_max >= roi.row0 + roi.height)) {
        ++blob_outside_window;
      }
    } else if (info.skipped_render && full_->lastBlob().found) {
      ++blob_outside_window;  // nothing rendered, yet the full frame shows the target
    }
  }

  int frames = 0, windows = 0, skipped = 0, fallbacks = 0, valid = 0;
  int valid_mismatch = 0, not_identical = 0, pixels_differing = 0, blob_outside_window = 0;
  double max_du = 0.0, max_dv = 0.0;

 private:
  Flight& flight_;
  std::unique_ptr<render::RenderedDetector> window_, full_;
};

// Uses the camera and holds its start: the target flies out of the image.
class HoverWatchingPilot : public Pilot {
 public:
  std::string kind() const override { return "hover-watching"; }
  bool usesCamera() const override { return true; }
  void reset(const PilotSetup& setup) override { start_ = setup.start.p_world; }
  bool plan(const PilotInput& in, Trajectory& out) override {
    out = holdTrajectory(start_, 0.0, in.t_s);
    return true;
  }

 private:
  Vec3 start_ = Vec3::Zero();
};

void expectSameAsFullFrames(const WindowVsFullObserver& o) {
  EXPECT_EQ(o.valid_mismatch, 0);
  EXPECT_LE(o.max_du, 0.1);
  EXPECT_LE(o.max_dv, 0.1);
  EXPECT_EQ(o.not_identical, 0);  // in fact bit for bit
  EXPECT_EQ(o.pixels_differing, 0);
  EXPECT_EQ(o.blob_outside_window, 0);
  EXPECT_EQ(o.fallbacks, 0);
}

}  // namespace

TEST(RenderedWindow, CatchFlightDetectionsEqualFullFrameDetections) {
  FlightParams p = renderedParams(40.0, "linear", 4.0);
  p.catch_enabled = true;
  Flight f(p);
  WindowVsFullObserver o(f);
  f.attach(o);
  f.reset(2020);
  f.run();
  f.detach(o);
  std::printf("catch flight: %s at %.2f s, %d frames, %d valid, %d windows, %d skipped, max |du| %.3g |dv| %.3g px\n",
              outcomeName(f.outcome()), f.simTime_s(), o.frames, o.valid, o.windows, o.skipped, o.max_du, o.max_dv);
  EXPECT_GE(o.frames, 60);
  EXPECT_GE(o.windows, o.valid);  // every frame with the target was a window render
  expectSameAsFullFrames(o);
}

TEST(RenderedWindow, TargetLeavingTheImageIsSkippedNotRendered) {
  FlightParams p = renderedParams(10.0, "linear", 4.0);
  Flight f(p, std::make_unique<HoverWatchingPilot>());
  WindowVsFullObserver o(f);
  f.attach(o);
  f.reset(7);
  f.run();
  f.detach(o);
  std::printf("hover flight: %s at %.2f s, %d frames, %d valid, %d windows, %d skipped\n", outcomeName(f.outcome()),
              f.simTime_s(), o.frames, o.valid, o.windows, o.skipped);
  EXPECT_EQ(f.outcome(), Outcome::kLost);
  EXPECT_GT(o.valid, 0);
  EXPECT_GT(o.skipped, 0);
  expectSameAsFullFrames(o);
}
