#pragma once
// The MuJoCo world of one flight: scene + hexacopter + kinematic target. It
// steps physics, applies the motor lag, and answers physical questions (state,
// ground clearance, terrain contact, instability). It knows nothing of
// planners, detections or experiment bookkeeping. Its models come from a
// CompiledScene (compiled_scene.hpp): physics without visual geoms, and the
// full model for pictures; the World owns only its mjData.
#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "rmpcatch/common/range.hpp"
#include "rmpcatch/common/types.hpp"
#include "rmpcatch/common/vehicle.hpp"
#include "rmpcatch/sim/aerodynamics.hpp"
#include "rmpcatch/sim/terrain.hpp"

namespace rmpcatch::sim {

/// The model could not be built (bad MJCF, missing element). One line.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// MuJoCo raised a fatal error inside a World call ("MuJoCo error: Stack
/// overflow"). The world's data has been reset and the world is failed().
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

constexpr int kNumRotors = 6;
using RotorArray = std::array<double, kNumRotors>;

/// A rotor that loses thrust (issue 10 item 6; docs/DYNAMICS.md "Rotor
/// failure"): from at_s on, rotor `rotor` delivers at most efficiency x its
/// nominal maximum thrust (0 = the rotor is lost).
struct RotorFailure {
  int rotor = 0;            ///< 0..kNumRotors-1, the model's thrust<k> actuator
  double at_s = 0.0;        ///< s, >= 0
  double efficiency = 0.0;  ///< [0, 1)
};

/// The allowed values of a RotorFailure, stated once: the YAML loader reads the
/// keys against them and the flight checks failures set from code.
namespace limits {
inline const Range kRotorIndex = Range::closed(0.0, kNumRotors - 1.0);
inline const Range kRotorFailureAt = Range::closed(0.0, 3600.0);  ///< at_s
inline const Range kRotorEfficiency = Range::halfOpen(0.0, 1.0);
}  // namespace limits

struct MotorParams {
  double tau_up_s = 0.0125;    ///< first-order lag when thrust rises
  double tau_down_s = 0.025;   ///< ... and when it falls
};

/// How a decoy looks (its size and colour in the model): a bird (0.25 m), a
/// second drone (0.4 m) or a balloon (0.5 m). How it moves is the target
/// scene's (target_scene.hpp, decoys.kinds).
enum class DecoyLook { kBird, kDrone, kBalloon };
/// "bird", "drone", "balloon" (the model's materials decoy_<name>), in DecoyLook's order.
const std::vector<std::string>& decoyLookNames();
const char* decoyLookName(DecoyLook look);
DecoyLook parseDecoyLook(const std::string& name);  ///< std::invalid_argument for another name
double decoySize(DecoyLook look);  ///< across, m

/// What the target does once it has met the net (net physics): keeps flying its
/// path, cuts its motors (falls into the pocket), or fights: holds its altitude
/// and puts the rest of its thrust into pulling away horizontally.
enum class TargetBehaviour { kFly, kCut, kFight };
/// "fly", "cut", "fight", in TargetBehaviour's order.
const std::vector<std::string>& targetBehaviourNames();
const char* targetBehaviourName(TargetBehaviour b);
TargetBehaviour parseTargetBehaviour(const std::string& name);  ///< std::invalid_argument for another name

/// Net physics (issue 24 item 3; docs/DYNAMICS.md "Net physics"): off by
/// default. On: the target is a free MuJoCo body "target_body" of mass
/// target_mass_kg driven along its path by a bounded force (a PD on the path,
/// |F| <= target_thrust_max_n), whose pose the mocap body "target" (the one the
/// cameras see) copies after every step; the carrier's net is a rigid ring of
/// colliding capsules (net_rim*) at ring_height_m and a pocket body
/// ("net_pocket": a floor and eight sloped wall panels) hung from the carrier by
/// a spring-damper slide (z) and two spring-damper hinges (x, y).
struct NetPhysicsParams {
  bool enabled = false;
  double target_mass_kg = 1.0;
  double target_thrust_max_n = 25.0;  ///< must exceed the target's weight
  double target_kp_per_s2 = 25.0;     ///< the target's position gain on its path (omega 5 rad/s)
  double target_kd_per_s = 10.0;      ///< ... and velocity gain (damping ratio 1)
  double ring_radius_m = 0.32;
  double ring_height_m = 0.40;        ///< the ring's plane above the carrier's origin
  double pocket_floor_m = 0.16;       ///< the pocket floor's top above the carrier's origin
  double pocket_mass_kg = 0.1;
  double pocket_stiffness_n_per_m = 400.0;   ///< slide spring (z)
  double pocket_damping_n_s_per_m = 30.0;    ///< slide damper
  double pocket_tilt_stiffness_n_m_per_rad = 20.0;  ///< hinge springs (x, y)
  double pocket_tilt_damping_n_m_s_per_rad = 1.0;
  /// Sliding friction of the net's and the target's geoms. The physics model
  /// runs MuJoCo's dynamic collision when the target is near the carrier (two
  /// moving bodies touch) and its listed pairs when it is far
  /// (WorldParams::net_far_mode).
  double friction = 0.8;
};

/// A landing pad (issue 24 item 2; docs/CONFIG.md "pad"): a static disc of
/// radius_m and height_m standing on `position` (the centre of its base, world
/// frame), drawn orange, which the carrier's collision geoms touch (it is not
/// terrain: touching it is no crash). Off: absent, and the scene as before.
struct PadParams {
  bool enabled = false;
  Vec3 position = Vec3::Zero();
  double radius_m = 0.75;
  double height_m = 0.1;
  /// The world height of the pad's top.
  double topZ() const { return position.z() + height_m; }
};

struct WorldParams {
  std::string scene = "flat";            ///< "flat" or "mountain" (models/scene_<name>.xml)
  std::string model_file;                ///< optional: a user MJCF file instead of the embedded scene
  double timestep_s = 0.002;             ///< physics step (500 Hz)
  MotorParams motor;
  TerrainParams terrain;                 ///< used when the scene has an hfield named "terrain"
  double camera_fovy_deg = 67.9351;      ///< vertical field of view of "up_camera"
  int offscreen_width_px = 640;          ///< minimum off-screen buffer the renderers need
  int offscreen_height_px = 480;
  /// false: the full MJCF for physics too (one model, as before the split),
  /// to compare against; mj_step then costs ~3x as much (docs/PERFORMANCE.md).
  bool separate_render_model = true;
  /// The target gets a collision geom ("target_collision", a 0.15 m-radius disc
  /// 0.05 m thick, touching carrier geoms only) so that contacts can decide a
  /// `collision` (the net catch rule). Off: the target touches nothing (SPEC).
  bool target_collision = false;
  /// Decoys (issue 10): one mocap body "decoy<i>" per entry, of the size and
  /// colour of its look (decoySize), close to the target's magenta, touching nothing.
  std::vector<DecoyLook> decoys;
  /// The target as a body with mass and the net as a structure of contacts.
  NetPhysicsParams net_physics;
  /// Drag on the carrier (aerodynamics.hpp); airspeed is relative to setWind().
  AeroParams aero;
  /// The landing pad (embedded scenes only; body and geom "pad").
  PadParams pad;
  /// Time every mj_step with the steady clock (physicsWallTimeS()); for
  /// benchmarks: ~40 ns a step, off by default.
  bool time_physics = false;
  /// Net physics' far mode (docs/PERFORMANCE.md "Net physics step"): while the
  /// target's body is far from the carrier and its pocket (CompiledScene::
  /// movingPairs, with a 1 m margin), a step collides only the listed pairs
  /// (mjCOL_PAIR, no broad phase): the same contacts in the same order, so the
  /// same flight bit for bit. false: dynamic collision every step, to compare
  /// against. Not a config key (it changes no result).
  bool net_far_mode = true;
};


/// The net on top of the carrier, from the model's "net_rim*" geoms: a ring of
/// `radius_m` at `height_m` above the carrier's origin (body z).
struct NetRing {
  bool present = false;
  double radius_m = 0.0;
  double height_m = 0.0;
};

/// How this airframe differs from the model (domain randomisation): physics
/// flies the varied values, the controller keeps the model's nominal ones.
struct PhysicalVariation {
  double mass_scale = 1.0;
  Vec3 inertia_scale = Vec3::Ones();                  ///< principal inertias, body axes
  std::array<double, 6> thrust_scale{{1, 1, 1, 1, 1, 1}};  ///< thrust per rotor for the same command (k_T varied)
  double motor_tau_scale = 1.0;                       ///< both motor time constants
  bool identity() const {
    for (double t : thrust_scale) {
      if (t != 1.0) return false;
    }
    return mass_scale == 1.0 && inertia_scale == Vec3::Ones() && motor_tau_scale == 1.0;
  }
};

/// Installs MuJoCo error/warning handlers (idempotent, thread-safe) so that
/// MuJoCo never prints "Press Enter" or waits on stdin. An error inside a World
/// call (step, reset, building its data) becomes a SimulationError from that
/// call, in whichever thread made it; an error anywhere else is fatal: the
/// message is printed on one line and the process exits with code 3.
void installMujocoHandlers();

/// A MuJoCo message (several lines) as one line, for our one-line errors.
std::string mujocoMessageLine(std::string message);

class CompiledScene;
class SceneCache;

class World {
 public:
  /// Compiles its own scene (what a CompiledScene of `params` holds).
  explicit World(const WorldParams& params);
  /// Shares the compiled scene for `params` from `cache` (compiled on first use).
  World(const WorldParams& params, SceneCache& cache);
  /// Shares `scene`, which must have been compiled for `params` (same sceneKey; else ModelError).
  World(const WorldParams& params, std::shared_ptr<const CompiledScene> scene);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// The physics model: mj_step, contacts and mj_ray queries. May be shared with
  /// other Worlds, hence read-only.
  const mjModel* model() const { return m_; }
  /// The full model for pictures (same bodies, joints, mocap bodies and cameras,
  /// in the same order): render it with a pose copied from data(), e.g. through
  /// render::KinematicsMirror.
  const mjModel* renderModel() const { return render_m_; }
  const CompiledScene& scene() const { return *scene_; }
  const mjData* data() const { return d_; }
  /// Writing it (moving bodies) makes the next step collide dynamically (the
  /// far mode's test reads the last step's body positions).
  mjData* mutableData() {
    kinematics_current_ = false;
    return d_;
  }
  const Terrain& terrain() const;
  const WorldParams& params() const { return params_; }

