#pragma once
// The two detectors behind one interface, called by the runner once per camera
// frame with the world in its current state:
//   - AnalyticWorldDetector: pinhole projection of the true target (perception::
//     AnalyticDetector), optionally made invalid when terrain blocks the line of sight;
//   - RenderedDetector: renders the upward camera, finds the magenta blob, and
//     estimates (u, v, d) from its centroid and size.
// Noise, rate and latency are the flight's camera pipeline (flight/sensors.hpp), the same for both.
#include <memory>
#include <string>
#include <vector>

#include "rmpcatch/common/types.hpp"
#include "rmpcatch/perception/analytic_detector.hpp"
#include "rmpcatch/perception/blob_detector.hpp"
#include "rmpcatch/common/camera_model.hpp"
#include "rmpcatch/perception/target_estimate.hpp"
#include "rmpcatch/render/renderer.hpp"
#include "rmpcatch/sim/world.hpp"

namespace rmpcatch::render {

class Detector {
 public:
  virtual ~Detector() = default;
  /// The raw (noise-free) detection of the frame at t_s from the world's current state.
  virtual Detection detect(const sim::World& world, double t_s) = 0;
  virtual std::string kind() const = 0;  ///< "analytic" or "rendered"
  /// Every candidate of the frame (issue 10, decoys): the target's detection
  /// first, then one per decoy the camera sees. Default: the target's only.
  virtual void detectCandidates(const sim::World& world, double t_s, std::vector<Detection>& out) {
    out.assign(1, detect(world, t_s));
  }
  /// Exposure blur (perception/exposure.hpp; off by default): each frame
  /// integrates [t - T, t]. Before each frame the flight passes the target's
  /// and the decoys' velocities (the carrier's are in the world's state).
  void setExposure(const perception::ExposureParams& exposure) { exposure_ = exposure; }
  const perception::ExposureParams& exposure() const { return exposure_; }
  void setSceneMotion(const Vec3& target_velocity, const std::vector<Vec3>& decoy_velocities) {
    target_velocity_ = target_velocity;
    decoy_velocities_ = decoy_velocities;
  }
  /// Can it detect through a camera mounted other than nominally (setMount)?
  virtual bool supportsMount() const { return false; }
  /// The camera's real mounting in the body (rotates camera vectors into body),
  /// which the detections are made with; pilots and estimator assume the
  /// nominal identity (domain randomisation). Ignored unless supportsMount().
  virtual void setMount(const Quat&) {}

 protected:
  perception::ExposureParams exposure_;
  Vec3 target_velocity_ = Vec3::Zero();
  std::vector<Vec3> decoy_velocities_;
  Vec3 decoyVelocity(int i) const {
    return i >= 0 && i < static_cast<int>(decoy_velocities_.size()) ? decoy_velocities_[static_cast<std::size_t>(i)]
                                                                     : Vec3::Zero();
  }
};

/// A scratch mjData of a World's render model that mirrors the World's pose
/// (qpos, mocap) with up-to-date kinematics. The physics data has no visual
/// geoms to draw, and after mj_step its xpos/cam_xpos are one step older than
/// its qpos; rendering this copy keeps the picture and carrierState() in step.
class KinematicsMirror {
 public:
  KinematicsMirror() = default;
  ~KinematicsMirror();
  KinematicsMirror(const KinematicsMirror&) = delete;
  KinematicsMirror& operator=(const KinematicsMirror&) = delete;
  /// Copies the pose of `world` into data of world.renderModel() and runs
  /// kinematics (mj_kinematics, mj_comPos, mj_camlight).
  const mjData* update(const sim::World& world);
  /// The pose copy of update() without the kinematics (the caller changes the
  /// pose, then calls forward()).
  mjData* copyPose(const sim::World& world);
  /// The scratch data for `m` (made or remade when the model changes).
  mjData* data(const mjModel* m);
  /// Runs kinematics on the scratch data after the caller changed its pose.
  void forward();

