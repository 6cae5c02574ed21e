#include "rmpcatch/sim/world.hpp"

#include "rmpcatch/common/names.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <vector>

#include "rmpcatch/sim/compiled_scene.hpp"

namespace rmpcatch::sim {

namespace {

// Where a MuJoCo error inside a World call returns to (python/mujoco/errors.h of
// MuJoCo's bindings does the same): mju_user_error must not return, or the
// engine carries on past the failed check. One per thread, so that a failing
// flight in one thread leaves the others flying.
struct ErrorTrap {
  std::jmp_buf env;
  char message[1000];
};
thread_local ErrorTrap* t_trap = nullptr;

void onMujocoError(const char* msg) {
  if (ErrorTrap* trap = t_trap) {
    std::snprintf(trap->message, sizeof trap->message, "%s", msg ? msg : "");
    std::longjmp(trap->env, 1);
  }
  // MuJoCo's default would print "Press Enter to exit" and wait on stdin.
  std::string line(msg ? msg : "");
  std::replace(line.begin(), line.end(), '\n', ' ');
  std::fprintf(stderr, "rmpcatch: fatal MuJoCo error: %s\n", line.c_str());
  std::fflush(stderr);
  std::_Exit(3);
}

void onMujocoWarning(const char*) {
  // Warnings are counted in mjData::warning and turned into the `diverged`
  // outcome by World::diverged(); printing them would garble progress output.
}

// models/: group 0 is the terrain (ground plane, height field).
constexpr int kTerrainGroup = 0;

}  // namespace

void installMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = onMujocoError;
    mju_user_warning = onMujocoWarning;
  });
}

std::string mujocoMessageLine(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  std::string out;
  for (char c : s) {
    if (c == '\n') {
      if (!out.empty() && out.back() != ' ') out += "; ";
    } else {
      out += c;
    }
  }
  return out;
}

// Between the setjmp and the handler's longjmp lie only MuJoCo's C frames and
// the call's lambda: the jump skips no destructor.
template <typename Call>
void World::guarded(Call&& call) {
  if (failed()) throw SimulationError(error_ + " (earlier; this world cannot go on)");
  ErrorTrap trap;
  ErrorTrap* const outer = t_trap;
  t_trap = &trap;
  if (setjmp(trap.env) == 0) {
    call();
    t_trap = outer;
    return;
  }
  t_trap = outer;
  error_ = "MuJoCo error: " + mujocoMessageLine(trap.message);
  // The engine stopped half-way through: its stack and derived arrays are not consistent.
  if (d_) mj_resetData(m_, d_);
  throw SimulationError(error_);
}

World::World(const WorldParams& params) : World(params, std::make_shared<const CompiledScene>(params)) {}

World::World(const WorldParams& params, SceneCache& cache) : World(params, cache.get(params)) {}

World::World(const WorldParams& params, std::shared_ptr<const CompiledScene> scene)
    : params_(params), scene_(std::move(scene)) {
  installMujocoHandlers();
  if (!scene_) throw ModelError("world: no compiled scene");
  if (scene_->key() != sceneKey(params_)) {
    throw ModelError("world: the compiled scene was made for other parameters (scene, terrain, timestep, camera, "
                     "off-screen size)");
  }
  m_ = scene_->physicsModel();
  render_m_ = scene_->renderModel();
  far_switch_ = params_.net_physics.enabled && params_.net_far_mode && !scene_->movingPairs().empty();
  if (far_switch_) {  // a copy whose collision mode chooseCollision() sets
    guarded([&] { own_m_ = mj_copyModel(nullptr, m_); });
    m_ = own_m_;
  }
  guarded([this] { d_ = mj_makeData(m_); });
  updateMotorLag();
  reset(Vec3(0, 0, 10), 0.0, Vec3(3, 0, 16));
}

World::~World() {
  if (d_) mj_deleteData(d_);
  if (own_m_) mj_deleteModel(own_m_);
}

