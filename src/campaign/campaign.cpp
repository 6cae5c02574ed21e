// Campaign files: parsing, cell expansion (explicit cells x axis grid),
// validation of every cell's scenario, seeds and the campaign hash.
#include "rmpcatch/campaign/campaign.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/runner/flight.hpp"
#include "rmpcatch/flight/pilot.hpp"
#include "rmpcatch/sim/compiled_scene.hpp"
#include "rmpcatch/sim/world.hpp"

namespace fs = std::filesystem;

namespace rmpcatch::campaign {

using namespace rmpcatch::config;
using namespace rmpcatch::runner;

namespace {

const std::vector<std::string> kTopKeys = {"name",    "description", "scenario", "seed",  "seeds_per_cell",
                                           "common_seeds", "success", "set",      "axes",  "cells",
                                           "thesis",  "plots"};
const std::vector<std::string> kCellKeys = {"name",    "scenario", "set",   "seeds", "seed",
                                            "success", "thesis",   "group", "label"};
const std::vector<std::string> kThesisKeys = {"success", "pixel_error_px", "horizontal_error_m", "distance_m", "note"};
/// Figures of scripts/plots.py (docs/CAMPAIGNS.md); the first five default to every cell.
const std::vector<std::string> kFigures = {"pixel_error",    "horizontal_error", "distance",        "successes",
                                           "image_heatmap",  "altitude_modes",   "recover_u",       "recover_distance",
                                           "success_by_group", "success_surface"};
constexpr std::size_t kDefaultFigures = 5;

std::string joinList(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

bool validName(const std::string& s) { return isValidName(s); }  // the rule of scenario.name (config.hpp)

SuccessCriterion parseSuccess(const ConfigNode& n, const std::string& key) {
  const std::string s = n.getEnum(key, {"followed", "caught", "not_crashed", "landed"});
  if (s == "followed") return SuccessCriterion::kFollowed;
  if (s == "caught") return SuccessCriterion::kCaught;
  if (s == "landed") return SuccessCriterion::kLanded;
  return SuccessCriterion::kNotCrashed;
}

/// `set:` maps may nest ({detector: {kind: analytic}}) or use dotted keys
/// ({detector.kind: analytic}); both flatten to dotted leaves.
void flattenSets(const YAML::Node& n, const std::string& prefix, std::vector<std::pair<std::string, YAML::Node>>& out) {
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = prefix.empty() ? it->first.as<std::string>() : prefix + "." + it->first.as<std::string>();
    if (it->second.IsMap() && it->second.size() > 0) {
      flattenSets(it->second, k, out);
    } else {
      out.emplace_back(k, it->second);
    }
  }
}

/// Overlays one dotted key with a YAML value through the configuration's own
/// schema check (so errors name the key and the allowed keys).
void overlayDotted(Config& c, const std::string& key, const YAML::Node& value, const std::string& origin) {
  c.overlayKey(key, value, origin);
}

std::string yamlText(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "";
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// The pilot's modes not yet in `modes`, appended (results.csv's mode columns).
void addModes(const flight::Pilot& pilot, std::vector<std::string>& modes) {
  for (const std::string& m : pilot.modeNames()) {
    if (std::find(modes.begin(), modes.end(), m) == modes.end()) modes.push_back(m);
  }
}

// The resolved tree as unambiguous text for the campaign hash (scalars
// length-prefixed, maps in their order): the same information as
// Config::dump() at a fraction of the YAML emitter's cost.
void appendCanonical(const YAML::Node& n, std::string& out) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      out += '{';
      for (auto it = n.begin(); it != n.end(); ++it) {
        appendCanonical(it->first, out);
        appendCanonical(it->second, out);
      }
      out += '}';
      break;
    case YAML::NodeType::Sequence:
      out += '[';
      for (auto it = n.begin(); it != n.end(); ++it) appendCanonical(*it, out);
      out += ']';
      break;
    case YAML::NodeType::Scalar:
      out += std::to_string(n.Scalar().size());
      out += ':';
      out += n.Scalar();
      break;
    default:
      out += '~';  // null or undefined
  }
}

YAML::Node lookupDotted(const YAML::Node& tree, const std::string& key) {
  // Read through const nodes only: const operator[] never inserts a missing
  // key, so the tree is neither changed nor copied.
  YAML::Node cur = tree;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    const YAML::Node& here = cur;
    if (!here.IsMap()) return YAML::Node();
    YAML::Node next = here[part];
    if (!next.IsDefined()) return YAML::Node();
    if (dot == std::string::npos) return next;
    cur.reset(next);
    start = dot + 1;
  }
}

