#include "rmpcatch/sim/compiled_scene.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include "rmpcatch/common/number_format.hpp"

#include "rmpcatch/common/resources.hpp"
#include "rmpcatch/sim/mjcf_text.hpp"

namespace rmpcatch::sim {

namespace {

std::string fmt(double x) { return formatNumber(x, 9); }

// Round-trips: two keys are equal only for bit-equal parameters.
std::string exact(double x) { return formatNumber(x, kExactDigits); }

struct VfsDeleter {
  void operator()(mjVFS* v) const {
    mj_deleteVFS(v);
    delete v;
  }
};

// An MJCF document as text: the file mj_loadXML is given and every file it
// includes, each under the name MuJoCo looks it up by in a VFS (2.2.2 strips
// directories and case; what is not in the VFS is read from disk).
struct MjcfText {
  std::string load_name;
  std::vector<std::pair<std::string, std::string>> files;  ///< VFS name, text
};

std::string baseName(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::optional<std::string> readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The embedded scene with the height field sized for `terrain`.
MjcfText embeddedText(const WorldParams& p, const Terrain& terrain) {
  const std::string scene_file = "scene_" + p.scene + ".xml";
  if (!resource("models/" + scene_file)) throw ModelError("scene '" + p.scene + "': no embedded model " + scene_file);
  MjcfText t;
  t.load_name = scene_file;
  for (const auto& name : resourceNames("models/")) {
    std::string text(*resource(name));
    const std::string base = name.substr(std::strlen("models/"));
    if (base == scene_file && !terrain.flat()) {
      const auto& tp = p.terrain;
      const std::string n = std::to_string(tp.grid_points);
      text = setAttributes(text, "hfield", "terrain",
                           {{"nrow", n}, {"ncol", n},
                            {"size", fmt(tp.half_size_m) + " " + fmt(tp.half_size_m) + " " +
                                         fmt(std::max(terrain.maxHeight(), 1e-3)) + " 0.5"}});
    }
    if (base == "target.xml" && !p.decoys.empty()) {
      // Decoys: mocap spheres in the target's geom group (the rendered detector's
      // picture would hold them), emissive, a colour close to the target's.
      std::string bodies;
      for (std::size_t i = 0; i < p.decoys.size(); ++i) {
        const DecoyLook k = p.decoys[i];
        bodies += "    <body name=\"decoy" + std::to_string(i) + "\" mocap=\"true\" pos=\"0 0 -100\">\n"
                  "      <geom name=\"decoy" + std::to_string(i) + "_geom\" type=\"sphere\" size=\"" +
                  fmt(0.5 * decoySize(k)) + "\" contype=\"0\" conaffinity=\"0\" group=\"2\" density=\"0\" material=\"decoy_" +
                  decoyLookName(k) + "\"/>\n    </body>\n";
      }
      const std::size_t end = text.rfind("</worldbody>");
      const std::size_t asset = text.find("<asset>");
      if (end == std::string::npos || asset == std::string::npos) {
        throw ModelError("scene '" + p.scene + "': target.xml has no <asset> or <worldbody>");
      }
      text.insert(end, bodies);
      text.insert(asset + 7,
                  "\n    <material name=\"decoy_bird\" rgba=\"0.85 0.1 0.8 1\" emission=\"1\" specular=\"0\"/>"
                  "\n    <material name=\"decoy_drone\" rgba=\"1 0.15 0.9 1\" emission=\"1\" specular=\"0\"/>"
                  "\n    <material name=\"decoy_balloon\" rgba=\"0.9 0.05 0.95 1\" emission=\"1\" specular=\"0\"/>");
    }
    if (base == "target.xml" && p.target_collision) {
      // The net catch rule's contacts: a disc over the target's rotors, hidden
      // (group 3), touching what has contype 1 (the carrier's collision geoms)
      // and nothing else (contype 0: not the terrain, conaffinity 1 only).
      const std::string open = "<body name=\"target\"";
      const std::size_t at = text.find(open);
      const std::size_t end = at == std::string::npos ? at : text.find('>', at);
      if (end == std::string::npos) throw ModelError("scene '" + p.scene + "': target.xml has no body 'target'");
      text.insert(end + 1,
                  "\n      <geom name=\"target_collision\" type=\"cylinder\" size=\"0.15 0.025\" contype=\"0\" "
                  "conaffinity=\"1\" group=\"3\" density=\"0\" rgba=\"1 0 1 0.3\"/>");
    }
    t.files.emplace_back(base, std::move(text));
  }
  return t;
}

// A user's MJCF file and, recursively, its includes (2.2.2 resolves every
// include against the main file's directory). nullopt with `why` when the text
// cannot stand in for the files (unreadable, two includes with one VFS name).
std::optional<MjcfText> fileText(const std::string& path, std::string* why) {
  const std::size_t slash = path.find_last_of("/\\");
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  MjcfText t;
  t.load_name = path;
  std::set<std::string> vfs_names;
  std::vector<std::string> todo{path};
  std::set<std::string> seen;
  while (!todo.empty()) {
    const std::string file = todo.back();
    todo.pop_back();
    if (!seen.insert(file).second) continue;
    const auto text = readFile(file);
    if (!text) {
      *why = file + ": cannot read it as text";
      return std::nullopt;
    }
    const std::string vfs_name = lower(baseName(file));
    if (!vfs_names.insert(vfs_name).second) {
      *why = "two included files are both named " + vfs_name + " (a MuJoCo 2.2.2 VFS keys files by name only)";
      return std::nullopt;
    }
    for (const auto& inc : includedFiles(*text)) todo.push_back(dir + inc);
    t.files.emplace_back(vfs_name, *text);
  }
  return t;
}

mjModel* compileText(const MjcfText& t, const std::string& what) {
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  for (const auto& [name, text] : t.files) {
    if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(text.size())) != 0) {
      throw ModelError(what + ": " + name + ": cannot add to MuJoCo VFS");
    }
    const int idx = mj_findFileVFS(vfs.get(), name.c_str());
    std::memcpy(vfs->filedata[idx], text.data(), text.size());
  }
  char err[1000] = "";
  mjModel* m = mj_loadXML(t.load_name.c_str(), vfs.get(), err, sizeof err);
  if (!m) throw ModelError(what + ": MJCF error: " + mujocoMessageLine(err));
  return m;
}

bool usedByName(const mjModel* m, int type, int id) {
  const char* name = mj_id2name(m, type, id);
  return name && *name;
}

// The geoms the physics model can leave out without any change to the physics
// or to the physical queries (mj_ray on group 0): they never collide
// (contype = conaffinity = 0, in no explicit contact pair), add no mass (the
// masses are checked after compiling), are not terrain (group 0) nor a plane or
// height field (the renderer keeps lists of those in model order), and nothing
// refers to them (tendon wrap, sensor, fluid forces). Only named geoms can be
// found in the text. For the embedded scenes these are exactly the geoms of
// class "visual" (carrier) and "target".
std::set<std::string> strippableGeoms(const mjModel* m) {
  std::set<std::string> names;
  for (int s = 0; s < m->nsensor; ++s) {
    if (m->sensor_type[s] == mjSENS_RANGEFINDER) return names;  // a rangefinder's ray sees every geom
  }
  std::vector<bool> referenced(static_cast<std::size_t>(m->ngeom), false);
  for (int p = 0; p < m->npair; ++p) {
    referenced[static_cast<std::size_t>(m->pair_geom1[p])] = true;
    referenced[static_cast<std::size_t>(m->pair_geom2[p])] = true;
  }
  for (int w = 0; w < m->nwrap; ++w) {
    if (m->wrap_type[w] == mjWRAP_SPHERE || m->wrap_type[w] == mjWRAP_CYLINDER) {
      referenced[static_cast<std::size_t>(m->wrap_objid[w])] = true;
    }
  }
  for (int s = 0; s < m->nsensor; ++s) {
    if (m->sensor_objtype[s] == mjOBJ_GEOM) referenced[static_cast<std::size_t>(m->sensor_objid[s])] = true;
    if (m->sensor_reftype[s] == mjOBJ_GEOM) referenced[static_cast<std::size_t>(m->sensor_refid[s])] = true;
  }
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0) continue;
    if (m->geom_group[g] == 0) continue;
    if (m->geom_type[g] == mjGEOM_PLANE || m->geom_type[g] == mjGEOM_HFIELD) continue;
    if (m->geom_fluid[mjNFLUID * g] > 0) continue;
    if (referenced[static_cast<std::size_t>(g)] || !usedByName(m, mjOBJ_GEOM, g)) continue;
    names.insert(mj_id2name(m, mjOBJ_GEOM, g));
  }
  return names;
}

