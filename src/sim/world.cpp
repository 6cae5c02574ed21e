#include "rmpcatch/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <regex>
#include <vector>

#include "rmpcatch/common/resources.hpp"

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

// Replaces attribute values of the first <tag ... name="name" ...> element.
std::string setAttributes(std::string xml, const std::string& tag, const std::string& name,
                          const std::vector<std::pair<std::string, std::string>>& attrs) {
  const std::regex elem("<" + tag + "\\b[^>]*\\bname=\"" + name + "\"[^>]*>");
  std::smatch m;
  if (!std::regex_search(xml, m, elem)) return xml;
  std::string e = m.str();
  for (const auto& [key, value] : attrs) {
    const std::regex attr("\\b" + key + "=\"[^\"]*\"");
    if (std::regex_search(e, attr)) {
      e = std::regex_replace(e, attr, key + "=\"" + value + "\"", std::regex_constants::format_first_only);
    } else {
      e.insert(e.size() - (e[e.size() - 2] == '/' ? 2 : 1), " " + key + "=\"" + value + "\"");
    }
  }
  return xml.replace(static_cast<std::size_t>(m.position()), static_cast<std::size_t>(m.length()), e);
}

// MuJoCo's messages span lines; ours are one line.
std::string oneLine(std::string s) {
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

std::string fmt(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

struct VfsDeleter {
  void operator()(mjVFS* v) const {
    mj_deleteVFS(v);
    delete v;
  }
};

}  // namespace

void installMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = onMujocoError;
    mju_user_warning = onMujocoWarning;
  });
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
  error_ = "MuJoCo error: " + oneLine(trap.message);
  // The engine stopped half-way through: its stack and derived arrays are not consistent.
  if (d_) mj_resetData(m_, d_);
  throw SimulationError(error_);
}

World::World(const WorldParams& params) : params_(params), terrain_(params.terrain) {
  installMujocoHandlers();
  loadModel();
  extractVehicle();
  fillTerrain();
  reset(Vec3(0, 0, 10), 0.0, Vec3(3, 0, 16));
}

World::~World() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

void World::loadModel() {
  char err[1000] = "";
  if (!params_.model_file.empty()) {
    m_ = mj_loadXML(params_.model_file.c_str(), nullptr, err, sizeof err);
    if (!m_) throw ModelError(params_.model_file + ": MJCF error: " + oneLine(err));
  } else {
    const std::string scene_file = "scene_" + params_.scene + ".xml";
    if (!resource("models/" + scene_file)) throw ModelError("scene '" + params_.scene + "': no embedded model " + scene_file);
    std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
    mj_defaultVFS(vfs.get());
    for (const auto& name : resourceNames("models/")) {
      std::string text(*resource(name));
      const std::string base = name.substr(std::strlen("models/"));
      if (base == scene_file && !terrain_.flat()) {
        const auto& t = params_.terrain;
        const std::string n = std::to_string(t.grid_points);
        text = setAttributes(text, "hfield", "terrain",
                             {{"nrow", n}, {"ncol", n},
                              {"size", fmt(t.half_size_m) + " " + fmt(t.half_size_m) + " " +
                                           fmt(std::max(terrain_.maxHeight(), 1e-3)) + " 0.5"}});
      }
      if (mj_makeEmptyFileVFS(vfs.get(), base.c_str(), static_cast<int>(text.size())) != 0) {
        throw ModelError("models/" + base + ": cannot add to MuJoCo VFS");
      }
      const int idx = mj_findFileVFS(vfs.get(), base.c_str());
      std::memcpy(vfs->filedata[idx], text.data(), text.size());
    }
    m_ = mj_loadXML(scene_file.c_str(), vfs.get(), err, sizeof err);
    if (!m_) throw ModelError("models/" + scene_file + ": MJCF error: " + oneLine(err));
  }
  m_->opt.timestep = params_.timestep_s;
  guarded([this] { d_ = mj_makeData(m_); });

  carrier_body_ = mj_name2id(m_, mjOBJ_BODY, "carrier");
  target_body_ = mj_name2id(m_, mjOBJ_BODY, "target");
  up_camera_id_ = mj_name2id(m_, mjOBJ_CAMERA, "up_camera");
  const std::string what = params_.model_file.empty() ? "scene " + params_.scene : params_.model_file;
  if (carrier_body_ < 0) throw ModelError(what + ": model has no body named 'carrier'");
  if (target_body_ < 0 || m_->body_mocapid[target_body_] < 0) {
    throw ModelError(what + ": model has no mocap body named 'target'");
  }
  if (up_camera_id_ < 0) throw ModelError(what + ": model has no camera named 'up_camera'");
  target_mocap_ = m_->body_mocapid[target_body_];
  const int jnt = m_->body_jntadr[carrier_body_];
  if (jnt < 0 || m_->jnt_type[jnt] != mjJNT_FREE) throw ModelError(what + ": body 'carrier' needs a free joint");
  qpos_adr_ = m_->jnt_qposadr[jnt];
  qvel_adr_ = m_->jnt_dofadr[jnt];

  m_->cam_fovy[up_camera_id_] = params_.camera_fovy_deg;
  m_->vis.global.offwidth = std::max(m_->vis.global.offwidth, params_.offscreen_width_px);
  m_->vis.global.offheight = std::max(m_->vis.global.offheight, params_.offscreen_height_px);
}