void World::updateMotorLag() {
  // Exact discretisation of the first-order motor lag over one step.
  const double dt = m_->opt.timestep;
  const double tau_scale = variation_.motor_tau_scale;
  lag_up_ = 1.0 - std::exp(-dt / (params_.motor.tau_up_s * tau_scale));
  lag_down_ = 1.0 - std::exp(-dt / (params_.motor.tau_down_s * tau_scale));
}

void World::setVariation(const PhysicalVariation& v) {
  variation_ = v;
  updateMotorLag();
  const mjModel* base = scene_->physicsModel();
  if (v.identity()) {
    if (far_switch_) {  // the scene's model, copied exactly (no mj_setConst)
      guarded([&] { own_m_ = mj_copyModel(own_m_, base); });
      m_ = own_m_;
      if (released_) {
        released_ = false;
        releaseTarget();
      }
      return;
    }
    m_ = base;
    return;
  }
  if (!own_m_) guarded([&] { own_m_ = mj_copyModel(nullptr, base); });
  const int b = scene_->ids().carrier_body;
  own_m_->body_mass[b] = base->body_mass[b] * v.mass_scale;
  for (int i = 0; i < 3; ++i) own_m_->body_inertia[3 * b + i] = base->body_inertia[3 * b + i] * v.inertia_scale[i];
  m_ = own_m_;
  guarded([this] { mj_setConst(own_m_, d_); });  // subtree masses, dof weights from the new values
}

double World::physicalMass() const { return m_->body_subtreemass[scene_->ids().carrier_body]; }

const Terrain& World::terrain() const { return scene_->terrain(); }
const VehicleParams& World::vehicle() const { return scene_->vehicle(); }
double World::terrainHeight(double x, double y) const { return scene_->terrain().height(x, y); }
int World::upCameraId() const { return scene_->ids().up_camera; }
int World::carrierBodyId() const { return scene_->ids().carrier_body; }
int World::targetBodyId() const { return scene_->ids().target_body; }
int World::targetMocapId() const { return scene_->ids().target_mocap; }
int World::decoyMocapId(int i) const { return scene_->ids().decoy_mocap.at(static_cast<std::size_t>(i)); }

void World::reset(const Vec3& p, double yaw, const Vec3& target_p) {
  const SceneIds& ids = scene_->ids();
  restoreTargetContacts();
  guarded([this] { mj_resetData(m_, d_); });
  physics_wall_s_ = 0.0;
  physics_steps_ = 0;
  far_steps_ = 0;
  d_->qpos[ids.carrier_qpos_adr + 0] = p.x();
  d_->qpos[ids.carrier_qpos_adr + 1] = p.y();
  d_->qpos[ids.carrier_qpos_adr + 2] = p.z();
  d_->qpos[ids.carrier_qpos_adr + 3] = std::cos(0.5 * yaw);
  d_->qpos[ids.carrier_qpos_adr + 4] = 0.0;
  d_->qpos[ids.carrier_qpos_adr + 5] = 0.0;
  d_->qpos[ids.carrier_qpos_adr + 6] = std::sin(0.5 * yaw);
  thrust_cmd_.fill(0.0);
  thrust_state_.fill(0.0);
  efficiency_.fill(1.0);
  thrust_cap_.fill(vehicle().rotor_thrust_max_n);
  behaviour_ = TargetBehaviour::kFly;
  target_force_ = Vec3::Zero();
  target_ref_q_ = Quat::Identity();
  setTargetPosition(target_p);
  if (netPhysics()) {
    target_ref_p_ = target_p;
    target_ref_v_ = Vec3::Zero();
    placeTargetBody(target_p, Vec3::Zero());
  }
  guarded([this] { mj_forward(m_, d_); });
  kinematics_current_ = true;
}

// The release: the target's box in a copy of the model (the scene's is shared
// by every world of the cache) with the contact bits of the ground's side only.
void World::releaseTarget() {
  const int b = scene_->ids().target_phys_body;
  if (!netPhysics() || b < 0 || released_) return;
  if (m_ != own_m_) guarded([&] { own_m_ = mj_copyModel(own_m_, m_); });
  m_ = own_m_;
  for (int g = m_->body_geomadr[b]; g < m_->body_geomadr[b] + m_->body_geomnum[b]; ++g) {
    own_m_->geom_contype[g] = 1;     // the ground, terrain and pad (conaffinity 1) still hold it
    own_m_->geom_conaffinity[g] = 0;  // the net (2) and the carrier's geoms (contype 1) no longer
  }
  released_ = true;
}

