#pragma once
// Finds the target in an RGB frame: colour segmentation of its emissive magenta,
// 8-connected components over pixel runs, the largest component kept. Pure image
// processing; the geometry (centroid and size → position) is in target_estimate.hpp.
#include <cstdint>
#include <vector>

namespace rmpcatch::perception {

/// A packed RGB8 image (3 bytes per pixel, no row padding).
struct ImageView {
  const std::uint8_t* rgb = nullptr;
  int width = 0;
  int height = 0;
  bool bottom_up = false;  ///< first stored row is the bottom row (OpenGL read-back order)
  /// When the pixels are a window of a larger frame: the window's top-left pixel
  /// in that frame and the frame's size (0 = the view is the whole frame). Blobs
  /// are then reported in frame coordinates, computed exactly as from the frame.
  int col0 = 0;
  int row0 = 0;
  int frame_width = 0;
  int frame_height = 0;
};

/// A pixel is target-coloured when r >= min_r, g <= max_g and b >= min_b. The
/// target material is pure magenta (1, 0, 1) with emission 1, so it renders as
/// (255, 0, 255) whatever the light; sky, terrain and the carrier have g well above 90.
struct ColourThreshold {
  int min_r = 160;
  int max_g = 90;
  int min_b = 160;
};

/// One horizontal run of target pixels, in top-down image rows: columns [col0, col1).
struct PixelRun {
  int row = 0;
  int col0 = 0;
  int col1 = 0;
};

struct Blob {
  bool found = false;
  int pixel_count = 0;
  int components = 0;         ///< connected components of target colour in the frame
  int col_min = 0, col_max = 0, row_min = 0, row_max = 0;  ///< bounding box, inclusive
  double centroid_col = 0.0;  ///< mean pixel centre (col + 0.5), top-left origin
  double centroid_row = 0.0;
  bool touches_border = false;  ///< touches the frame's border
  std::vector<PixelRun> runs;  ///< the pixels of the largest component
};

class BlobDetector {
 public:
  explicit BlobDetector(const ColourThreshold& colour = {}) : colour_(colour) {}
  /// The largest 8-connected target-coloured component of `image`. Buffers are
  /// reused between calls (one detector per thread).
  const Blob& find(const ImageView& image);
  const Blob& last() const { return blob_; }
  /// Every 8-connected target-coloured component of at least `min_pixels`
  /// pixels, largest first (equal sizes in scan order); `components` of each
  /// counts all of the frame's. Used for decoys: every candidate blob.
  void findAll(const ImageView& image, int min_pixels, std::vector<Blob>& out);

 private:
  int findRoot(int i);
  /// Runs of target colour and their union-find forest.
  void segment(const ImageView& image);
  /// Pixel count per root into area_; the number of components.
  int countComponents();
  void fill(int root, const ImageView& image, int components, Blob& blob);
  ColourThreshold colour_;
  std::vector<PixelRun> runs_;
  std::vector<int> parent_;
  std::vector<int> area_;
  std::vector<int> roots_;
  Blob blob_;
};

}  // namespace rmpcatch::perception
