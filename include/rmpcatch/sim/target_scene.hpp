#pragma once
// The truth every sensor of a flight measures, on the target's side: the
// target on its path (target_path.hpp), pushed off it by the wind
// (TargetDrift), and the decoys, each on a path of its kind (decoys.kinds).
// It draws from two seed streams of the flight (target path, decoys) and knows
// nothing of sensors, pilots or the flight's loop; place() writes its bodies'
// poses into a world. Each step it is told what it may react to (SceneInput:
// the wind of the step, the carrier's true state): an evader (target.path:
// evader, evader.hpp) reacts to the carrier, every other target flies its
// path whatever the carrier does. The feasibility bound flies the same scene
// without a world, for targets that do not react (reactive() false).
#include <cstdint>
#include <memory>
#include <vector>

#include "rmpcatch/common/types.hpp"
#include "rmpcatch/sim/evader.hpp"
#include "rmpcatch/sim/target_path.hpp"
#include "rmpcatch/sim/wind.hpp"
#include "rmpcatch/sim/world.hpp"

namespace rmpcatch::sim {

/// One kind of decoy (decoys.kinds): how it looks and how it moves. Its path
/// is the target's path settings with this kind, speed and turn rate, and no
/// acceleration bound (decoys keep their kinematic paths).
struct DecoyKindParams {
  DecoyLook look = DecoyLook::kBird;
  PathKind path = PathKind::kStationary;  ///< stationary | linear | random | zigzag | turn
  double speed_mps = 0.0;
  /// Random walk: the heading's change per walk step, U[-this, this], rad;
  /// negative = the target's (target.random_dphi_deg).
  double random_dphi_rad = -1.0;
};

/// The kinds of decoys a flight can have, for code that fills parameters
/// without the configuration (config/sim.yaml decoys.kinds holds the same):
/// a bird (random walk at 5 m/s turning up to 4° a step), a second drone
/// (linear, 2 m/s) and a balloon (still).
std::vector<DecoyKindParams> defaultDecoyKinds();

struct TargetSceneParams {
  TargetPathParams path;
  /// path.kind == kEvader: the evader's settings; it cruises at path.speed_mps
  /// (= evader.cruise_speed_mps, set by the loader) along the path's drawn heading.
  EvaderParams evader;
  bool wind = false;  ///< the target drifts in the wind (the flight's wind is on)
  TargetWindResponse wind_response;
  int decoy_count = 0;
  double decoy_distance_min_m = 2.0;  ///< decoy starts: U[min, max] from the target's start, random direction
  double decoy_distance_max_m = 8.0;
  std::vector<DecoyKindParams> decoy_kinds = defaultDecoyKinds();
  /// Decoy i's kind: the kinds in turn (decoy_kinds[i mod size]).
  const DecoyKindParams& decoyKind(int i) const;
  /// The look of each decoy, for WorldParams::decoys.
  std::vector<DecoyLook> decoyLooks() const;
};

/// What the scene may react to in one step.
struct SceneInput {
  const Vec3* wind_world = nullptr;       ///< the wind of the step just flown, m/s; null in still air
  const CarrierState* carrier = nullptr;  ///< the carrier's true state at the step's start
};

class TargetScene {
 public:
  /// `terrain_height`: the ground below (x, y), for the paths' floor.
  TargetScene(TargetSceneParams params, TargetPath::HeightFn terrain_height);

  /// Starts again: the target at `target_start`, its path and the decoys'
  /// starts and paths drawn from the flight's seed.
  void reset(const Vec3& target_start, std::uint64_t flight_seed);
  /// One physics step of dt_s: every path, and the target's drift in the wind.
  void step(double dt_s, const SceneInput& in);
  /// Writes the target's pose and the decoys' positions into `world`.
  void place(World& world) const;

  const TargetSceneParams& params() const { return params_; }
  const TargetPath& targetPath() const { return *target_; }
  /// The target's true position and velocity: its path's, plus the drift's in the wind.
  Vec3 targetPosition() const;
  Vec3 targetVelocity() const;
  /// The target reacts to the carrier (an evader): its future is not known
  /// before the flight, and step() needs SceneInput::carrier.
  bool reactive() const { return evader_ != nullptr; }
  /// The evader, when reactive().
  const Evader* evader() const { return evader_.get(); }
  /// The same, to command it (an evader agent: Evader::setCommand), null otherwise.
  Evader* mutableEvader() { return evader_.get(); }
  /// Time since reset, s: the evader's clock (what its next step is told).
  double time_s() const { return t_s_; }
  /// A recorded target's recording has ended.
  bool ended() const { return target_->ended(); }
  int decoyCount() const { return static_cast<int>(decoys_.size()); }
  const TargetPath& decoy(int i) const { return *decoys_[static_cast<std::size_t>(i)]; }
  /// Every decoy's velocity, in decoy order (exposure blur).
  void decoyVelocities(std::vector<Vec3>& out) const;

 private:
  void resetDecoys(const Vec3& target_start, std::uint64_t flight_seed);
  TargetSceneParams params_;
  TargetPath::HeightFn height_;
  std::unique_ptr<TargetPath> target_;  // an evader's: its start and heading only
  std::unique_ptr<Evader> evader_;      // path.kind == kEvader
  double t_s_ = 0.0;                    // time since reset, s (the evader's clock)
  std::unique_ptr<TargetDrift> drift_;  // null in still air
  std::vector<std::unique_ptr<TargetPath>> decoys_;
};

}  // namespace rmpcatch::sim
