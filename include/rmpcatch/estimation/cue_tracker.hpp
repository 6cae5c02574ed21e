#pragma once
// The track manager of a ground cue sensor (docs/FLIGHT.md "The cue sensor"):
// scans of range / azimuth / elevation reports from a known site come in (the
// intruder, false targets such as birds, clutter), tracks go out, and one of
// them is designated to the pilot. Per scan: every track is predicted to the
// scan time (constant velocity, white acceleration), reports are gated on the
// chi-square quantile of gate_probability (3 dof) and assigned by least total
// squared Mahalanobis distance (Hungarian method; each track and report once);
// unassigned reports start tentative tracks; a tentative track is confirmed
// after confirm_hits reports within its first confirm_window scans, else
// deleted; a confirmed track is deleted after delete_after_misses scans in a
// row without a report, or when its position std exceeds delete_position_std_m.
//
// Designation (one rule, documented in docs/FLIGHT.md): with a hand-over point
// (p0 at t0: where the alarm that raised the cue put the intruder), the track
// whose estimate flown back to t0 at its velocity lies nearest p0, within
// handover_radius_m + handover_speed_mps (t_birth - t0) of it, designated once
// it is confirmed and no other track is nearly as near (its distance at most
// handover_ambiguity_ratio x the next one's); without one, the confirmed
// track born first (ties: lowest id). The designated track is kept while it
// lives; when it is deleted, its last estimate becomes the
// hand-over point and the rule runs again. No MuJoCo, no flight.
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <vector>

#include "rmpcatch/common/types.hpp"

namespace rmpcatch::estimation {

using Mat6 = Eigen::Matrix<double, 6, 6>;

/// One report: the point in polar coordinates from the site, world frame
/// (azimuth from +x towards +y, elevation above the horizontal), and the
/// standard deviations the sensor states for it.
struct CueReport {
  double range_m = 0.0;
  double azimuth_rad = 0.0;
  double elevation_rad = 0.0;
  double range_std_m = 1.0;
  double azimuth_std_rad = 0.01;
  double elevation_std_rad = 0.01;
  /// Simulator-only label of what caused the report (0 the target, k > 0
  /// false target k, -1 clutter). The tracker never decides anything on it;
  /// it only carries it to the track for the metrics.
  int truth_id = -1;
};

/// The reports of one scan, all measured at t_s (delivered later: latency).
struct CueScan {
  double t_s = 0.0;
  std::vector<CueReport> reports;
};

/// The report's point in the world and its (linearised) covariance.
Vec3 cuePoint(const Vec3& site, const CueReport& r);
Mat3 cueCovariance(const CueReport& r);

struct CueTrackerParams {
  Vec3 site = Vec3::Zero();
  double gate_probability = 0.999;  ///< (0, 1), 3 dof
  int confirm_hits = 3;             ///< M of the M-of-N confirmation, >= 1
  int confirm_window = 5;           ///< N (scans from birth), >= confirm_hits, <= 32
  int delete_after_misses = 4;      ///< consecutive scans without a report, >= 1
  double delete_position_std_m = 50.0;  ///< largest position std above this: deleted
  double accel_std_mps2 = 3.0;      ///< white-acceleration intensity √q, m/s²
  double initial_speed_std_mps = 10.0;  ///< velocity σ per axis at birth
  bool handover = false;            ///< a hand-over point is given (else: the first confirmed track)
  Vec3 handover_p = Vec3::Zero();
  double handover_t_s = 0.0;
  double handover_radius_m = 20.0;
  double handover_speed_mps = 15.0;  ///< how fast the intruder may have moved away from it
  double handover_ambiguity_ratio = 0.5;  ///< [0, 1]: designate only when clearly nearer than the next
};

/// ParamError-free check: std::invalid_argument naming the field and its range.
void validate(const CueTrackerParams& p);

struct CueTrack {
  int id = 0;
  double t_s = 0.0;      ///< time of its last report
  double born_s = 0.0;
  Vec3 born_p = Vec3::Zero();
  Vec3 p = Vec3::Zero(), v = Vec3::Zero();
  Mat6 P = Mat6::Identity();
  bool confirmed = false;
  int scans = 0;          ///< scans since birth (the birth scan counts)
  int hits = 0;           ///< reports associated (the birth report counts)
  int misses = 0;         ///< consecutive scans without one
  int truth_id = -1;      ///< label of its last report (metrics only)
  /// The prediction to t ≥ t_s.
  Vec3 position(double t) const { return p + (t - t_s) * v; }
};

class CueTracker {
 public:
  explicit CueTracker(const CueTrackerParams& params);
  /// One scan, in time order.
  void onScan(const CueScan& scan);
  /// The designated track, null when none.
  const CueTrack* designated() const;
  /// Did the designated track get a report in the last scan?
  bool designatedUpdated() const { return designated_updated_; }
  /// (p, v) and their 6x6 covariance of `track` predicted to t ≥ its t_s.
  void predict(const CueTrack& track, double t, Vec3& p, Vec3& v, Mat6& P) const;
  const std::vector<CueTrack>& tracks() const { return tracks_; }

  long tracksBorn() const { return born_; }
  long tracksConfirmed() const { return confirmed_; }
  long designations() const { return designations_; }  ///< times a (new) track was designated
  long scans() const { return scans_; }
  long reports() const { return reports_; }

 private:
  static void update(CueTrack& tr, const Vec3& p, const Vec3& v, const Mat6& P, const Vec3& z, const Mat3& R, double t);
  bool dropAfterScan(CueTrack& tr, double t);
  CueTrack birth(const Vec3& z, const Mat3& R, int truth_id, double t);
  void designate(double t);
  void assign(std::size_t nt, std::size_t nr, const std::vector<std::tuple<double, std::size_t, std::size_t>>& pairs,
              std::vector<int>& report_of, std::vector<bool>& used) const;
  CueTrackerParams params_;
  double gate_ = 0.0;
  std::vector<CueTrack> tracks_;
  int next_id_ = 1;
  int designated_id_ = 0;  // 0: none
  bool designated_updated_ = false;
  long born_ = 0, confirmed_ = 0, designations_ = 0, scans_ = 0, reports_ = 0;
};

}  // namespace rmpcatch::estimation
