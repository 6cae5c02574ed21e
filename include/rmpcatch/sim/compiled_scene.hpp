#pragma once
// The compiled MuJoCo models of one scene, and a cache of them.
//
// A scene compiles into two models from the same MJCF:
//   - the physics model, which mj_step runs on: the full scene without the
//     geoms that never touch anything (the carrier's 46 visual geoms and the
//     target's 7). Such geoms still cost every step (kinematics, broad phase):
//     ~6.7 µs vs ~2.5 µs per step (NOTES "Step cost").
//     Its possible contacts (carrier geom vs ground / terrain) are listed as
//     contact pairs when that provably changes nothing (compiled_scene.cpp),
//     which skips MuJoCo's broad phase, most of what a step still cost then
//     (with net physics every pair but the target's with the carrier is listed
//     and dynamic collision runs unless the World's far mode is on);
//   - the render model: the full MJCF, for pictures. Bodies, joints, mocap
//     bodies, cameras and lights are the same, in the same order, so a pose
//     (qpos, mocap) copied from physics data renders as it is.
// Once built a CompiledScene is never written to: many Worlds (and threads) may
// share it, each with its own mjData.
#include <mujoco/mujoco.h>

#include <array>
#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "rmpcatch/common/vehicle.hpp"
#include "rmpcatch/sim/terrain.hpp"
#include "rmpcatch/sim/world.hpp"

namespace rmpcatch::sim {

/// Indices into the models that a World needs (equal in both models).
struct SceneIds {
  int carrier_body = -1;
  int target_body = -1;
  int target_mocap = -1;
  std::vector<int> decoy_mocap;  ///< mocap ids of decoy0, decoy1, ...
  int up_camera = -1;
  int carrier_qpos_adr = 0;
  int carrier_qvel_adr = 0;
  std::array<int, kNumRotors> rotor_actuators{};
  // Net physics only (-1 otherwise): the target's free body and the pocket.
  int target_phys_body = -1;
  int target_phys_qpos_adr = 0;
  int target_phys_qvel_adr = 0;
  int net_pocket_body = -1;
  int pad_geom = -1;  ///< the landing pad's geom "pad" (WorldParams::pad), -1 without one
};

/// Two moving bodies whose geoms may touch (net physics: the target's body and
/// the carrier, the target's body and the pocket): no geom of one comes within
/// reach_m of the other's origin... precisely, while their origins (xpos) are
/// more than reach_m apart, no pair of their geoms can touch.
struct MovingPair {
  int body1 = -1;
  int body2 = -1;
  double reach_m = 0.0;  ///< the two bodies' extents (|geom pos| + rbound + margin, max over geoms) summed
};

class CompiledScene {
 public:
  /// Compiles the scene `params` describes (scene or model_file, terrain,
  /// timestep, camera fovy, off-screen size). Throws ModelError.
  explicit CompiledScene(const WorldParams& params);
  ~CompiledScene();
  CompiledScene(const CompiledScene&) = delete;
  CompiledScene& operator=(const CompiledScene&) = delete;

  const mjModel* physicsModel() const { return physics_; }
  const mjModel* renderModel() const { return render_; }
  /// False when one model serves both (params.separate_render_model off, or a
  /// user scene whose visual geoms could not be left out; see whyNotSplit()).
  bool split() const { return physics_ != render_; }
  const std::string& whyNotSplit() const { return why_not_split_; }
  /// Number of geoms the physics model leaves out.
  int strippedGeoms() const { return render_->ngeom - physics_->ngeom; }
  /// Contact pairs the physics model lists instead of running the broad phase (0: dynamic collision).
  int listedContactPairs() const { return physics_->opt.collision == mjCOL_PAIR ? physics_->npair : 0; }
  /// Net physics (any model with two moving bodies that may touch): the
  /// physics model runs dynamic collision (mjCOL_DYNAMIC) but lists every
  /// other pair (`npair`, checked as for listedContactPairs); these are the
  /// moving pairs the list leaves out. While each is farther apart than its
  /// reach, mjCOL_PAIR gives the same contacts in the same order (World's far
  /// mode). Empty otherwise.
  const std::vector<MovingPair>& movingPairs() const { return moving_pairs_; }

  const std::string& key() const { return key_; }
  const Terrain& terrain() const { return terrain_; }
  const SceneIds& ids() const { return ids_; }
  /// Mass, inertia and rotor layout as the model has them.
  const VehicleParams& vehicle() const { return vehicle_; }
  /// The carrier's net ring, from the render model's "net_rim*" capsules.
  const NetRing& net() const { return net_; }

 private:
  void compile(const WorldParams& params);
  void configure(mjModel* m, const WorldParams& params) const;
  void findIds(const std::string& what);
  void extractVehicle();
  void extractNet();
  void findMovingPairs();

  std::string key_;
  Terrain terrain_;
  mjModel* physics_ = nullptr;
  mjModel* render_ = nullptr;
  std::string why_not_split_;
  SceneIds ids_;
  VehicleParams vehicle_;
  NetRing net_;
  std::vector<MovingPair> moving_pairs_;
};

/// Everything in `params` that changes the compiled models (not the motor lag).
std::string sceneKey(const WorldParams& params);

/// MJCF compilations (mj_loadXML calls) this process has made so far. An
/// embedded scene whose MJCF text equals one compiled before in this process
/// (one of the last 4 texts; scenes whose keys differ only in the timestep,
/// camera fovy, off-screen size or height-field data share a text) starts from
/// copies of those models (mj_copyModel) and compiles nothing. Forked workers
/// inherit the texts their parent compiled. A text compiled by no earlier scene
/// of this process is loaded from the compiled-model file cache
/// (model_file_cache.hpp) if an earlier process stored it, else compiled and
/// stored there.
std::size_t mjcfCompilations();
/// Drops the compiled texts this process keeps (the next scene of each text
/// loads it from the file cache or compiles it again); returns how many there
/// were. For tests and memory.
std::size_t forgetCompiledMjcf();

/// Compiled scenes by sceneKey(), so that a campaign worker compiles each scene
/// once and reuses it across flights. Thread-safe. Keeps the `capacity` scenes
/// used last; a scene dropped from the cache lives on while a World holds it.
/// Model files are read when first compiled: edit one and make a new cache.
class SceneCache {
 public:
  explicit SceneCache(std::size_t capacity = 8);
  std::shared_ptr<const CompiledScene> get(const WorldParams& params);
  std::size_t size() const;
  std::size_t compilations() const;  ///< scenes compiled so far (misses)
  /// Takes in the scenes `other` holds (shared, not compiled again: not counted
  /// in compilations()), as if used in their order there, then this cache's
  /// own; the capacity still holds.
  void adopt(const SceneCache& other);

 private:
  mutable std::mutex mutex_;
  std::size_t capacity_;
  std::size_t compilations_ = 0;
  std::list<std::pair<std::string, std::shared_ptr<const CompiledScene>>> scenes_;  ///< most recent first
};

}  // namespace rmpcatch::sim
