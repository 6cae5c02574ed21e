#pragma once
// Videos of a flight: an ffmpeg pipe writer (H.264, yuv420p), the camera-video
// overlay (SPEC 5x5 mode grid shaded like thesis Fig. 3.2, detection marker,
// mode and distance as text) and FlightVideo, which renders and writes the
// camera and chase videos frame by frame.
#include <array>
#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rmpcatch/common/types.hpp"
#include "rmpcatch/render/chase_framing.hpp"
#include "rmpcatch/render/detector.hpp"
#include "rmpcatch/render/renderer.hpp"

namespace rmpcatch::render {

/// ffmpeg missing, refusing its arguments, or failing while encoding. One line,
/// with the tail of ffmpeg's own message when there is one.
class VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The encoder to run: $RMPCATCH_FFMPEG when set and not empty, else "ffmpeg"
/// looked up on PATH. Never a configuration key: a scenario or campaign file
/// (shared, downloaded) must not choose an executable.
std::string ffmpegProgram();

struct EncoderParams {
  std::string ffmpeg = "ffmpeg";  ///< executable, looked up on PATH (ffmpegProgram())
  int crf = 23;                   ///< x264 quality (lower = better)
  std::string preset = "veryfast";
};

class VideoWriter {
 public:
  /// Starts ffmpeg writing `path` (H.264, yuv420p). Width and height must be even.
  VideoWriter(const std::string& path, int width, int height, double fps, const EncoderParams& enc = {});
  ~VideoWriter();  ///< closes; errors are swallowed here — call close() to see them
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// One frame of exactly width x height (either row order).
  void write(const Image& frame);
  /// Finishes the file and waits for ffmpeg; throws VideoError if it failed.
  void close();
  int frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(const std::string& what);
  std::string errorTail() const;
  void closeLog();
  std::string path_;
  int width_, height_;
  int pid_ = -1;
  int fd_ = -1;
  int log_fd_ = -1;  ///< ffmpeg's stderr: an unlinked temporary file
  int frames_ = 0;
  std::vector<std::uint8_t> flip_;
};

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

/// Thesis Fig. 3.2 colours: follow white, recover red, catch green.
struct ModeColours {
  static Rgb follow() { return {255, 255, 255}; }
  static Rgb recover() { return {230, 40, 40}; }
  static Rgb catching() { return {40, 200, 60}; }
};

/// What the camera-video overlay shows. Mode ids are the caller's (the planner's);
/// `mode_colours[id]` colours them.
struct OverlayInfo {
  CameraIntrinsics nominal;         ///< the camera (u, v) refer to
  std::array<int, 25> grid_modes{};  ///< mode each 5x5 cell leads to, row-major from the top-left
  std::vector<Rgb> mode_colours;
  int mode_id = 0;
  std::string mode_name;
  bool detection_valid = false;
  double u_px = 0.0, v_px = 0.0;    ///< detection in nominal pixels
  double d_m = 0.0;
  double t_s = 0.0;
  /// |target velocity - carrier velocity| (the truth), for the chase video's telemetry strip.
  double relative_speed_mps = std::numeric_limits<double>::quiet_NaN();
};

/// The Fig. 3.2 grid for the current mode: in follow the outer ring leads to
/// recover and (catching enabled) the centre cell to catch; in recover the inner
/// 3x3 leads to follow; in catch the outer ring leads to recover. Any other mode
/// (e.g. prevent ground crash) shades every cell with its own id.
std::array<int, 25> fig32Grid(int current, int follow, int recover, int catching, bool catch_enabled = true);

/// Draws the overlay onto a top-down frame of any size (nominal pixels are scaled
/// by frame height / nominal height, as MuJoCo's fovy-based camera does).
void drawCameraOverlay(Image& frame, const OverlayInfo& info);

/// 5x7 bitmap text (A-Z, 0-9, space . , : - + / % = ( ) _; lower case drawn as
/// upper case, other characters as '?'), `scale` pixels per font pixel.
void drawText(Image& frame, int x, int y, const std::string& text, Rgb colour, int scale = 2);

struct VideoParams {
  bool camera_enabled = true;
  bool chase_enabled = true;
  int camera_width_px = 1024;   ///< even; the camera's fovy is kept, so 4:3 shows the full view
  int camera_height_px = 768;
  int chase_width_px = 960;
  int chase_height_px = 540;
  double fps = 30.0;
  /// Chase view when the model has no camera named "chase" (ChaseFraming): looks
  /// at the carrier–target midpoint from this direction, from chase_distance_m or
  /// farther, as far as keeps both bodies inside the middle 80 % of the frame.
  double chase_distance_m = 5.0;
  double chase_azimuth_deg = 225.0;
  double chase_elevation_deg = -10.0;
  /// Chase-video decorations (none changes a flight): trails of carrier and
  /// target over the last chase_trail_s (0 = none), the upward camera's frame
  /// (with its overlay) as an inset in the top-right corner, chase_inset_fraction
  /// of the chase width (0 = none), and a telemetry strip along the bottom edge
  /// (time, distance, relative speed, mode).
  double chase_trail_s = 3.0;
  double chase_inset_fraction = 0.2;
  bool chase_telemetry = true;
  /// video.chase_framing: the rest of the framing (its min_distance_m,
  /// azimuth_deg, elevation_deg come from the chase_* keys above).
  ChaseFramingParams chase_framing;
  EncoderParams encoder;
};

/// Trails for the chase view: capsules between successive positions of each
/// body (oldest first), appended to a scene as decoration; nothing collides.
struct Trail {
  std::vector<Vec3> points_world;
  float rgba[4] = {1.f, 1.f, 1.f, 1.f};
  double radius_m = 0.012;
};
/// Adds the trails' segments to `scn` (as many as it has room for, newest kept).
void addTrails(mjvScene* scn, const std::vector<Trail>& trails);

/// Pastes `inset` (either row order), shrunk by an integer box filter to at most
/// `width` pixels wide, into `frame` with its top-right corner at
/// (frame.width - margin, margin) and a 2-pixel border of `border`.
void pasteInset(Image& frame, const Image& inset, int width, int margin, Rgb border);

/// The telemetry strip along the bottom of `frame`: darkened band, one line of
/// text (time, distance, relative speed, mode name).
void drawTelemetry(Image& frame, double t_s, double distance_m, double relative_speed_mps,
                   const std::string& mode_name);

/// The chase framing these parameters give in a model (its free-camera fovy,
/// m->vis.global.fovy, and the chase video's aspect).
ChaseFraming chaseFraming(const VideoParams& params, const mjModel* m);

/// DIR/camera.mp4 (upward camera + overlay) and DIR/chase.mp4 (third person).
/// Call frameDue/addFrame once per physics step; frames at k / fps.
class FlightVideo {
 public:
  FlightVideo(Renderer& renderer, const VideoParams& params, const std::string& dir);
  /// Pictures without files (rmpcatch.env's render()): draw() only.
  FlightVideo(Renderer& renderer, const VideoParams& params);
  bool frameDue(double t_s) const { return t_s >= next_t_s_ - 1e-9; }
  /// Renders and writes one frame of each enabled video at world.time().
  void addFrame(const sim::World& world, const OverlayInfo& overlay);
  /// Renders, without writing, the upward camera's frame (`camera`; with the
  /// overlay when `camera_overlay`) and/or the chase frame (`chase`, decorated
  /// as in the video: trails, inset, telemetry) at world.time(), into
  /// lastCameraFrame() (top row first) and lastChaseFrame() (bottom-up).
  void draw(const sim::World& world, const OverlayInfo& overlay, bool camera, bool chase, bool camera_overlay = true);
  /// Closes both files; throws VideoError if ffmpeg failed on either.
  void close();
  int frames() const { return frames_; }
  const Image& lastCameraFrame() const { return camera_; }
  /// The free camera of the last chase frame (none yet, or the model's own "chase" camera).
  const std::optional<FreeCamera>& lastChaseCamera() const { return chase_camera_; }
  /// The last chase frame as written (bottom-up rows), decorations included.
  const Image& lastChaseFrame() const { return chase_; }
  /// Where the inset sits in the chase frame (top-left origin; width 0 = none).
  Roi insetRect() const;

 private:
  int insetWidthPx() const;

 public:

 private:
  Renderer& renderer_;
  VideoParams p_;
  std::unique_ptr<VideoWriter> camera_writer_, chase_writer_;
  KinematicsMirror mirror_;
  Image camera_, chase_;
  double next_t_s_ = 0.0;
  int frames_ = 0;
  std::optional<FreeCamera> chase_camera_;  // the framing's filter state
  double chase_t_s_ = 0.0;                  // time of chase_camera_
  struct TrailSample {
    double t_s;
    Vec3 carrier_world, target_world;
  };
  std::deque<TrailSample> trail_;  // chase frames within chase_trail_s
  std::vector<Trail> trails_;
  Image inset_;
};

}  // namespace rmpcatch::render