void World::restoreTargetContacts() {
  if (!released_) return;
  released_ = false;
  const mjModel* base = scene_->physicsModel();
  const int b = scene_->ids().target_phys_body;
  for (int g = base->body_geomadr[b]; g < base->body_geomadr[b] + base->body_geomnum[b]; ++g) {
    own_m_->geom_contype[g] = base->geom_contype[g];
    own_m_->geom_conaffinity[g] = base->geom_conaffinity[g];
  }
  if (variation_.identity() && !far_switch_) m_ = base;
}

bool World::movingBodiesApart() const {
  constexpr double kMarginM = 1.0;  // > any body's travel in one step (300 m/s x 2 ms: diverged() beyond)
  for (const MovingPair& p : scene_->movingPairs()) {
    const mjtNum* a = d_->xpos + 3 * p.body1;
    const mjtNum* b = d_->xpos + 3 * p.body2;
    const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    const double r = p.reach_m + kMarginM;
    if (!(dx * dx + dy * dy + dz * dz > r * r)) return false;
  }
  return true;
}

// Far mode (WorldParams::net_far_mode): the listed pairs only while every
// moving pair is apart (judged on the last step's positions, which differ from
// this step's by less than the margin), else dynamic collision.
void World::chooseCollision() {
  const bool far = kinematics_current_ && movingBodiesApart();
  own_m_->opt.collision = far ? mjCOL_PAIR : mjCOL_DYNAMIC;
  if (far) ++far_steps_;
}

void World::setTargetReference(const Vec3& p, const Vec3& v) {
  target_ref_p_ = p;
  target_ref_v_ = v;
}

void World::placeTargetBody(const Vec3& p, const Vec3& v) {
  const SceneIds& ids = scene_->ids();
  if (ids.target_phys_body < 0) return;
  mjtNum* q = d_->qpos + ids.target_phys_qpos_adr;
  mjtNum* w = d_->qvel + ids.target_phys_qvel_adr;
  const Quat r = target_ref_q_;
  for (int k = 0; k < 3; ++k) {
    q[k] = p[k];
    w[k] = v[k];
    w[3 + k] = 0.0;
  }
  q[3] = r.w();
  q[4] = r.x();
  q[5] = r.y();
  q[6] = r.z();
  target_ref_p_ = p;
  target_ref_v_ = v;
  syncTargetMocap();
  kinematics_current_ = false;  // the body moved: xpos is stale until the next step
}

Vec3 World::targetBodyVelocity() const {
  const SceneIds& ids = scene_->ids();
  if (ids.target_phys_body < 0) return Vec3::Zero();
  const mjtNum* w = d_->qvel + ids.target_phys_qvel_adr;
  return Vec3(w[0], w[1], w[2]);
}

double World::targetMass() const {
  const int b = scene_->ids().target_phys_body;
  return b < 0 ? 0.0 : m_->body_mass[b];
}

// The mocap target (what the cameras and the videos see) at the body's pose.
void World::syncTargetMocap() {
  const SceneIds& ids = scene_->ids();
  const mjtNum* q = d_->qpos + ids.target_phys_qpos_adr;
  for (int k = 0; k < 3; ++k) d_->mocap_pos[3 * ids.target_mocap + k] = q[k];
  for (int k = 0; k < 4; ++k) d_->mocap_quat[4 * ids.target_mocap + k] = q[3 + k];
}