ThesisFigures parseThesis(const ConfigNode& parent, const std::string& key) {
  ThesisFigures t;
  const YAML::Node n = parent.yaml()[key];
  if (n.IsScalar()) {
    t.success = n.Scalar();
    return t;
  }
  if (!n.IsMap()) parent.fail(key, "must be a string like \"15/15\" or a map with keys " + joinList(kThesisKeys));
  const ConfigNode c = parent.child(key);
  c.checkKeys(kThesisKeys);
  if (c.has("success")) t.success = c.getString("success");
  if (c.has("pixel_error_px")) t.pixel_error_px = c.getString("pixel_error_px");
  if (c.has("horizontal_error_m")) t.horizontal_error_m = c.getString("horizontal_error_m");
  if (c.has("distance_m")) t.distance_m = c.getString("distance_m");
  if (c.has("note")) t.note = c.getString("note");
  return t;
}

/// A scenario path: absolute; else relative to the campaign file's folder, the
/// working directory or the repository, first that exists.
std::string resolveScenario(const ConfigNode& n, const std::string& key, const std::string& base_dir) {
  const std::string p = n.getString(key);
  if (p.empty()) return "";
  const fs::path path(p);
  std::vector<std::string> tried;
  if (path.is_absolute()) {
    tried.push_back(p);
  } else {
    tried.push_back((fs::path(base_dir) / path).string());
    tried.push_back(p);
#ifdef RMPCATCH_SOURCE_DIR
    tried.push_back((fs::path(RMPCATCH_SOURCE_DIR) / path).string());
#endif
  }
  return n.firstFile(key, tried, "scenario file");
}

struct Axis {
  std::string key;
  std::vector<YAML::Node> values;
  std::vector<std::string> labels;
};

std::vector<Axis> parseAxes(const ConfigNode& top) {
  std::vector<Axis> axes;
  if (!top.has("axes")) return axes;
  const YAML::Node an = top.yaml()["axes"];
  if (an.IsNull()) return axes;
  if (!an.IsMap()) top.fail("axes", "must be a map: scenario key → list of values (or {values, labels})");
  const ConfigNode ac = top.child("axes");
  for (auto it = an.begin(); it != an.end(); ++it) {
    Axis a;
    a.key = it->first.as<std::string>();
    YAML::Node vals = it->second;
    YAML::Node labels;
    bool has_labels = false;
    if (vals.IsMap()) {
      const ConfigNode vc = ac.child(a.key);
      vc.checkKeys({"values", "labels"});
      vals.reset(vc.yaml()["values"]);
      has_labels = vc.has("labels");
      if (has_labels) labels.reset(vc.yaml()["labels"]);
      if (!vc.has("values")) vc.fail("values", "missing key");
    }
    if (!vals.IsSequence() || vals.size() == 0) ac.fail(a.key, "must be a non-empty list of values");
    for (std::size_t i = 0; i < vals.size(); ++i) a.values.push_back(vals[i]);
    if (has_labels) {
      if (!labels.IsSequence() || labels.size() != vals.size()) {
        ac.fail(a.key + ".labels", "must be a list with one label per value (" + std::to_string(vals.size()) + ")");
      }
      for (std::size_t i = 0; i < labels.size(); ++i) a.labels.push_back(yamlText(labels[i]));
    } else {
      for (const auto& v : a.values) a.labels.push_back(yamlText(v));
    }
    for (const auto& l : a.labels) {
      if (!validName(l)) {
        ac.fail(a.key, "value '" + l + "' cannot name a cell (letters, digits, . _ + - only); give labels: [...]");
      }
    }
    axes.push_back(std::move(a));
  }
  return axes;
}

