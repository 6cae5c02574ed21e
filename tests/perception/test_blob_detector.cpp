#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rmpcatch/perception/blob_detector.hpp"
#include "rmpcatch/perception/target_estimate.hpp"
#include "synthetic_target.hpp"

using namespace rmpcatch;
using namespace rmpcatch::perception;

namespace {

struct Canvas {
  int w, h;
  std::vector<std::uint8_t> px;
  Canvas(int w_, int h_) : w(w_), h(h_), px(static_cast<std::size_t>(3 * w_ * h_), 30) {}
  void set(int col, int row, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    std::uint8_t* p = &px[static_cast<std::size_t>(3 * (row * w + col))];
    p[0] = r; p[1] = g; p[2] = b;
  }
  void rect(int c0, int r0, int c1, int r1) {  // inclusive, magenta
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) set(c, r, 255, 0, 255);
  }
  ImageView view(bool bottom_up = false) const { return {px.data(), w, h, bottom_up}; }
};

}  // namespace

TEST(BlobDetector, EmptyImageFindsNothing) {
  Canvas c(40, 30);
  BlobDetector det;
  EXPECT_FALSE(det.find(c.view()).found);
}

TEST(BlobDetector, KeepsTheLargestComponentAndItsCentroid) {
  Canvas c(64, 48);
  c.rect(10, 5, 19, 9);   // 10 x 5 = 50 px, centre of pixel centres (15, 7.5)
  c.rect(40, 30, 42, 32);  // 9 px
  BlobDetector det;
  const Blob& b = det.find(c.view());
  ASSERT_TRUE(b.found);
  EXPECT_EQ(b.components, 2);
  EXPECT_EQ(b.pixel_count, 50);
  EXPECT_DOUBLE_EQ(b.centroid_col, 15.0);
  EXPECT_DOUBLE_EQ(b.centroid_row, 7.5);
  EXPECT_EQ(b.col_min, 10);
  EXPECT_EQ(b.row_max, 9);
  EXPECT_FALSE(b.touches_border);
}

TEST(BlobDetector, DiagonalNeighboursAreConnectedAndUShapesMerge) {
  Canvas c(20, 20);
  for (int k = 0; k < 6; ++k) c.set(3 + k, 3 + k, 255, 0, 255);  // a diagonal line
  c.rect(12, 2, 12, 10);   // U shape: two legs joined at the bottom row only
  c.rect(16, 2, 16, 10);
  c.rect(12, 10, 16, 10);
  BlobDetector det;
  const Blob& b = det.find(c.view());
  EXPECT_EQ(b.components, 2);
  EXPECT_EQ(b.pixel_count, 9 + 9 + 3);
}

TEST(BlobDetector, BottomUpRowsGiveTopDownCoordinates) {
  Canvas c(16, 12);
  c.rect(2, 1, 3, 2);  // stored rows 1..2 of a bottom-up image are rows 9..10 top-down
  BlobDetector det;
  const Blob& b = det.find(c.view(true));
  EXPECT_DOUBLE_EQ(b.centroid_row, 10.0);
  EXPECT_EQ(b.row_min, 9);
}

TEST(BlobDetector, ColourThresholdRejectsSkyTerrainAndDarkMagenta) {
  Canvas c(10, 10);
  c.set(1, 1, 140, 178, 230);  // sky
  c.set(3, 3, 90, 110, 70);    // terrain
  c.set(5, 5, 120, 0, 120);    // too dark
  c.set(7, 7, 250, 40, 245);   // target
  BlobDetector det;
  const Blob& b = det.find(c.view());
  EXPECT_EQ(b.pixel_count, 1);
  EXPECT_DOUBLE_EQ(b.centroid_col, 7.5);
}

TEST(BlobDetector, TouchingTheBorderIsReported) {
  Canvas c(10, 10);
  c.rect(0, 4, 2, 5);
  BlobDetector det;
  EXPECT_TRUE(det.find(c.view()).touches_border);
}