template <class T>
bool sameArray(const T* a, const T* b, int n) {
  return n == 0 || std::memcmp(a, b, sizeof(T) * static_cast<std::size_t>(n)) == 0;
}

bool sameName(const mjModel* a, const mjModel* b, int type, int id) {
  const char* na = mj_id2name(a, type, id);
  const char* nb = mj_id2name(b, type, id);
  return (!na && !nb) || (na && nb && std::strcmp(na, nb) == 0);
}

// Why `physics` (the full model minus `stripped` geoms) is not interchangeable
// with `full` for a pose copied between them, or "" when it is.
std::string splitMismatch(const mjModel* full, const mjModel* physics, std::size_t stripped) {
  const mjModel* a = full;
  const mjModel* b = physics;
  if (a->nq != b->nq || a->nv != b->nv || a->nu != b->nu || a->na != b->na || a->nbody != b->nbody ||
      a->njnt != b->njnt || a->nmocap != b->nmocap || a->ncam != b->ncam || a->nlight != b->nlight ||
      a->nsite != b->nsite || a->nsensor != b->nsensor || a->neq != b->neq || a->ntendon != b->ntendon ||
      a->nkey != b->nkey) {
    return "the models differ in size (bodies, joints, mocap, cameras, ...)";
  }
  if (static_cast<std::size_t>(a->ngeom - b->ngeom) != stripped) return "geoms other than the stripped ones differ";
  for (int i = 0; i < a->nbody; ++i) {
    if (!sameName(a, b, mjOBJ_BODY, i)) return "body order differs";
  }
  for (int i = 0; i < a->ncam; ++i) {
    if (!sameName(a, b, mjOBJ_CAMERA, i)) return "camera order differs";
  }
  if (!sameArray(a->body_parentid, b->body_parentid, a->nbody) || !sameArray(a->body_jntadr, b->body_jntadr, a->nbody) ||
      !sameArray(a->body_mocapid, b->body_mocapid, a->nbody) || !sameArray(a->cam_bodyid, b->cam_bodyid, a->ncam) ||
      !sameArray(a->qpos0, b->qpos0, a->nq)) {
    return "the kinematic tree differs";
  }
  if (!sameArray(a->body_mass, b->body_mass, a->nbody) || !sameArray(a->body_inertia, b->body_inertia, 3 * a->nbody) ||
      !sameArray(a->body_ipos, b->body_ipos, 3 * a->nbody) || !sameArray(a->body_iquat, b->body_iquat, 4 * a->nbody)) {
    return "masses or inertias differ (inertia taken from the stripped geoms: give bodies an <inertial>)";
  }
  if (std::memcmp(&a->opt, &b->opt, sizeof a->opt) != 0 || a->stat.meaninertia != b->stat.meaninertia) {
    return "solver options differ";
  }
  return "";
}