void World::extractVehicle() {
  const std::string what = params_.model_file.empty() ? "scene " + params_.scene : params_.model_file;
  vehicle_ = VehicleParams{};
  vehicle_.mass_kg = m_->body_subtreemass[carrier_body_];
  vehicle_.gravity_mps2 = -m_->opt.gravity[2];
  // A single rigid body; its principal axes are taken to be the body axes.
  vehicle_.inertia_body = Vec3(m_->body_inertia[3 * carrier_body_], m_->body_inertia[3 * carrier_body_ + 1],
                               m_->body_inertia[3 * carrier_body_ + 2]).asDiagonal();
  for (int k = 0; k < kNumRotors; ++k) {
    const std::string name = "thrust" + std::to_string(k);
    const int a = mj_name2id(m_, mjOBJ_ACTUATOR, name.c_str());
    if (a < 0 || m_->actuator_trntype[a] != mjTRN_SITE) {
      throw ModelError(what + ": needs a site actuator named '" + name + "'");
    }
    actuator_ids_[k] = a;
    const int site = m_->actuator_trnid[2 * a];
    if (m_->site_bodyid[site] != carrier_body_) throw ModelError(what + ": rotor site of " + name + " is not on 'carrier'");
    const mjtNum* gear = m_->actuator_gear + 6 * a;
    Rotor r;
    r.position_body = Vec3(m_->site_pos[3 * site], m_->site_pos[3 * site + 1], m_->site_pos[3 * site + 2]);
    r.spin = gear[5] >= 0 ? 1.0 : -1.0;
    vehicle_.rotors.push_back(r);
    vehicle_.yaw_moment_coeff_m = std::fabs(gear[5] / gear[2]);
    vehicle_.rotor_thrust_min_n = m_->actuator_ctrlrange[2 * a];
    vehicle_.rotor_thrust_max_n = m_->actuator_ctrlrange[2 * a + 1];
  }
}

void World::fillTerrain() {
  terrain_group_ = 0;
  const int h = mj_name2id(m_, mjOBJ_HFIELD, "terrain");
  if (h < 0) return;
  const int nrow = m_->hfield_nrow[h];
  const int ncol = m_->hfield_ncol[h];
  float* data = m_->hfield_data + m_->hfield_adr[h];
  if (terrain_.flat()) {
    std::fill(data, data + nrow * ncol, 0.0f);
    return;
  }
  const auto& g = terrain_.grid();
  const double scale = m_->hfield_size[4 * h + 2];
  for (int i = 0; i < nrow * ncol; ++i) data[i] = static_cast<float>(g[static_cast<std::size_t>(i)] / scale);
}

