#include "rmpcatch/perception/blob_detector.hpp"

#include <algorithm>
#include <cstring>

namespace rmpcatch::perception {

int BlobDetector::findRoot(int i) {
  while (parent_[i] != i) {
    parent_[i] = parent_[parent_[i]];  // path halving
    i = parent_[i];
  }
  return i;
}

void BlobDetector::segment(const ImageView& image) {
  runs_.clear();
  parent_.clear();
  const int w = image.width;
  const int h = image.height;
  // Window offset: runs, connectivity and sums are in frame coordinates, so a
  // window holding every target pixel gives exactly the frame's blob.
  const int dc = image.col0, dr = image.row0;
  const int min_r = colour_.min_r, max_g = colour_.max_g, min_b = colour_.min_b;
  // With min_r >= 128 a target pixel has a byte with its top bit set, so 32 bytes
  // without one (dark background: the detector's target-only picture) hold none:
  // skip them 10 whole pixels at a time.
  const bool skip_dark = min_r >= 128;
  constexpr std::uint64_t kHigh = 0x8080808080808080ULL;
  // Runs of the previous stored row are [prev_begin, prev_end) in runs_; stored
  // rows are adjacent whichever way up the image is, so connectivity is the same.
  std::size_t prev_begin = 0, prev_end = 0;
  for (int mem_row = 0; mem_row < h; ++mem_row) {
    const std::uint8_t* p = image.rgb + static_cast<std::size_t>(mem_row) * 3 * w;
    const int row = (image.bottom_up ? h - 1 - mem_row : mem_row) + dr;
    const std::size_t row_begin = runs_.size();
    int col = 0;
    while (col < w) {
      if (skip_dark) {
        while (col + 11 <= w) {
          std::uint64_t q[4];
          std::memcpy(q, p + 3 * col, sizeof q);
          if (((q[0] | q[1] | q[2] | q[3]) & kHigh) != 0) break;
          col += 10;
        }
      }
      // Per pixel: most fail on red or green.
      while (col < w && (p[3 * col] < min_r || p[3 * col + 1] > max_g || p[3 * col + 2] < min_b)) {
        ++col;
        if (skip_dark && (col & 15) == 0) break;  // back to the word-wise skip
      }
      if (col < w && (p[3 * col] < min_r || p[3 * col + 1] > max_g || p[3 * col + 2] < min_b)) continue;
      if (col == w) break;
      const int c0 = col;
      while (col < w && p[3 * col] >= min_r && p[3 * col + 1] <= max_g && p[3 * col + 2] >= min_b) ++col;
      const int id = static_cast<int>(runs_.size());
      const int f0 = c0 + dc, f1 = col + dc;
      runs_.push_back({row, f0, f1});
      parent_.push_back(id);
      // 8-connectivity with the previous row: overlapping or diagonally touching.
      for (std::size_t k = prev_begin; k < prev_end; ++k) {
        const PixelRun& q = runs_[k];
        if (q.col0 <= f1 && q.col1 >= f0) {
          const int a = findRoot(static_cast<int>(k));
          const int b = findRoot(id);
          if (a != b) parent_[std::max(a, b)] = std::min(a, b);
        }
      }
    }
    prev_begin = row_begin;
    prev_end = runs_.size();
  }
}

int BlobDetector::countComponents() {
  const int n = static_cast<int>(runs_.size());
  area_.assign(static_cast<std::size_t>(n), 0);
  int components = 0;
  for (int i = 0; i < n; ++i) {
    const int r = findRoot(i);
    if (r == i) ++components;
    area_[r] += runs_[i].col1 - runs_[i].col0;
  }
  return components;
}

void BlobDetector::fill(int root, const ImageView& image, int components, Blob& blob) {
  const int frame_w = image.frame_width > 0 ? image.frame_width : image.width;
  const int frame_h = image.frame_height > 0 ? image.frame_height : image.height;
  const int n = static_cast<int>(runs_.size());
  blob.found = true;
  blob.components = components;
  blob.pixel_count = area_[root];
  blob.col_min = frame_w;
  blob.row_min = frame_h;
  blob.col_max = -1;
  blob.row_max = -1;
  blob.runs.clear();
  double sum_col = 0.0, sum_row = 0.0;
  for (int i = 0; i < n; ++i) {
    if (findRoot(i) != root) continue;
    const PixelRun& r = runs_[i];
    blob.runs.push_back(r);
    const int len = r.col1 - r.col0;
    // Σ (col + 0.5) over the run = len * (col0 + col1) / 2.
    sum_col += 0.5 * len * static_cast<double>(r.col0 + r.col1);
    sum_row += len * (r.row + 0.5);
    blob.col_min = std::min(blob.col_min, r.col0);
    blob.col_max = std::max(blob.col_max, r.col1 - 1);
    blob.row_min = std::min(blob.row_min, r.row);
    blob.row_max = std::max(blob.row_max, r.row);
  }
  blob.centroid_col = sum_col / blob.pixel_count;
  blob.centroid_row = sum_row / blob.pixel_count;
  blob.touches_border =
      blob.col_min == 0 || blob.row_min == 0 || blob.col_max == frame_w - 1 || blob.row_max == frame_h - 1;
}

const Blob& BlobDetector::find(const ImageView& image) {
  blob_ = Blob{};
  segment(image);
  if (runs_.empty()) return blob_;
  const int components = countComponents();
  const int n = static_cast<int>(runs_.size());
  int best = 0;
  for (int i = 1; i < n; ++i) {
    if (area_[i] > area_[best]) best = i;
  }
  fill(best, image, components, blob_);
  return blob_;
}

void BlobDetector::findAll(const ImageView& image, int min_pixels, std::vector<Blob>& out) {
  segment(image);
  std::size_t used = 0;
  if (!runs_.empty()) {
    const int components = countComponents();
    // Roots (a component's first run in scan order), largest first; ties in scan order.
    roots_.clear();
    for (int i = 0; i < static_cast<int>(runs_.size()); ++i) {
      if (parent_[i] == i && area_[i] >= std::max(1, min_pixels)) roots_.push_back(i);
    }
    std::stable_sort(roots_.begin(), roots_.end(), [&](int a, int b) { return area_[a] > area_[b]; });
    if (out.size() < roots_.size()) out.resize(roots_.size());
    for (int r : roots_) fill(r, image, components, out[used++]);
  }
  out.resize(used);
}

}  // namespace rmpcatch::perception