void fillTerrain(mjModel* m, const Terrain& terrain) {
  const int h = mj_name2id(m, mjOBJ_HFIELD, "terrain");
  if (h < 0) return;
  const int nrow = m->hfield_nrow[h];
  const int ncol = m->hfield_ncol[h];
  float* data = m->hfield_data + m->hfield_adr[h];
  if (terrain.flat()) {
    std::fill(data, data + nrow * ncol, 0.0f);
    return;
  }
  const auto& g = terrain.grid();
  const double scale = m->hfield_size[4 * h + 2];
  for (int i = 0; i < nrow * ncol; ++i) data[i] = static_cast<float>(g[static_cast<std::size_t>(i)] / scale);
}


// ---------------------------------------------------------------------------
// Contact pairs listed up front
//
// With its visual geoms gone, most of what the physics model's step still costs
// beyond a bare free body is MuJoCo's broad phase (covariance, mju_eig3, sweep
// and prune over bodies), run every step although the only possible contacts
// are carrier geom vs ground / terrain (docs/PERFORMANCE.md). Listing exactly
// those geom pairs (mjCOL_PAIR) skips it. It gives the same contacts, in the
// same order, with the same parameters, when (all checked here):
//   - every geom pair the dynamic filter passes (contype/conaffinity, weld,
//     parent) involves the world body: those body pairs are never pruned by the
//     broad phase, so dynamic mode tests them all, as the list does;
//   - the list follows dynamic mode's order (body pair, then geom ids);
//   - each pair's compiled condim, friction, solref, solimp, margin and gap are
//     bit-equal to what mj_collideGeoms (2.2.2) mixes from the two geoms;
//   - the model has no pairs or excludes of its own.