 private:
  const mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
};

struct AnalyticWorldDetectorParams {
  perception::ValidityParams validity;
  perception::TargetGeometry target;
  /// Also invalid when the terrain (geom group 0) cuts the line of sight (mj_ray).
  bool terrain_occlusion = true;
};

class AnalyticWorldDetector : public Detector {
 public:
  AnalyticWorldDetector(const CameraIntrinsics& nominal, const AnalyticWorldDetectorParams& params);
  Detection detect(const sim::World& world, double t_s) override;
  std::string kind() const override { return "analytic"; }
  bool supportsMount() const override { return true; }
  /// Decoys are detected like the target; their range is estimated from their
  /// apparent size as if they were the target (d × D_target / D_decoy).
  void detectCandidates(const sim::World& world, double t_s, std::vector<Detection>& out) override;
  void setMount(const Quat& q_body_cam) override { mount_ = q_body_cam; }

 private:
  /// The carrier's pose turned to the camera's real mounting.
  CarrierState cameraPose(const sim::World& world) const;
  /// Exposure blur: a pixel counts when lit this fraction of the exposure, the
  /// rendered detector's default red threshold on a black background.
  static double litFraction() { return perception::ColourThreshold{}.min_r / 255.0; }
  perception::AnalyticDetector analytic_;
  bool terrain_occlusion_;
  Quat mount_ = Quat::Identity();
};

struct RenderedDetectorParams {
  CameraIntrinsics nominal;          ///< the camera the detections are reported in
  int width_px = 0;                  ///< detection resolution; 0 → nominal
  int height_px = 0;
  perception::ValidityParams validity;
  perception::ColourThreshold colour;
  /// Render only the target group (and the terrain when it may cut the line of
  /// sight); false renders the full scene with sky as the camera video shows it.
  bool hide_non_target = true;
  /// Terrain is drawn when the segment camera → target comes closer to it than this.
  double occlusion_margin_m = 0.5;
  /// Render only the window of the image the target's geoms can reach (their
  /// bounding spheres projected through the camera, plus a margin; pixels bit
  /// for bit those of the full frame), and nothing at all when they cannot reach
  /// the image. Full frame when the terrain is drawn, when a geom reaches the
  /// camera plane, or (a safety net) when the blob touches an inner window edge.
  bool roi = true;
  /// Calibrate the target shape (polar moment, centroid height) from renders of
  /// the bound model; otherwise `shape` is used as given.
  bool calibrate = true;
  /// A blob that touches the frame's border is cut by it: its centroid and
  /// above all its size-based range are wrong (seen up to 3.5x too far).
  /// true: such a frame is no detection; false (the thesis's rule): measured
  /// like any other. Config `detector.border_blobs` (docs/PERCEPTION.md).
  bool drop_border_blobs = false;
  perception::TargetShape shape;
};

/// Diagnostics of the last rendered frame.
struct RenderedFrameInfo {
  bool rendered_terrain = false;
  bool used_roi = false;        ///< the detection came from a window render
  bool skipped_render = false;  ///< no target geom could reach the image: nothing rendered
  bool roi_fallback = false;    ///< a window was rendered but the blob touched its inner edge
  Roi window;                   ///< the window rendered (when used_roi)
  int blob_pixels = 0;
  double area_nominal_px = 0.0;
  double d_size_m = 0.0;
};

class RenderedDetector : public Detector {
 public:
  /// `renderer` must outlive the detector; it is re-bound to each world's model.
  RenderedDetector(Renderer& renderer, const RenderedDetectorParams& params);
  Detection detect(const sim::World& world, double t_s) override;
  std::string kind() const override { return "rendered"; }
  /// Every blob of target colour in the frame (decoys), each measured as if it
  /// were the target; the target's own (found with the simulator's truth) first.
  void detectCandidates(const sim::World& world, double t_s, std::vector<Detection>& out) override;
  /// A camera mounted tilted in the body (domain randomisation): every frame's
  /// up camera is turned by it about the camera's centre (cam_xmat = R_wb M
  /// R_wbᵀ cam_xmat), as the analytic detector turns its carrier pose.
  bool supportsMount() const override { return true; }
  void setMount(const Quat& q_body_cam) override { mount_ = q_body_cam; }