  /// Mass, inertia and rotor layout as the loaded model has them.
  const VehicleParams& vehicle() const;

  /// The airframe's variation from the model for the flights to come (call
  /// before reset). Not the identity: the world flies a private copy of the
  /// physics model with the varied mass and inertia.
  void setVariation(const PhysicalVariation& v);
  const PhysicalVariation& variation() const { return variation_; }
  /// The carrier's mass as the physics has it (varied), kg.
  double physicalMass() const;

  /// Puts the world back to its initial state with the carrier at rest.
  void reset(const Vec3& carrier_p_world, double carrier_yaw_rad, const Vec3& target_p_world);
  /// Sets the carrier's rotors to the hover thrust (motor state and command).
  void setHoverThrust();

  void setTargetPosition(const Vec3& p_world);
  /// The target body's attitude (a recorded path's; reset() puts it back upright).
  void setTargetOrientation(const Quat& q_world_body);
  Quat targetOrientation() const;
  int decoyCount() const;
  /// Decoy i's look (WorldParams::decoys; a model's own decoy bodies beyond
  /// them: bird, drone, balloon in turn).
  DecoyLook decoyLook(int i) const;
  void setDecoyPosition(int i, const Vec3& p_world);
  Vec3 decoyPosition(int i) const;
  Vec3 targetPosition() const;
  void setRotorCommands(const RotorArray& thrust_n);  ///< commanded thrusts, clamped to limits
  /// A rotor failure: from now on rotor `rotor` delivers at most efficiency x
  /// its maximum thrust (a broken propeller: the thrust above it is gone at
  /// once, not through the motor lag). reset() makes every rotor whole again.
  /// Throws std::invalid_argument for a rotor outside 0..5 or efficiency outside [0, 1].
  void setRotorEfficiency(int rotor, double efficiency);
  /// Each rotor's fraction of its nominal maximum thrust (1 = whole).
  const RotorArray& rotorEfficiency() const { return efficiency_; }
  const RotorArray& rotorThrusts() const { return thrust_state_; }  ///< after the motor lag