std::uint64_t fnv1a(const std::string& s, std::uint64_t h = 0xcbf29ce484222325ULL) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace

const char* successName(SuccessCriterion c) {
  switch (c) {
    case SuccessCriterion::kFollowed: return "followed";
    case SuccessCriterion::kCaught: return "caught";
    case SuccessCriterion::kNotCrashed: return "not_crashed";
    case SuccessCriterion::kLanded: return "landed";
  }
  return "?";
}

std::size_t CampaignInfo::flightCount() const {
  std::size_t n = 0;
  for (const auto& c : cells) n += static_cast<std::size_t>(c.flights);
  return n;
}

int CampaignInfo::cellIndex(const std::string& n) const {
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i].name == n) return static_cast<int>(i);
  }
  return -1;
}

std::uint64_t campaignFlightSeed(const CampaignInfo& c, int cell, int index) {
  const std::uint64_t seed = c.cells.at(static_cast<std::size_t>(cell)).seed.value_or(c.seed);
  if (c.common_seeds) return deriveSeed(seed, static_cast<std::uint64_t>(index));
  return deriveSeed(deriveSeed(seed, static_cast<std::uint64_t>(cell)), static_cast<std::uint64_t>(index));
}

std::vector<FlightRef> campaignFlights(const CampaignInfo& c) {
  std::vector<FlightRef> out;
  out.reserve(c.flightCount());
  std::uint64_t g = 0;
  for (std::size_t ci = 0; ci < c.cells.size(); ++ci) {
    for (int i = 0; i < c.cells[ci].flights; ++i) {
      out.push_back({static_cast<int>(ci), i, g++, campaignFlightSeed(c, static_cast<int>(ci), i)});
    }
  }
  return out;
}