using NamePair = std::pair<std::string, std::string>;

bool filteredOut(const mjModel* m, int g1, int g2) {
  const int w1 = m->body_weldid[m->geom_bodyid[g1]];
  const int w2 = m->body_weldid[m->geom_bodyid[g2]];
  if (!(m->geom_contype[g1] & m->geom_conaffinity[g2]) && !(m->geom_contype[g2] & m->geom_conaffinity[g1])) return true;
  if (w1 == w2) return true;
  const bool filterparent = !(m->opt.disableflags & mjDSBL_FILTERPARENT) && w1 && w2;
  const int p1 = m->body_weldid[m->body_parentid[w1]];
  const int p2 = m->body_weldid[m->body_parentid[w2]];
  return filterparent && (w1 == p2 || w2 == p1);
}

// The geom pairs dynamic collision would test, in its order (body pair, then
// geom ids), by name; nullopt when a list cannot stand in for it. The geoms the
// physics model leaves out never pass the filter, so the full model answers
// for it (same bodies, same order of the remaining geoms).
std::optional<std::vector<NamePair>> worldContactPairs(const mjModel* m) {
  if (m->npair > 0 || m->nexclude > 0 || m->opt.collision != mjCOL_ALL) return std::nullopt;
  std::vector<NamePair> pairs;
  for (int b1 = 0; b1 < m->nbody; ++b1) {
    for (int b2 = b1 + 1; b2 < m->nbody; ++b2) {
      for (int g1 = m->body_geomadr[b1]; g1 < m->body_geomadr[b1] + m->body_geomnum[b1]; ++g1) {
        for (int g2 = m->body_geomadr[b2]; g2 < m->body_geomadr[b2] + m->body_geomnum[b2]; ++g2) {
          if (filteredOut(m, g1, g2)) continue;
          // Pairs of moving bodies are subject to the broad phase's pruning; a
          // static or mocap body (weld id 0: the net rule's target) is listed
          // too: pruning drops only pairs too far apart to touch, so the list
          // gives the same contacts (the net rule ends the flight at the first).
          if (b1 != 0 && m->body_weldid[b1] != 0 && m->body_weldid[b2] != 0) return std::nullopt;
          if (!usedByName(m, mjOBJ_GEOM, g1) || !usedByName(m, mjOBJ_GEOM, g2)) return std::nullopt;
          pairs.emplace_back(mj_id2name(m, mjOBJ_GEOM, g1), mj_id2name(m, mjOBJ_GEOM, g2));
        }
      }
    }
  }
  if (pairs.empty()) return std::nullopt;
  return pairs;
}