  /// The wind the carrier's aerodynamics sees from now on (world frame, m/s).
  void setWind(const Vec3& wind_world) { wind_ = wind_world; }
  const Vec3& wind() const { return wind_; }
  /// The aerodynamic wrench applied in the last step (zero when aero is off).
  const Wrench& aeroWrench() const { return aero_; }

  /// One physics step: motor lag, aerodynamic forces, then mj_step.
  void step();
  /// With WorldParams::time_physics: wall time spent in mj_step, and its
  /// calls, since the last reset (0 otherwise).
  double physicsWallTimeS() const { return physics_wall_s_; }
  std::int64_t physicsSteps() const { return physics_steps_; }
  /// Steps since the last reset that ran in the far mode (WorldParams::net_far_mode).
  std::int64_t farSteps() const { return far_steps_; }
  /// Whether this world switches to the far mode when it can (net physics,
  /// net_far_mode, a scene with moving pairs).
  bool farModeAvailable() const { return far_switch_; }
  double time() const { return d_->time; }
  CarrierState carrierState() const;

  /// Distance from the carrier's centre straight down to terrain (ray).
  double groundClearance() const;
  /// Terrain height straight below a point (the same surface the physics has).
  double terrainHeight(double x, double y) const;
  /// Any contact of a carrier geom with the ground or terrain.
  bool carrierTouchesTerrain() const;
  /// Any contact of a carrier geom with the landing pad (WorldParams::pad).
  bool carrierTouchesPad() const;
  /// How far the carrier's origin stands above flat ground it rests on upright:
  /// the depth of its lowest collision geom below the origin (body frame), m.
  double carrierRestHeight() const;
  /// Any contact of a carrier geom with a target geom (only with target_collision).
  bool carrierTouchesTarget() const;
  /// The target's contacts with the carrier: any, and whether every contact
  /// point lies in the net's pocket (carrier body frame: horizontally inside
  /// the ring's radius, below the ring's plane), where a net would be.
  struct TargetContact {
    bool touching = false;
    bool in_net_pocket = false;
  };
  TargetContact carrierTargetContact() const;
  /// The net ring of the carrier model (present = false when it has none).
  const NetRing& net() const;

