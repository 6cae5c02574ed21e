#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "render_fixture.hpp"
#include "rmpcatch/render/video.hpp"

using namespace rmpcatch;
using namespace rmpcatch::render;

namespace {

std::string run(const std::string& cmd) {
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  char buf[256];
  while (p && fgets(buf, sizeof buf, p.get())) out += buf;
  return out;
}

std::filesystem::path tempDir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("rmpcatch_test_" + name + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(d);
  return d;
}

OverlayInfo followOverlay() {
  OverlayInfo o;
  o.mode_colours = {ModeColours::follow(), ModeColours::recover(), ModeColours::catching()};
  o.grid_modes = fig32Grid(0, 0, 1, 2);
  o.mode_id = 0;
  o.mode_name = "follow";
  return o;
}

}  // namespace

// Issue 4: ffprobe of a 5 s flight at 30 fps shows H.264 with 150 frames (±1) in each file.
TEST(FlightVideo, FiveSecondsAt30FpsIs150H264Frames) {
  sim::World w(test::worldParams());
  Renderer& r = test::sharedRenderer(w.renderModel());
  VideoParams vp;
  vp.camera_width_px = 320;
  vp.camera_height_px = 240;
  vp.chase_width_px = 320;
  vp.chase_height_px = 180;
  const auto dir = tempDir("video");
  FlightVideo video(r, vp, dir.string());
  w.reset(Vec3(0, 0, 10), 0.0, Vec3(1, 0, 15));
  w.setHoverThrust();
  OverlayInfo o = followOverlay();
  for (int step = 0; step <= 2500; ++step) {  // 5 s at 500 Hz, frames at k/30 for k < 150
    const double t = w.time();
    w.setTargetPosition(Vec3(1.0 + 0.4 * t, 0.0, 15.0));
    if (t < 5.0 - 1e-9 && video.frameDue(t)) {
      o.t_s = t;
      o.detection_valid = true;
      o.u_px = 1140.0 * (0.4 * t + 1.0) / 5.0;
      o.d_m = 5.0;
      video.addFrame(w, o);
    }
    w.step();
  }
  video.close();
  EXPECT_EQ(video.frames(), 150);
  for (const char* name : {"camera.mp4", "chase.mp4"}) {
    const std::string file = (dir / name).string();
    const std::string out = run("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                                "stream=codec_name,nb_read_frames -of csv=p=0 '" + file + "' 2>&1");
    int frames = -1;
    char codec[32] = "";
    ASSERT_EQ(std::sscanf(out.c_str(), "%31[^,],%d", codec, &frames), 2) << name << ": " << out;
    EXPECT_STREQ(codec, "h264") << name;
    EXPECT_NEAR(frames, 150, 1) << name;
  }
  std::filesystem::remove_all(dir);
}

TEST(VideoWriter, MissingFfmpegIsAClearError) {
  EncoderParams enc;
  enc.ffmpeg = "/nonexistent/ffmpeg-missing";
  try {
    VideoWriter v("/tmp/never.mp4", 64, 48, 30, enc);
    FAIL() << "no error";
  } catch (const VideoError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot start"), std::string::npos) << e.what();
  }
}

TEST(VideoWriter, FailingFfmpegThrowsInsteadOfHanging) {
  // ffmpeg cannot open the output and exits: a later write or close reports it.
  Image frame;
  frame.width = 64;
  frame.height = 48;
  frame.rgb.assign(64 * 48 * 3, 100);
  bool threw = false;
  try {
    VideoWriter v("/nonexistent-dir/x.mp4", 64, 48, 30);
    for (int k = 0; k < 2000; ++k) v.write(frame);  // 18 MB, more than a pipe buffers
    v.close();
  } catch (const VideoError& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find("x.mp4"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(threw);
}

TEST(VideoWriter, OddSizeIsRejected) {
  EXPECT_THROW(VideoWriter("/tmp/odd.mp4", 65, 48, 30), VideoError);
}

TEST(Overlay, Fig32GridShadesByMode) {
  // follow (0): outer ring → recover (1), centre → catch (2), rest follow.
  const auto g = fig32Grid(0, 0, 1, 2);
  EXPECT_EQ(g[0], 1);
  EXPECT_EQ(g[12], 2);
  EXPECT_EQ(g[6], 0);
  EXPECT_EQ(fig32Grid(0, 0, 1, 2, false)[12], 0);
  // recover: inner 3x3 → follow; catch: inner stays catch, outer → recover.
  EXPECT_EQ(fig32Grid(1, 0, 1, 2)[12], 0);
  EXPECT_EQ(fig32Grid(1, 0, 1, 2)[4], 1);
  EXPECT_EQ(fig32Grid(2, 0, 1, 2)[7], 2);
  EXPECT_EQ(fig32Grid(2, 0, 1, 2)[20], 1);
  // Another mode (ground crash, id 3) shades everything with itself.
  EXPECT_EQ(fig32Grid(3, 0, 1, 2)[12], 3);
}

TEST(Overlay, DrawsCellsMarkerAndText) {
  Image f;
  f.width = 400;
  f.height = 300;
  f.bottom_up = false;
  f.rgb.assign(400 * 300 * 3, 0);
  OverlayInfo o = followOverlay();
  o.detection_valid = true;
  o.u_px = 512.0;  // nominal 2048 wide → +100 px in a 400 px frame
  o.v_px = 0.0;
  o.d_m = 5.0;
  drawCameraOverlay(f, o);
  auto px = [&](int x, int y) { return &f.rgb[static_cast<std::size_t>(3 * (y * 400 + x))]; };
  // Centre cell (catch, green) at (170, 150) away from the marker; outer cell (recover, red).
  EXPECT_GT(px(170, 140)[1], 30);
  EXPECT_LT(px(170, 140)[0], 20);
  EXPECT_GT(px(20, 250)[0], 30);
  EXPECT_LT(px(20, 250)[1], 20);
  // Marker centre is cyan at (300, 150).
  EXPECT_EQ(px(300, 150)[0], 0);
  EXPECT_EQ(px(300, 150)[1], 255);
  EXPECT_EQ(px(300, 150)[2], 255);
  // Some text pixels in the mode colour (white for follow) in the top band.
  int white = 0;
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 200; ++x) white += px(x, y)[0] == 255 && px(x, y)[1] == 255;
  EXPECT_GT(white, 50);
}