// Whether compiled pair `p` carries exactly the parameters mj_collideGeoms
// would mix at run time from geoms g1, g2 (engine_collision_driver.c, 2.2.2).
bool pairMatchesDynamicMix(const mjModel* m, int p, int g1, int g2) {
  int condim;
  mjtNum friction[5], solref[mjNREF], solimp[mjNIMP];
  if (m->geom_priority[g1] != m->geom_priority[g2]) {
    const int gp = m->geom_priority[g1] > m->geom_priority[g2] ? g1 : g2;
    condim = m->geom_condim[gp];
    for (int i = 0; i < 3; ++i) friction[2 * i] = m->geom_friction[3 * gp + i];
    for (int i = 0; i < mjNREF; ++i) solref[i] = m->geom_solref[mjNREF * gp + i];
    for (int i = 0; i < mjNIMP; ++i) solimp[i] = m->geom_solimp[mjNIMP * gp + i];
  } else {
    condim = std::max(m->geom_condim[g1], m->geom_condim[g2]);
    for (int i = 0; i < 3; ++i) friction[2 * i] = std::max(m->geom_friction[3 * g1 + i], m->geom_friction[3 * g2 + i]);
    const mjtNum s1 = m->geom_solmix[g1], s2 = m->geom_solmix[g2];
    mjtNum mix;
    if (s1 >= mjMINVAL && s2 >= mjMINVAL) mix = s1 / (s1 + s2);
    else if (s1 < mjMINVAL && s2 < mjMINVAL) mix = 0.5;
    else mix = s1 < mjMINVAL ? 0.0 : 1.0;
    for (int i = 0; i < mjNREF; ++i) {
      const mjtNum r1 = m->geom_solref[mjNREF * g1 + i], r2 = m->geom_solref[mjNREF * g2 + i];
      solref[i] = (m->geom_solref[mjNREF * g1] > 0 && m->geom_solref[mjNREF * g2] > 0) ? mix * r1 + (1 - mix) * r2
                                                                                     : std::min(r1, r2);
    }
    for (int i = 0; i < mjNIMP; ++i) {
      solimp[i] = m->geom_solimp[mjNIMP * g1 + i] * mix + m->geom_solimp[mjNIMP * g2 + i] * (1 - mix);
    }
  }
  friction[1] = friction[0];
  friction[3] = friction[4];
  const mjtNum margin = std::max(m->geom_margin[g1], m->geom_margin[g2]);
  const mjtNum gap = std::max(m->geom_gap[g1], m->geom_gap[g2]);
  return m->pair_dim[p] == condim && sameArray(m->pair_friction + 5 * p, friction, 5) &&
         sameArray(m->pair_solref + mjNREF * p, solref, mjNREF) &&
         sameArray(m->pair_solimp + mjNIMP * p, solimp, mjNIMP) && sameArray(m->pair_margin + p, &margin, 1) &&
         sameArray(m->pair_gap + p, &gap, 1);
}

// Whether `m` lists exactly `pairs`, each as dynamic collision would make it.
bool listsPairsAsDynamic(const mjModel* m, const std::vector<NamePair>& pairs) {
  if (m->npair != static_cast<int>(pairs.size())) return false;
  for (int p = 0; p < m->npair; ++p) {
    const auto& [n1, n2] = pairs[static_cast<std::size_t>(p)];
    const int g1 = mj_name2id(m, mjOBJ_GEOM, n1.c_str());
    const int g2 = mj_name2id(m, mjOBJ_GEOM, n2.c_str());
    if (m->pair_geom1[p] != g1 || m->pair_geom2[p] != g2 || !pairMatchesDynamicMix(m, p, g1, g2)) return false;
  }
  return true;
}

// `text` with the pairs appended as a <contact> section of its main file.
std::optional<MjcfText> withContactPairs(MjcfText text, const std::vector<NamePair>& pairs) {
  const std::string main = lower(baseName(text.load_name));
  for (auto& [name, xml] : text.files) {
    if (lower(name) != main) continue;
    const std::size_t end = xml.rfind("</mujoco>");
    if (end == std::string::npos) return std::nullopt;
    std::string block = "  <contact>  <!-- added by rmpcatch: the physics model's only possible contacts -->\n";
    for (const auto& [g1, g2] : pairs) block += "    <pair geom1=\"" + g1 + "\" geom2=\"" + g2 + "\"/>\n";
    block += "  </contact>\n";
    xml.insert(end, block);
    return text;
  }
  return std::nullopt;
}

}  // namespace