// The target's own thrust: a PD on its path with gravity compensation, its
// norm at most thrust_max (fly); nothing (cut); or hovering with the rest of
// the thrust pulling away from the carrier horizontally (fight). An attitude
// hold (a PD to the path's attitude) keeps it level while it has thrust.
void World::applyTargetForce() {
  const SceneIds& ids = scene_->ids();
  const NetPhysicsParams& n = params_.net_physics;
  const mjtNum* q = d_->qpos + ids.target_phys_qpos_adr;
  const mjtNum* w = d_->qvel + ids.target_phys_qvel_adr;
  const Vec3 p(q[0], q[1], q[2]), v(w[0], w[1], w[2]), omega_body(w[3], w[4], w[5]);
  const double m = m_->body_mass[ids.target_phys_body];
  const double g = -m_->opt.gravity[2];
  const double fmax = n.target_thrust_max_n;
  Vec3 f = Vec3::Zero();
  if (behaviour_ == TargetBehaviour::kFly) {
    f = m * (n.target_kp_per_s2 * (target_ref_p_ - p) + n.target_kd_per_s * (target_ref_v_ - v) + Vec3(0, 0, g));
    if (f.norm() > fmax) f *= fmax / f.norm();
  } else if (behaviour_ == TargetBehaviour::kFight) {
    Vec3 away = p - Vec3(d_->qpos[ids.carrier_qpos_adr], d_->qpos[ids.carrier_qpos_adr + 1], 0.0);
    away.z() = 0.0;
    if (away.norm() < 1e-6) away = Vec3(target_ref_v_.x(), target_ref_v_.y(), 0.0);
    if (away.norm() < 1e-6) away = Vec3::UnitX();
    const double lift = std::min(m * g, fmax);
    f = lift * Vec3::UnitZ() + std::sqrt(std::max(fmax * fmax - lift * lift, 0.0)) * away.normalized();
  }
  Vec3 tau = Vec3::Zero();
  if (behaviour_ != TargetBehaviour::kCut) {
    const Quat qb = Quat(q[3], q[4], q[5], q[6]).normalized();
    const Quat e = target_ref_q_.conjugate() * qb;  // q = q_ref * e: the error in the body frame
    const Vec3 ev = (e.w() < 0 ? -2.0 : 2.0) * Vec3(e.x(), e.y(), e.z());
    const Vec3 inertia(m_->body_inertia[3 * ids.target_phys_body], m_->body_inertia[3 * ids.target_phys_body + 1],
                       m_->body_inertia[3 * ids.target_phys_body + 2]);
    // omega_n 15 rad/s, damping ratio 0.7, in the body frame; the torque to the world frame.
    const Vec3 tau_body = -(inertia.array() * (225.0 * ev.array() + 21.0 * omega_body.array())).matrix();
    tau = qb * tau_body;
  }
  target_force_ = f;
  mjtNum* x = d_->xfrc_applied + 6 * ids.target_phys_body;
  for (int k = 0; k < 3; ++k) {
    x[k] = f[k];
    x[3 + k] = tau[k];
  }
}

World::NetContact World::targetNetContact() const {
  const SceneIds& ids = scene_->ids();
  NetContact out;
  if (ids.target_phys_body < 0) return out;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    const int b1 = m_->geom_bodyid[c.geom1], b2 = m_->geom_bodyid[c.geom2];
    const int other = b1 == ids.target_phys_body ? b2 : b2 == ids.target_phys_body ? b1 : -1;
    if (other < 0 || m_->body_rootid[other] != ids.carrier_body) continue;
    const int other_geom = b1 == ids.target_phys_body ? c.geom2 : c.geom1;
    const char* name = mj_id2name(m_, mjOBJ_GEOM, other_geom);
    const bool net = other == ids.net_pocket_body || (name && std::strncmp(name, "net_", 4) == 0);
    (net ? out.net : out.body) = true;
    ++out.contacts;
    // mj_contactForce: in the contact frame (normal first, from geom1 to geom2),
    // the force on geom2; geom1 gets its opposite.
    mjtNum f6[6];
    mj_contactForce(m_, d_, i, f6);
    const Vec3 f_frame(f6[0], f6[1], f6[2]);
    Mat3 frame;  // rows: normal, tangent 1, tangent 2
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) frame(r, k) = c.frame[3 * r + k];
    const Vec3 f_world = frame.transpose() * f_frame;
    out.force_world += (b2 == ids.target_phys_body ? 1.0 : -1.0) * f_world;
  }
  return out;
}