Shard parseShard(const std::string& text) {
  Shard s;
  const auto slash = text.find('/');
  bool ok = slash != std::string::npos && slash > 0 && slash + 1 < text.size();
  if (ok) {
    try {
      std::size_t p1 = 0, p2 = 0;
      s.k = std::stoi(text.substr(0, slash), &p1);
      s.n = std::stoi(text.substr(slash + 1), &p2);
      ok = p1 == slash && p2 == text.size() - slash - 1 && s.n >= 1 && s.k >= 1 && s.k <= s.n;
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok) throw ConfigError("--shard: '" + text + "': expected K/N with 1 <= K <= N, e.g. 3/8");
  return s;
}

Campaign loadCampaign(const std::string& file, const std::vector<std::string>& sets) {
  return loadCampaignText(readConfigFile(file), file, fs::path(file).parent_path().string(), sets);
}

namespace {

// --- parsing: the campaign file's keys -------------------------------------------

/// A cell as the file lists it (or the one unnamed cell when it lists none),
/// before it is crossed with the axis grid.
struct ExplicitCell {
  std::string name, scenario, group, label;
  bool has_group = false, has_label = false;
  std::vector<std::pair<std::string, YAML::Node>> sets;
  int seeds = 0;
  std::optional<std::uint64_t> seed;  ///< the cell's own seed
  bool has_success = false;
  SuccessCriterion success = SuccessCriterion::kFollowed;
  ThesisFigures thesis;
  std::string where;
};

/// name, description, seed, common_seeds.
void parseHeader(const ConfigNode& top, const std::string& origin, CampaignInfo& info) {
  info.file = origin;
  info.name = top.has("name") ? top.getString("name") : fs::path(origin).stem().string();
  if (!validName(info.name)) top.fail("name", "must be 1 to 100 letters, digits, . _ + - (not . or ..)");
  if (top.has("description")) info.description = top.getString("description");
  info.seed = top.has("seed") ? top.getUint64("seed") : 1;
  info.common_seeds = top.has("common_seeds") && top.getBool("common_seeds");
}

std::vector<ExplicitCell> parseCells(const ConfigNode& top, const std::string& base_dir,
                                     const std::string& base_scenario, int seeds_per_cell) {
  std::vector<ExplicitCell> cells;
  if (!top.has("cells") || top.yaml()["cells"].IsNull()) {
    ExplicitCell e;
    e.scenario = base_scenario;
    e.seeds = seeds_per_cell;
    e.where = "campaign";
    cells.push_back(std::move(e));
    return cells;
  }
  for (const ConfigNode& cn : top.getList("cells")) {
    cn.checkKeys(kCellKeys);
    ExplicitCell e;
    e.where = cn.path();
    e.name = cn.getString("name");
    if (!validName(e.name)) cn.fail("name", "must be 1 to 100 letters, digits, . _ + - (not . or ..)");
    e.scenario = cn.has("scenario") ? resolveScenario(cn, "scenario", base_dir) : base_scenario;
    if (cn.has("set") && !cn.yaml()["set"].IsNull()) flattenSets(cn.child("set").yaml(), "", e.sets);
    e.seeds = cn.has("seeds") ? cn.getInt("seeds", Range::closed(1, 1e6)) : seeds_per_cell;
    if (cn.has("seed")) e.seed = cn.getUint64("seed");
    e.has_success = cn.has("success");
    if (e.has_success) e.success = parseSuccess(cn, "success");
    if (cn.has("thesis")) e.thesis = parseThesis(cn, "thesis");
    e.has_group = cn.has("group");
    if (e.has_group) e.group = cn.getString("group");
    e.has_label = cn.has("label");
    if (e.has_label) e.label = cn.getString("label");
    cells.push_back(std::move(e));
  }
  if (cells.empty()) top.fail("cells", "must list at least one cell (or be left out)");
  return cells;
}

/// Key columns of results.csv: every axis key, then every key an explicit cell sets.
std::vector<std::string> keyColumns(const std::vector<Axis>& axes, const std::vector<ExplicitCell>& cells) {
  std::vector<std::string> columns;
  auto add = [&columns](const std::string& k) {
    if (std::find(columns.begin(), columns.end(), k) == columns.end()) columns.push_back(k);
  };
  for (const auto& a : axes) add(a.key);
  for (const auto& e : cells) {
    for (const auto& s : e.sets) add(s.first);
  }
  return columns;
}

/// Thesis figures by cell name (after expansion, so grid cells can be named).
void parseThesisByCell(const ConfigNode& top, CampaignInfo& info) {
  if (!top.has("thesis") || top.yaml()["thesis"].IsNull()) return;
  const ConfigNode th = top.child("thesis");
  for (auto it = th.yaml().begin(); it != th.yaml().end(); ++it) {
    const std::string n = it->first.as<std::string>();
    const int ci = info.cellIndex(n);
    if (ci < 0) {
      std::vector<std::string> v;
      for (const auto& c : info.cells) v.push_back(c.name);
      th.fail(n, "no such cell (cells: " + joinList(v) + ")");
    }
    info.cells[static_cast<std::size_t>(ci)].thesis = parseThesis(th, n);
  }
}

/// Plots: figure → cell name patterns (fnmatch), "all" or [].
void parsePlots(const ConfigNode& top, CampaignInfo& info) {
  std::vector<std::string> all;
  for (const auto& c : info.cells) all.push_back(c.name);
  for (std::size_t f = 0; f < kDefaultFigures; ++f) info.plots[kFigures[f]] = all;
  if (!top.has("plots") || top.yaml()["plots"].IsNull()) return;
  const ConfigNode pl = top.child("plots");
  pl.checkKeys(kFigures);
  for (auto it = pl.yaml().begin(); it != pl.yaml().end(); ++it) {
    const std::string fig = it->first.as<std::string>();
    std::vector<std::string> pats;
    if (it->second.IsScalar() && it->second.Scalar() == "all") {
      pats = {"*"};
    } else if (it->second.IsSequence()) {
      for (std::size_t i = 0; i < it->second.size(); ++i) pats.push_back(yamlText(it->second[i]));
    } else {
      pl.fail(fig, "must be \"all\" or a list of cell names (patterns with * allowed; [] = none)");
    }
    std::vector<std::string> names;
    for (const auto& p : pats) {
      bool matched = false;
      for (const auto& c : info.cells) {
        if (fnmatch(p.c_str(), c.name.c_str(), 0) == 0) {
          matched = true;
          if (std::find(names.begin(), names.end(), c.name) == names.end()) names.push_back(c.name);
        }
      }
      if (!matched) pl.fail(fig, "'" + p + "' matches no cell");
    }
    info.plots[fig] = names;
  }
}

// --- grid expansion ----------------------------------------------------------------

/// Grid point `g` as one value index per axis (mixed radix, first axis slowest).
std::vector<std::size_t> gridPoint(const std::vector<Axis>& axes, std::size_t g) {
  std::vector<std::size_t> idx(axes.size());
  for (std::size_t a = axes.size(); a-- > 0;) {
    idx[a] = g % axes[a].values.size();
    g /= axes[a].values.size();
  }
  return idx;
}

/// The name, group, label, flights and figures of cell `e` at grid point `idx`.
CampaignCell namedCell(const ExplicitCell& e, const std::vector<Axis>& axes, const std::vector<std::size_t>& idx,
                       const CampaignInfo& info, const std::string& origin) {
  CampaignCell cell;
  std::vector<std::string> labels;
  for (std::size_t a = 0; a < axes.size(); ++a) labels.push_back(axes[a].labels[idx[a]]);
  std::string grid_name;
  for (const auto& l : labels) grid_name += (grid_name.empty() ? "" : "_") + l;
  cell.name = e.name.empty() ? grid_name : (grid_name.empty() ? e.name : e.name + "_" + grid_name);
  if (cell.name.empty()) cell.name = info.name;
  if (info.cellIndex(cell.name) >= 0) {
    throw ConfigError(origin + ": " + e.where + ": cell name '" + cell.name + "' is used twice");
  }
  if (axes.empty()) {
    cell.group = e.has_group ? e.group : "";
    cell.label = e.has_label ? e.label : cell.name;
  } else {
    std::string grp = e.name;
    for (std::size_t a = 0; a + 1 < axes.size(); ++a) grp += (grp.empty() ? "" : "_") + labels[a];
    cell.group = e.has_group ? e.group : grp;
    cell.label = e.has_label ? e.label : labels.back();
  }
  cell.flights = e.seeds;
  cell.seed = e.seed;
  cell.thesis = e.thesis;
  cell.scenario_file = e.scenario;
  return cell;
}

/// What the campaign file says every cell shares.
struct CampaignCommon {
  std::string origin;
  std::vector<std::pair<std::string, YAML::Node>> sets;  ///< the campaign's `set`
  bool has_success = false;
  SuccessCriterion success = SuccessCriterion::kFollowed;
};

/// What every cell of one scenario file starts from: defaults → the scenario
/// file → the campaign's set, built once per scenario file (when its first
/// cell needs it, so errors come in the order they always did) and derived per
/// cell (Config::derive: the cells share what they do not change).
class CellBases {
 public:
  explicit CellBases(const CampaignCommon& common) : common_(common) {}
  Config copyFor(const std::string& scenario) {
    auto it = bases_.find(scenario);
    if (it == bases_.end()) {
      Config cfg = Config::defaults();
      if (!scenario.empty()) cfg.overlayFile(scenario);
      for (const auto& s : common_.sets) overlayDotted(cfg, s.first, s.second, common_.origin + ": set");
      it = bases_.emplace(scenario, std::move(cfg)).first;
    }
    return it->second.derive();  // shares the base's tree: the cell's overlays copy what they change
  }

 private:
  const CampaignCommon& common_;
  std::map<std::string, Config> bases_;
};

/// A cell's configuration: defaults → base scenario → campaign set → cell set
/// → axis values → --set.
Config cellConfig(const ExplicitCell& e, const std::vector<Axis>& axes, const std::vector<std::size_t>& idx,
                  const CampaignCommon& common, const std::vector<std::string>& sets, const std::string& where,
                  CellBases& bases) {
  Config cfg = bases.copyFor(e.scenario);
  for (const auto& s : e.sets) overlayDotted(cfg, s.first, s.second, where + ": set");
  for (std::size_t a = 0; a < axes.size(); ++a) overlayDotted(cfg, axes[a].key, axes[a].values[idx[a]], common.origin + ": axes");
  for (const auto& s : sets) cfg.overlaySet(s);
  return cfg;
}

// --- validation --------------------------------------------------------------------

/// Compiles the cell's model before anything flies (each distinct one once),
/// into `scenes`: the campaign's workers start with them.
void checkCellModel(const ScenarioParams& sp, const std::string& where, std::set<std::string>& checked_models,
                    sim::SceneCache& scenes) {
  if (!checked_models.insert(modelKey(sp)).second) return;
  try {
    checkModel(sp, scenes);
  } catch (const sim::ModelError& e) {
    throw ConfigError(where + ": " + e.what());
  }
}

/// The cell's success criterion (its own or the campaign's), checked against
/// its pilot; the pilot's modes join the campaign's mode columns.
void checkCellSuccess(const ExplicitCell& e, const CampaignCommon& common, const ScenarioParams& sp,
                      const std::string& where, CampaignCell& cell, CampaignInfo& info) {
  if (e.has_success) {
    cell.success = e.success;
  } else if (common.has_success) {
    cell.success = common.success;
  } else {
    throw ConfigError(common.origin + ": success: missing key (one of followed, caught, not_crashed, landed; or per cell)");
  }
  std::unique_ptr<flight::Pilot> pilot;
  try {
    pilot = flight::makePilot(sp);
  } catch (const flight::ParamError& e) {  // e.g. the learned pilot at another rate than its policy's
    throw ConfigError(where + ": " + e.key() + ": " + e.what());
  } catch (const std::invalid_argument& e) {  // e.g. a Python pilot outside Python
    throw ConfigError(where + ": " + e.what());
  } catch (const ConfigError& e) {  // e.g. a Python pilot's bad import path
    throw ConfigError(where + ": " + e.what());
  }
  addModes(*pilot, info.modes);
  if (sp.mission.start_on_pad) info.engagement_columns = true;
  const bool planner = pilot->usesCamera();  // the catch rule needs a target-seeking pilot
  if (cell.success == SuccessCriterion::kCaught && !(planner && sp.catch_enabled)) {
    throw ConfigError(where + ": success: 'caught' needs a pilot that flies on the camera (pilot.kind rmp or "
                      "pursuit) and planner.switches.catching_enabled true");
  }
  if (cell.success == SuccessCriterion::kLanded && !(sp.mission.start_on_pad && sp.mission.return_home)) {
    throw ConfigError(where + ": success: 'landed' needs carrier.start: pad and mission.return: true");
  }
  if (cell.success == SuccessCriterion::kFollowed && planner && sp.catch_enabled) {
    throw ConfigError(where + ": success: 'followed' needs planner.switches.catching_enabled false "
                      "(with catching on the time limit ends as timeout)");
  }
}

// --- hashing -----------------------------------------------------------------------

/// What the campaign hash covers of a cell: name, flights, criterion and its
/// whole configuration tree (canonical text).
void hashCell(const CampaignCell& cell, const Config& cfg, std::string& hash_text) {
  hash_text += cell.name + ";" + std::to_string(cell.flights) + ";" + successName(cell.success);
  if (cell.seed) hash_text += ";seed=" + std::to_string(*cell.seed);  // absent: the text as before
  hash_text += "\n";
  appendCanonical(cfg.tree(), hash_text);
  hash_text += '\n';
}

std::string hashHex(const std::string& hash_text) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a(hash_text)));
  return buf;
}

}  // namespace