std::string sceneKey(const WorldParams& p) {
  const TerrainParams& t = p.terrain;
  std::string k;
  k += "scene=" + p.scene + "\n";
  k += "model_file=" + p.model_file + "\n";
  k += "terrain=" + t.type + " " + exact(t.peak_height_m) + " " + exact(t.sigma_m) + " " + exact(t.center_x_m) + " " +
       exact(t.center_y_m) + " " + exact(t.half_size_m) + " " + std::to_string(t.grid_points) + "\n";
  k += "timestep_s=" + exact(p.timestep_s) + "\n";
  k += "camera_fovy_deg=" + exact(p.camera_fovy_deg) + "\n";
  k += "offscreen_px=" + std::to_string(p.offscreen_width_px) + "x" + std::to_string(p.offscreen_height_px) + "\n";
  k += std::string("separate_render_model=") + (p.separate_render_model ? "1" : "0") + "\n";
  if (p.target_collision) k += "target_collision=1\n";
  if (!p.decoys.empty()) {  // absent when off: keys of older scenes unchanged
    k += "decoys=";
    for (DecoyLook look : p.decoys) k += std::string(decoyLookName(look)) + " ";
    k += "\n";
  }
  return k;
}

CompiledScene::CompiledScene(const WorldParams& params) : key_(sceneKey(params)), terrain_(params.terrain) {
  installMujocoHandlers();
  try {
    compile(params);
  } catch (...) {
    if (physics_ && physics_ != render_) mj_deleteModel(physics_);
    if (render_) mj_deleteModel(render_);
    throw;
  }
}

CompiledScene::~CompiledScene() {
  if (physics_ != render_) mj_deleteModel(physics_);
  mj_deleteModel(render_);
}

void CompiledScene::compile(const WorldParams& params) {
  const bool user = !params.model_file.empty();
  const std::string what = user ? params.model_file : "scene " + params.scene;

  std::optional<MjcfText> text;
  if (user) {
    char err[1000] = "";
    render_ = mj_loadXML(params.model_file.c_str(), nullptr, err, sizeof err);
    if (!render_) throw ModelError(params.model_file + ": MJCF error: " + mujocoMessageLine(err));
  } else {
    text = embeddedText(params, terrain_);
    render_ = compileText(*text, "models/" + text->load_name);
  }
  physics_ = render_;

  if (!params.separate_render_model) {
    why_not_split_ = "separate_render_model is off";
  } else if (const std::set<std::string> strip = strippableGeoms(render_); strip.empty()) {
    why_not_split_ = "no geom to leave out";
  } else if (user && !(text = fileText(params.model_file, &why_not_split_))) {
    // why_not_split_ says what failed: one model serves both.
  } else {
    std::set<std::string> removed;
    for (auto& [name, xml] : text->files) xml = removeGeoms(xml, strip, &removed);
    const auto pairs = worldContactPairs(render_);
    const auto listed = pairs ? withContactPairs(*text, *pairs) : std::nullopt;
    std::string mismatch;
    try {
      bool pairs_ok = false;
      if (listed) {
        try {
          physics_ = compileText(*listed, what + " (physics model)");
          pairs_ok = listsPairsAsDynamic(physics_, *pairs);
        } catch (const ModelError&) {
          physics_ = render_;
        }
      }
      if (!pairs_ok) {  // dynamic collision then, compiled again without the list
        if (physics_ != render_) mj_deleteModel(physics_);
        physics_ = render_;  // until the compilation below succeeds
        physics_ = compileText(*text, what + " (physics model)");
      }
      mismatch = splitMismatch(render_, physics_, removed.size());
      if (pairs_ok) physics_->opt.collision = mjCOL_PAIR;  // after the comparison of options
    } catch (const ModelError& e) {
      mismatch = e.what();
    }
    if (!mismatch.empty()) {
      if (physics_ != render_) mj_deleteModel(physics_);
      physics_ = render_;
      // Our own scenes must split: a failure there is a modelling mistake to fix.
      if (!user) throw ModelError(what + ": physics model without visual geoms: " + mismatch);
      why_not_split_ = mismatch;
    } else {
      // Statistics other than meaninertia (checked equal) are never read by the
      // physics; mjr_makeContext reads extent, and the renderer may be made from
      // either model (see render::Renderer::bind).
      physics_->stat = render_->stat;
    }
  }

  findIds(what);
  configure(render_, params);
  if (split()) configure(physics_, params);
  extractVehicle();
  extractNet();
  if (params.target_collision) {
    bool touchable = false;
    const int tb = ids_.target_body;
    for (int g = physics_->body_geomadr[tb]; g < physics_->body_geomadr[tb] + physics_->body_geomnum[tb]; ++g) {
      touchable = touchable || physics_->geom_contype[g] != 0 || physics_->geom_conaffinity[g] != 0;
    }
    if (!touchable) throw ModelError(what + ": outcome.catch_rule net (the default outside planner.profile thesis) needs a "
                                         "colliding geom on body 'target' (contype or conaffinity not 0); add one or "
                                         "set outcome.catch_rule: box");
  }
}