void World::setHoverThrust() {
  const double t = vehicle().mass_kg * vehicle().gravity_mps2 / kNumRotors;
  thrust_cmd_.fill(t);
  thrust_state_.fill(t);
}

void World::setTargetPosition(const Vec3& p) {
  const SceneIds& ids = scene_->ids();
  if (netPhysics() && ids.target_phys_body >= 0) {  // a body: only its reference moves
    target_ref_p_ = p;
    return;
  }
  d_->mocap_pos[3 * ids.target_mocap + 0] = p.x();
  d_->mocap_pos[3 * ids.target_mocap + 1] = p.y();
  d_->mocap_pos[3 * ids.target_mocap + 2] = p.z();
}

void World::setTargetOrientation(const Quat& q) {
  const SceneIds& ids = scene_->ids();
  const Quat n = q.normalized();
  if (netPhysics()) {  // the body's attitude hold steers to it; the mocap copies the body
    target_ref_q_ = n;
    return;
  }
  d_->mocap_quat[4 * ids.target_mocap + 0] = n.w();
  d_->mocap_quat[4 * ids.target_mocap + 1] = n.x();
  d_->mocap_quat[4 * ids.target_mocap + 2] = n.y();
  d_->mocap_quat[4 * ids.target_mocap + 3] = n.z();
}

Quat World::targetOrientation() const {
  const SceneIds& ids = scene_->ids();
  const mjtNum* q = d_->mocap_quat + 4 * ids.target_mocap;
  return Quat(q[0], q[1], q[2], q[3]);
}

const std::vector<std::string>& targetBehaviourNames() {
  static const std::vector<std::string> names = {"fly", "cut", "fight"};
  return names;
}

const char* targetBehaviourName(TargetBehaviour b) { return targetBehaviourNames()[static_cast<std::size_t>(b)].c_str(); }

TargetBehaviour parseTargetBehaviour(const std::string& name) {
  return static_cast<TargetBehaviour>(nameIndex(targetBehaviourNames(), name, "target behaviour"));
}

const std::vector<std::string>& decoyLookNames() {
  static const std::vector<std::string> names = {"bird", "drone", "balloon"};
  return names;
}

const char* decoyLookName(DecoyLook look) { return decoyLookNames()[static_cast<std::size_t>(look)].c_str(); }

DecoyLook parseDecoyLook(const std::string& name) {
  return static_cast<DecoyLook>(nameIndex(decoyLookNames(), name, "decoy look"));
}

double decoySize(DecoyLook k) { return k == DecoyLook::kBird ? 0.25 : k == DecoyLook::kDrone ? 0.4 : 0.5; }

DecoyLook World::decoyLook(int i) const {
  if (i >= 0 && static_cast<std::size_t>(i) < params_.decoys.size()) return params_.decoys[static_cast<std::size_t>(i)];
  return static_cast<DecoyLook>(((i % 3) + 3) % 3);
}

int World::decoyCount() const { return static_cast<int>(scene_->ids().decoy_mocap.size()); }

void World::setDecoyPosition(int i, const Vec3& p) {
  const int id = scene_->ids().decoy_mocap.at(static_cast<std::size_t>(i));
  for (int k = 0; k < 3; ++k) d_->mocap_pos[3 * id + k] = p[k];
}

Vec3 World::decoyPosition(int i) const {
  const int id = scene_->ids().decoy_mocap.at(static_cast<std::size_t>(i));
  return Vec3(d_->mocap_pos[3 * id], d_->mocap_pos[3 * id + 1], d_->mocap_pos[3 * id + 2]);
}

Vec3 World::targetPosition() const {
  const SceneIds& ids = scene_->ids();
  return Vec3(d_->mocap_pos[3 * ids.target_mocap], d_->mocap_pos[3 * ids.target_mocap + 1],
              d_->mocap_pos[3 * ids.target_mocap + 2]);
}