Campaign loadCampaignText(const std::string& text, const std::string& origin, const std::string& base_dir,
                          const std::vector<std::string>& sets) {
  const YAML::Node doc = parseYaml(text, origin);
  if (!doc.IsMap()) throw ConfigError(origin + ": a campaign file must be a map (keys: " + joinList(kTopKeys) + ")");
  auto origins = std::make_shared<Origins>();
  (*origins)[""] = origin;
  const ConfigNode top(doc, "", origins);
  top.checkKeys(kTopKeys);

  Campaign camp;
  CampaignInfo& info = camp.info;
  parseHeader(top, origin, info);
  const int seeds_per_cell = top.has("seeds_per_cell") ? top.getInt("seeds_per_cell", Range::closed(1, 1e6)) : 1;
  CampaignCommon common;
  common.origin = origin;
  common.has_success = top.has("success");
  if (common.has_success) common.success = parseSuccess(top, "success");
  const std::string base_scenario = top.has("scenario") ? resolveScenario(top, "scenario", base_dir) : "";
  if (top.has("set") && !top.yaml()["set"].IsNull()) flattenSets(top.child("set").yaml(), "", common.sets);
  const std::vector<Axis> axes = parseAxes(top);
  // Explicit cells (or one unnamed cell when there are none), each crossed
  // with every point of the axis grid.
  const std::vector<ExplicitCell> explicit_cells = parseCells(top, base_dir, base_scenario, seeds_per_cell);
  info.key_columns = keyColumns(axes, explicit_cells);
  std::size_t grid_points = 1;
  for (const auto& a : axes) grid_points *= a.values.size();

  std::set<std::string> checked_models;
  camp.scenes = std::make_shared<sim::SceneCache>(kCampaignScenes);
  CellBases bases(common);
  std::string hash_text = "seed=" + std::to_string(info.seed) + ";common=" + std::to_string(info.common_seeds) + "\n";
  for (const ExplicitCell& e : explicit_cells) {
    for (std::size_t g = 0; g < grid_points; ++g) {
      const std::vector<std::size_t> idx = gridPoint(axes, g);
      CampaignCell cell = namedCell(e, axes, idx, info, origin);
      const std::string where = origin + " (cell " + cell.name + ")";
      ScenarioParams sp = loadScenario(cellConfig(e, axes, idx, common, sets, where, bases));
      checkCellModel(sp, where, checked_models, *camp.scenes);
      checkCellSuccess(e, common, sp, where, cell, info);
      const Config& cfg = sp.config;  // the cell's configuration tree, as built
      for (const auto& k : info.key_columns) cell.key_values.push_back(yamlText(lookupDotted(cfg.tree(), k)));
      cell.image_width_px = sp.perception.intrinsics.width_px;
      cell.image_height_px = sp.perception.intrinsics.height_px;
      cell.duration_s = sp.duration_s;
      hashCell(cell, cfg, hash_text);
      info.cells.push_back(std::move(cell));
      camp.scenarios.push_back(std::move(sp));  // after its last use as `cfg`
    }
  }
  parseThesisByCell(top, info);
  parsePlots(top, info);
  info.hash = hashHex(hash_text);
  return camp;
}

}  // namespace rmpcatch::campaign
