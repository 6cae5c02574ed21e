#pragma once
// Whether the carrier can carry what it caught (docs/FLIGHT.md "Release"):
// the mass it flies, estimated from its rotors' vertical thrust against the
// vertical momentum it gained over a sliding window, compared with the mass
// its collective limit lifts; and the distress rule, a carrier that sinks or
// tips with its controller saturated (a load it cannot balance). Maths only
// (no MuJoCo): the flight hands them one sample a physics step.
#include <cstddef>
#include <vector>

namespace rmpcatch::flight {

/// net.release* keys (docs/CONFIG.md "net").
struct LoadReleaseParams {
  bool enabled = true;       ///< net.release
  double window_s = 1.0;     ///< net.release_window_s, [0.1, 10]
  double mass_ratio = 0.9;   ///< net.release_mass_ratio, [0.5, 2]: release above this x the liftable mass
  bool distress = true;      ///< net.release_distress: the distress rule (CarryDistress)
  double sink_mps = 4.0;     ///< net.release_sink_mps, [0.5, 20]: sinking faster than this
  double tilt_deg = 60.0;    ///< net.release_tilt_deg, [10, 180]: or tilted beyond this
  double distress_s = 0.5;   ///< net.release_distress_s, [0, 10]: ... with the controller saturated, this long
};

/// Why the net let its load go (EngagementRecord::release_rule).
enum class ReleaseRule { kNone, kMass, kDistress };
const char* releaseRuleName(ReleaseRule r);

/// The distress rule: the time the carrier has spent sinking faster than
/// sink_mps or tilted beyond tilt_deg while its controller was saturated
/// (the tilt or collective limit, or the mixer short of the demanded torque),
/// counted since it was last neither sinking nor tilted so; distressed once
/// that reaches distress_s. A load the rotors cannot balance (wedged off the
/// pocket's axis) does this without raising the carried-mass estimate.
class CarryDistress {
 public:
  CarryDistress() = default;
  explicit CarryDistress(const LoadReleaseParams& params) : params_(params) {}
  void reset() { time_s_ = 0.0; }
  /// One physics step of dt_s: the measured vertical velocity, the measured
  /// tilt (rad) and whether the controller's last output was saturated.
  void add(double dt_s, double v_z_mps, double tilt_rad, bool saturated);
  bool distressed() const { return params_.distress && time_s_ >= params_.distress_s - 1e-12; }
  double timeS() const { return time_s_; }

 private:
  LoadReleaseParams params_;
  double time_s_ = 0.0;
};

/// m̂ = Σ F_z dt / (g W + v_z(t) − v_z(t − W)) over the last W = n dt: the
/// vertical impulse of the forces the flight knows (rotors, drag model)
/// against the weight's plus the momentum gained. Infinite while the
/// denominator is below 0.1 g W (a fall at more than 0.9 g).
class CarriedMassEstimate {
 public:
  CarriedMassEstimate() = default;
  /// `n` samples of `dt_s` make the window (n >= 1).
  CarriedMassEstimate(std::size_t n, double dt_s, double gravity_mps2);
  void reset();
  /// One sample: the known force along world z over the step, N, and the vertical velocity after it, m/s.
  void add(double force_z_n, double v_z_mps);
  /// A whole window of samples since reset().
  bool full() const { return count_ > n_; }
  /// The estimate, kg (NaN until full()).
  double massKg() const;

 private:
  std::size_t n_ = 1;
  double dt_ = 0.0, g_ = 9.81;
  std::vector<double> thrust_, vz_;  // ring of n_ + 1 samples
  std::size_t next_ = 0, count_ = 0;
  double thrust_sum_ = 0.0;  // the thrust of the newest n_ samples
};

}  // namespace rmpcatch::flight