  // --- Net physics (WorldParams::net_physics.enabled) ---------------------
  bool netPhysics() const { return params_.net_physics.enabled; }
  /// Where the target's own autopilot steers it (its path's position and
  /// velocity, set each step by the target scene).
  void setTargetReference(const Vec3& p_world, const Vec3& v_world);
  /// Puts the target body at p_world moving at v_world (flight start).
  void placeTargetBody(const Vec3& p_world, const Vec3& v_world);
  /// From now on (reset() sets kFly).
  void setTargetBehaviour(TargetBehaviour b) { behaviour_ = b; }
  /// The net lets its load go (docs/DYNAMICS.md "Net physics", "Release"):
  /// from now until reset() the target body's box touches only the ground,
  /// the terrain and the pad (contype 1, conaffinity 0 in a copy of the
  /// model), not the net or the carrier: it falls out of the pocket. No-op
  /// without net physics or when already released.
  void releaseTarget();
  bool targetReleased() const { return released_; }
  TargetBehaviour targetBehaviour() const { return behaviour_; }
  /// The target body's velocity (net physics) or zero.
  Vec3 targetBodyVelocity() const;
  /// The target's mass (net physics: the body's; else 0: it has none).
  double targetMass() const;
  /// The force the target's thrust applied in the last step (world frame, N).
  const Vec3& targetThrust() const { return target_force_; }
  /// The target body's contacts after the last step: with the net (ring or
  /// pocket), with the carrier's body (rotor disc, skids), and the sum of the
  /// contact forces the carrier's side exerts on the target (world frame, N,
  /// from mj_contactForce).
  struct NetContact {
    bool net = false;
    bool body = false;
    int contacts = 0;
    Vec3 force_world = Vec3::Zero();
  };
  NetContact targetNetContact() const;
  /// MuJoCo reported instability (bad qacc, NaN) or the state is not finite.
  bool diverged() const;
  /// A MuJoCo error ended this world (SimulationError was thrown): its data is
  /// reset and every later step or reset throws again. Build a new World.
  bool failed() const { return !error_.empty(); }

  /// Ids in both models (the render layer uses them with renderModel()).
  int upCameraId() const;
  int carrierBodyId() const;
  int targetBodyId() const;
  /// Mocap indices (the same in the physics and the render model).
  int targetMocapId() const;
  int decoyMocapId(int i) const;

 private:
  template <typename Call>
  void guarded(Call&& call);
  /// The motor lag's coefficients from the timestep and the drawn lag scale.
  void updateMotorLag();

  WorldParams params_;
  std::shared_ptr<const CompiledScene> scene_;
  const mjModel* m_ = nullptr;
  mjModel* own_m_ = nullptr;  ///< the varied copy (null: the scene's model)
  PhysicalVariation variation_;
  const mjModel* render_m_ = nullptr;
  mjData* d_ = nullptr;
  RotorArray thrust_cmd_{};
  RotorArray thrust_state_{};
  RotorArray efficiency_{};  ///< set to ones by reset()
  RotorArray thrust_cap_{};  ///< efficiency x maximum thrust, N
  Vec3 wind_ = Vec3::Zero();
  Wrench aero_;
  double physics_wall_s_ = 0.0;
  // The motor lag's per-step coefficients (updateMotorLag) for rising and falling thrust.
  double lag_up_ = 0.0, lag_down_ = 0.0;
  std::int64_t physics_steps_ = 0;
  std::string error_;  ///< the SimulationError text once failed
  // Net physics: the target's autopilot and behaviour.
  void applyTargetForce();
  void syncTargetMocap();
  Vec3 target_ref_p_ = Vec3::Zero(), target_ref_v_ = Vec3::Zero();
  Quat target_ref_q_ = Quat::Identity();
  TargetBehaviour behaviour_ = TargetBehaviour::kFly;
  Vec3 target_force_ = Vec3::Zero();
  bool released_ = false;  // releaseTarget() was called since reset()
  void restoreTargetContacts();
  // The far mode: own_m_ is the model flown, its opt.collision set before each step.
  bool far_switch_ = false;
  bool kinematics_current_ = false;  ///< xpos is from this state's last mj_forward / mj_step
  std::int64_t far_steps_ = 0;
  bool movingBodiesApart() const;
  void chooseCollision();
};

}  // namespace rmpcatch::sim