void World::reset(const Vec3& p, double yaw, const Vec3& target_p) {
  guarded([this] { mj_resetData(m_, d_); });
  d_->qpos[qpos_adr_ + 0] = p.x();
  d_->qpos[qpos_adr_ + 1] = p.y();
  d_->qpos[qpos_adr_ + 2] = p.z();
  d_->qpos[qpos_adr_ + 3] = std::cos(0.5 * yaw);
  d_->qpos[qpos_adr_ + 4] = 0.0;
  d_->qpos[qpos_adr_ + 5] = 0.0;
  d_->qpos[qpos_adr_ + 6] = std::sin(0.5 * yaw);
  thrust_cmd_.fill(0.0);
  thrust_state_.fill(0.0);
  setTargetPosition(target_p);
  guarded([this] { mj_forward(m_, d_); });
}

void World::setHoverThrust() {
  const double t = vehicle_.mass_kg * vehicle_.gravity_mps2 / kNumRotors;
  thrust_cmd_.fill(t);
  thrust_state_.fill(t);
}

void World::setTargetPosition(const Vec3& p) {
  d_->mocap_pos[3 * target_mocap_ + 0] = p.x();
  d_->mocap_pos[3 * target_mocap_ + 1] = p.y();
  d_->mocap_pos[3 * target_mocap_ + 2] = p.z();
}

Vec3 World::targetPosition() const {
  return Vec3(d_->mocap_pos[3 * target_mocap_], d_->mocap_pos[3 * target_mocap_ + 1],
              d_->mocap_pos[3 * target_mocap_ + 2]);
}

void World::setRotorCommands(const RotorArray& thrust_n) {
  for (int k = 0; k < kNumRotors; ++k) {
    const double x = std::isfinite(thrust_n[k]) ? thrust_n[k] : 0.0;
    thrust_cmd_[k] = std::clamp(x, vehicle_.rotor_thrust_min_n, vehicle_.rotor_thrust_max_n);
  }
}

void World::step() {
  // Exact discretisation of the first-order motor lag over one step.
  const double dt = m_->opt.timestep;
  const double a_up = 1.0 - std::exp(-dt / params_.motor.tau_up_s);
  const double a_down = 1.0 - std::exp(-dt / params_.motor.tau_down_s);
  for (int k = 0; k < kNumRotors; ++k) {
    const double e = thrust_cmd_[k] - thrust_state_[k];
    thrust_state_[k] += (e > 0 ? a_up : a_down) * e;
    d_->ctrl[actuator_ids_[k]] = thrust_state_[k];
  }
  guarded([this] { mj_step(m_, d_); });
}

CarrierState World::carrierState() const {
  CarrierState s;
  const mjtNum* q = d_->qpos + qpos_adr_;
  const mjtNum* v = d_->qvel + qvel_adr_;
  s.p_world = Vec3(q[0], q[1], q[2]);
  s.q_world_body = Quat(q[3], q[4], q[5], q[6]).normalized();
  s.v_world = Vec3(v[0], v[1], v[2]);
  s.omega_body = Vec3(v[3], v[4], v[5]);  // free joint: angular velocity in the body frame
  return s;
}

double World::groundClearance() const {
  const mjtNum* p = d_->xpos + 3 * carrier_body_;
  const mjtNum down[3] = {0, 0, -1};
  mjtByte groups[mjNGROUP] = {0};
  groups[terrain_group_] = 1;
  int geom = -1;
  const mjtNum dist = mj_ray(m_, d_, p, down, groups, 1, carrier_body_, &geom);
  if (dist < 0) return p[2] - terrainHeight(p[0], p[1]);  // below the terrain or off its edge
  return dist;
}

bool World::carrierTouchesTerrain() const {
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    const int b1 = m_->body_rootid[m_->geom_bodyid[c.geom1]];
    const int b2 = m_->body_rootid[m_->geom_bodyid[c.geom2]];
    const bool carrier1 = b1 == carrier_body_;
    const bool carrier2 = b2 == carrier_body_;
    // The other geom is static (world body): ground plane or height field.
    if ((carrier1 && m_->geom_bodyid[c.geom2] == 0) || (carrier2 && m_->geom_bodyid[c.geom1] == 0)) return true;
  }
  return false;
}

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