  const CameraModel& nominalCamera() const { return nominal_; }
  const CameraModel& detectionCamera() const { return detect_; }
  const perception::TargetShape& shape() const { return shape_; }
  const perception::Blob& lastBlob() const { return blob_; }
  const RenderedFrameInfo& lastFrame() const { return info_; }
  /// The last frame as rendered (bottom-up RGB; a window only when ROI was used).
  const Image& lastImage() const { return image_; }

  /// (Re)calibrates shape() from renders of `world`'s render model (done automatically
  /// on the first frame of each new model when params.calibrate is set).
  void calibrate(const sim::World& world);

 private:
  void bindModel(const sim::World& world);
  bool terrainMayOcclude(const sim::World& world, const Vec3& p_cam_world, const Vec3& p_target) const;
  enum class Window { kNone, kWindow, kFull };
  /// The window of the detection image that the drawn geoms of `opt` can reach:
  /// kNone (none can reach the image), kWindow (*roi), kFull (unbounded: e.g. a
  /// plane, or a geom at the camera plane).
  Window windowOf(const mjData* d, int cam_id, const RenderOptions& opt, Roi* roi) const;
  /// Binds, mirrors the world (camera mount applied), renders the frame and
  /// finds the blob (renderFrame); *R is the camera rotation at the frame time.
  bool takeFrame(const sim::World& world, Mat3* R);
  /// The frame of detect() and detectCandidates(): renderAndFind(), or with
  /// exposure blur the average of the exposure's sub-frames (renderExposure).
  bool renderFrame(const sim::World& world, const mjData* d, int cam_id, const RenderOptions& opt);
  /// Exposure blur: K sub-frames of the scene extrapolated back from t (the
  /// carrier by its velocity and body rate, target and decoys by theirs), drawn
  /// in the union of their windows, averaged pixel by pixel into image_, and
  /// the blob found in the average.
  bool renderExposure(const sim::World& world, int cam_id, const RenderOptions& opt);
  /// The mirror's up camera turned by the mount (after every mirror update).
  void applyMount(const sim::World& world, mjData* d) const;
  /// Poses the mirror's data as the scene `tau_s` before the world's state.
  void poseBack(const sim::World& world, double tau_s);
  /// Renders (a window or the full frame) and finds the blob: false when none.
  bool renderAndFind(const mjData* d, int cam_id, const RenderOptions& opt);
  /// One render of `roi` (or the full frame) and the blob search; `cut` is set
  /// when a window's blob touches an inner window edge.
  bool findInRender(const mjData* d, int cam_id, const RenderOptions& opt, const Roi* roi, bool* cut);
  perception::PlaneMoments measure(const mjData* d, int cam_id, const RenderOptions& opt, Mat3* R_world_cam);
  RenderOptions frameOptions(const sim::World& world, const Vec3& cam_world);
  /// The detection a blob gives (validity rules of the SPEC); `record` fills lastFrame()'s blob fields.
  Detection fromBlob(const perception::Blob& blob, const Mat3& R_world_cam, double t_s, bool record);

  Renderer& renderer_;
  RenderedDetectorParams p_;
  CameraModel nominal_;
  CameraModel detect_;
  perception::TargetShape shape_;
  perception::BlobDetector blobs_;
  perception::Blob blob_;
  std::vector<perception::Blob> all_blobs_;
  std::vector<std::uint32_t> exposure_sum_;  ///< sub-frame pixel sums (exposure blur)
  Quat mount_ = Quat::Identity();
  KinematicsMirror mirror_;
  Image image_;
  RenderedFrameInfo info_;
  const mjModel* bound_ = nullptr;
};

/// R_world_cam of MuJoCo camera `cam_id` in the thesis camera frame (x = image
/// right, y = image down, z = optical axis) from mjData's cam_xmat.
Mat3 cameraRotation(const mjData* d, int cam_id);

}  // namespace rmpcatch::render