void World::setRotorCommands(const RotorArray& thrust_n) {
  for (int k = 0; k < kNumRotors; ++k) {
    const double x = std::isfinite(thrust_n[k]) ? thrust_n[k] : 0.0;
    thrust_cmd_[k] = std::clamp(x, std::min(vehicle().rotor_thrust_min_n, thrust_cap_[k]), thrust_cap_[k]);
  }
}

void World::setRotorEfficiency(int rotor, double efficiency) {
  if (rotor < 0 || rotor >= kNumRotors) {
    throw std::invalid_argument("world: rotor " + std::to_string(rotor) + " does not exist (0.." +
                                std::to_string(kNumRotors - 1) + ")");
  }
  if (!(efficiency >= 0.0 && efficiency <= 1.0)) {
    throw std::invalid_argument("world: rotor efficiency must be in [0, 1], got " + std::to_string(efficiency));
  }
  const auto k = static_cast<std::size_t>(rotor);
  efficiency_[k] = efficiency;
  thrust_cap_[k] = efficiency * vehicle().rotor_thrust_max_n;
  thrust_cmd_[k] = std::min(thrust_cmd_[k], thrust_cap_[k]);
  thrust_state_[k] = std::min(thrust_state_[k], thrust_cap_[k]);
}

void World::step() {
  const SceneIds& ids = scene_->ids();
  for (int k = 0; k < kNumRotors; ++k) {
    const double e = thrust_cmd_[k] - thrust_state_[k];
    thrust_state_[k] += (e > 0 ? lag_up_ : lag_down_) * e;
    // A rotor whose k_T differs gives that much more or less for the same command
    // (x 1.0 is exact: nominal flights are unchanged bit for bit).
    d_->ctrl[ids.rotor_actuators[static_cast<std::size_t>(k)]] = thrust_state_[k] * variation_.thrust_scale[k];
  }
  if (params_.aero.enabled) {
    aero_ = aerodynamicWrench(params_.aero, vehicle(), carrierState(), wind_, thrust_state_.data(), thrust_state_.size());
    mjtNum* f = d_->xfrc_applied + 6 * ids.carrier_body;  // world frame, at the centre of mass
    for (int i = 0; i < 3; ++i) {
      f[i] = aero_.force_world[i];
      f[3 + i] = aero_.torque_world[i];
    }
  }
  if (netPhysics()) applyTargetForce();
  if (far_switch_) chooseCollision();
  if (!params_.time_physics) {
    guarded([this] { mj_step(m_, d_); });
    kinematics_current_ = true;
    if (netPhysics()) syncTargetMocap();
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  guarded([this] { mj_step(m_, d_); });
  kinematics_current_ = true;
  if (netPhysics()) syncTargetMocap();
  physics_wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++physics_steps_;
}

CarrierState World::carrierState() const {
  const SceneIds& ids = scene_->ids();
  CarrierState s;
  const mjtNum* q = d_->qpos + ids.carrier_qpos_adr;
  const mjtNum* v = d_->qvel + ids.carrier_qvel_adr;
  s.p_world = Vec3(q[0], q[1], q[2]);
  s.q_world_body = Quat(q[3], q[4], q[5], q[6]).normalized();
  s.v_world = Vec3(v[0], v[1], v[2]);
  s.omega_body = Vec3(v[3], v[4], v[5]);  // free joint: angular velocity in the body frame
  return s;
}

double World::groundClearance() const {
  const SceneIds& ids = scene_->ids();
  const mjtNum* p = d_->xpos + 3 * ids.carrier_body;
  const mjtNum down[3] = {0, 0, -1};
  mjtByte groups[mjNGROUP] = {0};
  groups[kTerrainGroup] = 1;
  int geom = -1;
  const mjtNum dist = mj_ray(m_, d_, p, down, groups, 1, ids.carrier_body, &geom);
  if (dist < 0) return p[2] - terrainHeight(p[0], p[1]);  // below the terrain or off its edge
  return dist;
}

bool World::carrierTouchesTerrain() const {
  const SceneIds& ids = scene_->ids();
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    const int b1 = m_->body_rootid[m_->geom_bodyid[c.geom1]];
    const int b2 = m_->body_rootid[m_->geom_bodyid[c.geom2]];
    const bool carrier1 = b1 == ids.carrier_body;
    const bool carrier2 = b2 == ids.carrier_body;
    // The other geom is static (world body): ground plane or height field.
    if ((carrier1 && m_->geom_bodyid[c.geom2] == 0) || (carrier2 && m_->geom_bodyid[c.geom1] == 0)) return true;
  }
  return false;
}