void CompiledScene::extractNet() {
  // Rim capsules: each end point pos ± R(quat) (0, 0, half length), in the carrier frame.
  const mjModel* m = render_;
  net_ = NetRing{};
  double z_sum = 0.0;
  int n = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (!name || std::strncmp(name, "net_rim", 7) != 0 || m->geom_bodyid[g] != ids_.carrier_body) continue;
    if (m->geom_type[g] != mjGEOM_CAPSULE) continue;
    const mjtNum* q = m->geom_quat + 4 * g;
    const Quat quat(q[0], q[1], q[2], q[3]);
    const Vec3 axis = quat * Vec3(0, 0, m->geom_size[3 * g + 1]);
    const Vec3 pos(m->geom_pos[3 * g], m->geom_pos[3 * g + 1], m->geom_pos[3 * g + 2]);
    for (const Vec3& e : {Vec3(pos + axis), Vec3(pos - axis)}) {
      net_.radius_m = std::max(net_.radius_m, e.head<2>().norm());
      z_sum += e.z();
      ++n;
    }
  }
  if (n > 0) {
    net_.present = true;
    net_.height_m = z_sum / n;
  }
}

void CompiledScene::configure(mjModel* m, const WorldParams& params) const {
  m->opt.timestep = params.timestep_s;
  m->cam_fovy[ids_.up_camera] = params.camera_fovy_deg;
  m->vis.global.offwidth = std::max(m->vis.global.offwidth, params.offscreen_width_px);
  m->vis.global.offheight = std::max(m->vis.global.offheight, params.offscreen_height_px);
  fillTerrain(m, terrain_);
}