// The planar silhouette through tilted cameras, any target yaw: the rectified
// centroid lands on the projection of the centre and the polar moment gives the
// height, both far inside the 1 px / 5 % budget.
void checkRectifiedEstimate(int width, int height, double tol_px) {
  const CameraModel cam = CameraModel(CameraIntrinsics{}).scaled(width, height);
  BlobDetector det;
  TargetShape shape;
  {
    const Vec3 p(0, 0, 3.0);
    const auto img = test::renderSynthetic(cam, Mat3::Identity(), p, 0.3);
    calibrateMoments(planeMoments(det.find({img.data(), cam.width(), cam.height(), false}), cam, Mat3::Identity()),
                     p, shape);
  }
  EXPECT_NEAR(shape.area_m2, 0.0303, 0.0303 * 0.02);
  EXPECT_NEAR(shape.polar_moment_m4, 4.14e-4, 4.14e-4 * 0.03);
  struct Case { double roll, pitch, yaw, tyaw; Vec3 p; };
  const Case cases[] = {{0.2, -0.1, 0.5, 0.0, {1.0, 0.5, 4.0}},   {-0.4, 0.1, 2.5, 0.7, {-2.0, 1.5, 5.0}},
                        {0.1, 0.4, -1.0, 1.3, {3.0, -2.0, 6.0}},  {0.0, -0.3, 3.1, 0.2, {0.5, 2.5, 4.5}},
                        {0.3, 0.3, 1.5, 2.0, {2.0, 2.0, 3.5}}};
  for (const auto& k : cases) {
    const Mat3 R = (Eigen::AngleAxisd(k.yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(k.pitch, Vec3::UnitY()) *
                    Eigen::AngleAxisd(k.roll, Vec3::UnitX())).toRotationMatrix();
    const Vec3 p_cam = R.transpose() * k.p;
    const Eigen::Vector2d uv_true = cam.project(p_cam);
    ASSERT_TRUE(cam.inImage(uv_true));
    const auto img = test::renderSynthetic(cam, R, k.p, k.tyaw);
    const Blob& b = det.find({img.data(), cam.width(), cam.height(), false});
    const TargetEstimate e = estimateTarget(planeMoments(b, cam, R), shape, R);
    ASSERT_TRUE(e.ok);
    const Eigen::Vector2d uv = cam.project(e.p_cam);
    EXPECT_NEAR(uv.x(), uv_true.x(), tol_px) << width << "x" << height << " roll " << k.roll << " pitch " << k.pitch;
    EXPECT_NEAR(uv.y(), uv_true.y(), tol_px) << width << "x" << height << " roll " << k.roll << " pitch " << k.pitch;
    EXPECT_NEAR(e.p_cam.norm(), k.p.norm(), 0.02 * k.p.norm());
    // The plain centroid is biased by perspective; the rectified one is not.
    const Eigen::Vector2d raw = cam.uvFromPixel(b.centroid_col - 0.5, b.centroid_row - 0.5);
    EXPECT_GT((raw - uv_true).norm(), (uv - uv_true).norm());
  }
}

// Pixel quantisation limits the centroid: ~0.3 px at 640x480 for a 30-60 px blob.
TEST(TargetEstimate, RectifiedMomentsRecoverPositionUnderTiltAndYaw640) { checkRectifiedEstimate(640, 480, 0.4); }
TEST(TargetEstimate, RectifiedMomentsRecoverPositionUnderTiltAndYaw2048) { checkRectifiedEstimate(2048, 1536, 0.25); }

TEST(TargetEstimate, CentroidHeightCalibrationSolvesTheRayOffset) {
  // A synthetic point 10 mm above the centre: c = (T_xy) / (T_z + h).
  PlaneMoments m;
  const Vec3 t(2.0, -1.0, 5.0);
  m.centroid = t.head<2>() / (t.z() + 0.01);
  TargetShape shape;
  calibrateCentroidHeight(m, t, shape);
  EXPECT_NEAR(shape.centroid_height_m, 0.01, 1e-12);
}

// A window of a frame holding every target pixel, with its offset, gives exactly
// the frame's blob (frame coordinates, same runs in the same order, same sums),
// both row orders.
TEST(BlobDetector, AWindowWithItsOffsetGivesTheFramesBlobExactly) {
  Canvas c(64, 48);
  c.rect(20, 10, 31, 17);
  c.rect(32, 18, 36, 30);  // diagonal neighbour: one component
  c.rect(60, 45, 61, 46);  // a second, smaller component, outside the window
  c.set(27, 12, 30, 30, 30);  // a hole
  const int col0 = 17, row0 = 8, ww = 40, wh = 36;
  for (bool bottom_up : {false, true}) {
    // The window's pixels, in the same memory row order as the frame.
    std::vector<std::uint8_t> win(static_cast<std::size_t>(3 * ww * wh));
    for (int r = 0; r < wh; ++r) {
      const int frame_row = row0 + r;  // top-down
      const int mem_w = bottom_up ? wh - 1 - r : r;
      for (int k = 0; k < 3 * ww; ++k) {  // the canvas is stored top-down
        win[static_cast<std::size_t>(3 * ww * mem_w + k)] =
            c.px[static_cast<std::size_t>(3 * (frame_row * c.w + col0) + k)];
      }
    }
    std::vector<std::uint8_t> frame = c.px;
    if (bottom_up) {  // the frame stored bottom row first
      for (int r = 0; r < c.h; ++r)
        std::copy_n(&c.px[static_cast<std::size_t>(3 * c.w * (c.h - 1 - r))], 3 * c.w,
                    &frame[static_cast<std::size_t>(3 * c.w * r)]);
    }
    BlobDetector a, b;
    const Blob& full = a.find({frame.data(), c.w, c.h, bottom_up});
    ImageView v{win.data(), ww, wh, bottom_up};
    v.col0 = col0;
    v.row0 = row0;
    v.frame_width = c.w;
    v.frame_height = c.h;
    const Blob& part = b.find(v);
    ASSERT_TRUE(full.found);
    ASSERT_TRUE(part.found);
    EXPECT_EQ(part.pixel_count, full.pixel_count);
    EXPECT_EQ(part.components, full.components - 1);  // the small one is outside the window
    EXPECT_EQ(part.col_min, full.col_min);
    EXPECT_EQ(part.col_max, full.col_max);
    EXPECT_EQ(part.row_min, full.row_min);
    EXPECT_EQ(part.row_max, full.row_max);
    EXPECT_EQ(part.centroid_col, full.centroid_col);  // bit for bit
    EXPECT_EQ(part.centroid_row, full.centroid_row);
    EXPECT_EQ(part.touches_border, full.touches_border);
    ASSERT_EQ(part.runs.size(), full.runs.size());
    for (std::size_t i = 0; i < part.runs.size(); ++i) {
      EXPECT_EQ(part.runs[i].row, full.runs[i].row);
      EXPECT_EQ(part.runs[i].col0, full.runs[i].col0);
      EXPECT_EQ(part.runs[i].col1, full.runs[i].col1);
    }
  }
}

TEST(BlobDetector, FindAllReportsEveryComponentLargestFirst) {
  Canvas c(80, 60);
  c.rect(40, 30, 42, 32);  // 9 px, centre (41.5, 31.5)
  c.rect(10, 5, 19, 9);    // 50 px
  c.rect(60, 2, 61, 3);    // 4 px
  c.rect(2, 50, 4, 52);    // 9 px, below the other one: after it in scan order
  BlobDetector det;
  std::vector<Blob> all;
  det.findAll(c.view(), 1, all);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].pixel_count, 50);
  EXPECT_EQ(all[1].pixel_count, 9);
  EXPECT_EQ(all[2].pixel_count, 9);
  EXPECT_EQ(all[3].pixel_count, 4);
  EXPECT_DOUBLE_EQ(all[1].centroid_col, 41.5);  // equal sizes in scan order (row 30 before row 50)
  EXPECT_DOUBLE_EQ(all[2].centroid_row, 51.5);
  for (const Blob& b : all) EXPECT_EQ(b.components, 4);
  // The largest is what find() reports, field for field.
  const Blob largest = det.find(c.view());
  EXPECT_EQ(largest.pixel_count, all[0].pixel_count);
  EXPECT_EQ(largest.centroid_col, all[0].centroid_col);
  EXPECT_EQ(largest.centroid_row, all[0].centroid_row);
  EXPECT_EQ(largest.runs.size(), all[0].runs.size());
  // A minimum size drops the small ones; the same image upside down gives the same blobs.
  det.findAll(c.view(), 9, all);
  EXPECT_EQ(all.size(), 3u);
  Canvas flipped(80, 60);
  for (int r = 0; r < 60; ++r)
    for (int col = 0; col < 80; ++col)
      for (int k = 0; k < 3; ++k) flipped.px[3 * ((59 - r) * 80 + col) + k] = c.px[3 * (r * 80 + col) + k];
  std::vector<Blob> up;
  det.findAll(flipped.view(true), 9, up);
  ASSERT_EQ(up.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(up[i].pixel_count, all[i].pixel_count);
  det.findAll(Canvas(20, 10).view(), 1, all);
  EXPECT_TRUE(all.empty());
}