bool World::carrierTouchesPad() const {
  const SceneIds& ids = scene_->ids();
  if (ids.pad_geom < 0) return false;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    const int other = c.geom1 == ids.pad_geom ? c.geom2 : c.geom2 == ids.pad_geom ? c.geom1 : -1;
    if (other >= 0 && m_->body_rootid[m_->geom_bodyid[other]] == ids.carrier_body) return true;
  }
  return false;
}

double World::carrierRestHeight() const {
  // The carrier body's own colliding geoms (upright: boxes, cylinders, capsules, spheres).
  const int b = scene_->ids().carrier_body;
  double depth = 0.0;
  for (int g = m_->body_geomadr[b]; g < m_->body_geomadr[b] + m_->body_geomnum[b]; ++g) {
    if (m_->geom_contype[g] == 0 && m_->geom_conaffinity[g] == 0) continue;
    const mjtNum* size = m_->geom_size + 3 * g;
    double below = 0.0;
    switch (m_->geom_type[g]) {
      case mjGEOM_BOX: below = size[2]; break;
      case mjGEOM_CYLINDER: below = size[1]; break;
      case mjGEOM_CAPSULE: below = size[1] + size[0]; break;
      case mjGEOM_SPHERE: below = size[0]; break;
      default: below = m_->geom_rbound[g]; break;
    }
    depth = std::max(depth, below - m_->geom_pos[3 * g + 2]);
  }
  return depth;
}

bool World::carrierTouchesTarget() const { return carrierTargetContact().touching; }

World::TargetContact World::carrierTargetContact() const {
  const SceneIds& ids = scene_->ids();
  const NetRing& net = scene_->net();
  // The carrier's pose only when there is a contact (most steps have none).
  CarrierState c;
  Mat3 R = Mat3::Identity();
  TargetContact out;
  bool all_in_pocket = true;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& k = d_->contact[i];
    const int b1 = m_->geom_bodyid[k.geom1];
    const int b2 = m_->geom_bodyid[k.geom2];
    const int r1 = m_->body_rootid[b1];
    const int r2 = m_->body_rootid[b2];
    if (!((r1 == ids.carrier_body && b2 == ids.target_body) || (r2 == ids.carrier_body && b1 == ids.target_body))) continue;
    if (!out.touching) {
      c = carrierState();
      R = c.q_world_body.toRotationMatrix();
    }
    out.touching = true;
    const Vec3 at = R.transpose() * (Vec3(k.pos[0], k.pos[1], k.pos[2]) - c.p_world);
    all_in_pocket = all_in_pocket && net.present && at.head<2>().norm() < net.radius_m && at.z() < net.height_m;
  }
  out.in_net_pocket = out.touching && all_in_pocket;
  return out;
}

const NetRing& World::net() const { return scene_->net(); }

bool World::diverged() const {
  if (d_->warning[mjWARN_BADQACC].number > 0 || d_->warning[mjWARN_BADQPOS].number > 0 ||
      d_->warning[mjWARN_BADQVEL].number > 0 || d_->warning[mjWARN_BADCTRL].number > 0) {
    return true;
  }
  const CarrierState s = carrierState();
  if (!s.p_world.allFinite() || !s.v_world.allFinite() || !s.omega_body.allFinite()) return true;
  return s.p_world.norm() > 1e4 || s.v_world.norm() > 300.0 || s.omega_body.norm() > 500.0;
}

}  // namespace rmpcatch::sim