void CompiledScene::findIds(const std::string& what) {
  const mjModel* m = physics_;
  SceneIds& ids = ids_;
  ids.carrier_body = mj_name2id(m, mjOBJ_BODY, "carrier");
  ids.target_body = mj_name2id(m, mjOBJ_BODY, "target");
  ids.up_camera = mj_name2id(m, mjOBJ_CAMERA, "up_camera");
  if (ids.carrier_body < 0) throw ModelError(what + ": model has no body named 'carrier'");
  if (ids.target_body < 0 || m->body_mocapid[ids.target_body] < 0) {
    throw ModelError(what + ": model has no mocap body named 'target'");
  }
  if (ids.up_camera < 0) throw ModelError(what + ": model has no camera named 'up_camera'");
  // The render layer uses these ids in the render model too.
  if (mj_name2id(render_, mjOBJ_BODY, "carrier") != ids.carrier_body ||
      mj_name2id(render_, mjOBJ_BODY, "target") != ids.target_body ||
      mj_name2id(render_, mjOBJ_CAMERA, "up_camera") != ids.up_camera) {
    throw ModelError(what + ": physics and render model disagree on carrier, target or up_camera ids");
  }
  ids.target_mocap = m->body_mocapid[ids.target_body];
  ids.decoy_mocap.clear();
  for (int i = 0;; ++i) {
    const int b = mj_name2id(m, mjOBJ_BODY, ("decoy" + std::to_string(i)).c_str());
    if (b < 0 || m->body_mocapid[b] < 0) break;
    ids.decoy_mocap.push_back(m->body_mocapid[b]);
  }
  const int jnt = m->body_jntadr[ids.carrier_body];
  if (jnt < 0 || m->jnt_type[jnt] != mjJNT_FREE) throw ModelError(what + ": body 'carrier' needs a free joint");
  ids.carrier_qpos_adr = m->jnt_qposadr[jnt];
  ids.carrier_qvel_adr = m->jnt_dofadr[jnt];
  for (int k = 0; k < kNumRotors; ++k) {
    const std::string name = "thrust" + std::to_string(k);
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
    if (a < 0 || m->actuator_trntype[a] != mjTRN_SITE) {
      throw ModelError(what + ": needs a site actuator named '" + name + "'");
    }
    if (m->site_bodyid[m->actuator_trnid[2 * a]] != ids.carrier_body) {
      throw ModelError(what + ": rotor site of " + name + " is not on 'carrier'");
    }
    ids.rotor_actuators[static_cast<std::size_t>(k)] = a;
  }
}

void CompiledScene::extractVehicle() {
  const mjModel* m = physics_;
  const int b = ids_.carrier_body;
  vehicle_ = VehicleParams{};
  vehicle_.mass_kg = m->body_subtreemass[b];
  vehicle_.gravity_mps2 = -m->opt.gravity[2];
  // A single rigid body; its principal axes are taken to be the body axes.
  vehicle_.inertia_body = Vec3(m->body_inertia[3 * b], m->body_inertia[3 * b + 1], m->body_inertia[3 * b + 2]).asDiagonal();
  for (int a : ids_.rotor_actuators) {
    const int site = m->actuator_trnid[2 * a];
    const mjtNum* gear = m->actuator_gear + 6 * a;
    Rotor r;
    r.position_body = Vec3(m->site_pos[3 * site], m->site_pos[3 * site + 1], m->site_pos[3 * site + 2]);
    r.spin = gear[5] >= 0 ? 1.0 : -1.0;
    vehicle_.rotors.push_back(r);
    vehicle_.yaw_moment_coeff_m = std::fabs(gear[5] / gear[2]);
    vehicle_.rotor_thrust_min_n = m->actuator_ctrlrange[2 * a];
    vehicle_.rotor_thrust_max_n = m->actuator_ctrlrange[2 * a + 1];
  }
}

SceneCache::SceneCache(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {}

std::shared_ptr<const CompiledScene> SceneCache::get(const WorldParams& params) {
  const std::string key = sceneKey(params);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = scenes_.begin(); it != scenes_.end(); ++it) {
      if (it->first == key) {
        scenes_.splice(scenes_.begin(), scenes_, it);
        return scenes_.front().second;
      }
    }
  }
  // Compiled without the lock: other workers keep flying scenes already cached.
  auto scene = std::make_shared<const CompiledScene>(params);
  std::lock_guard<std::mutex> lock(mutex_);
  ++compilations_;
  for (const auto& [k, s] : scenes_) {
    if (k == key) return s;  // another worker compiled it meanwhile: one copy for all
  }
  scenes_.emplace_front(key, scene);
  if (scenes_.size() > capacity_) scenes_.pop_back();
  return scene;
}

std::size_t SceneCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return scenes_.size();
}

std::size_t SceneCache::compilations() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return compilations_;
}

}  // namespace rmpcatch::sim
