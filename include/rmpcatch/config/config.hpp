#pragma once
// The one configuration loader. A configuration is a YAML tree: the embedded
// defaults (config/*.yaml, each file one top-level section) overlaid with a
// scenario file and then with --set overrides. The defaults are the schema: a
// key that is not in them is an error, and every typed read checks its range.
// Errors are one line naming the file, the dotted key and the allowed range.
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "rmpcatch/common/range.hpp"
#include "rmpcatch/common/types.hpp"

namespace rmpcatch::config {

/// Bad input (file, YAML, key, type or range). `what()` is one line.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where each leaf of a merged tree came from (dotted key → file name).
using Origins = std::map<std::string, std::string>;

/// A view of one map in the merged configuration, with typed, range-checked reads.
/// Every typed read also records the value, in its declared type, at its dotted
/// key in the configuration's resolved record (Config::resolved), when it has one.
class ConfigNode {
 public:
  ConfigNode(YAML::Node node, std::string path, std::shared_ptr<const Origins> origins,
             std::shared_ptr<nlohmann::json> record = nullptr);

  const YAML::Node& yaml() const { return node_; }
  const std::string& path() const { return path_; }
  bool has(const std::string& key) const;

  ConfigNode child(const std::string& key) const;  ///< a required sub-map
  double getDouble(const std::string& key, Range r = Range::any()) const;
  int getInt(const std::string& key, Range r = Range::any()) const;
  std::uint64_t getUint64(const std::string& key) const;
  bool getBool(const std::string& key) const;
  std::string getString(const std::string& key) const;
  /// A string that must be one of `allowed`.
  std::string getEnum(const std::string& key, const std::vector<std::string>& allowed) const;
  std::vector<double> getDoubles(const std::string& key, Range r = Range::any(),
                                 std::size_t min_count = 0, std::size_t max_count = SIZE_MAX) const;
  /// A list of sub-maps (e.g. waypoints); their own keys are checked by the caller.
  std::vector<ConfigNode> getList(const std::string& key) const;
  /// Three numbers [x, y, z].
  Vec3 getVec3(const std::string& key, Range r = Range::any()) const;
  /// A list of [x, y, z] (errors name the entry, e.g. carrier.waypoints[2][1]).
  std::vector<Vec3> getVec3List(const std::string& key, Range r = Range::any()) const;
  /// The first of `candidates` (paths for the file `key` names) that is a
  /// regular file, normalised; else a ConfigError on `key` listing them all as
  /// "WHAT not found (tried A, B, ...)".
  std::string firstFile(const std::string& key, const std::vector<std::string>& candidates,
                        const std::string& what) const;
  /// Fails on the first key of this map that is not in `allowed`.
  void checkKeys(const std::vector<std::string>& allowed) const;

  /// Records `value` at `key` in the resolved record (what was used: a loader
  /// that resolves an `auto` records the concrete value here).
  void record(const std::string& key, nlohmann::json value) const;

  /// A ConfigError "FILE: KEY: MESSAGE" for `key` of this node.
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  std::string keyPath(const std::string& key) const;
  std::string fileOf(const std::string& key) const;

 private:
  YAML::Node required(const std::string& key) const;
  nlohmann::json* slot(const std::string& key) const;  ///< the record's entry for `key` (created), or null
  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const Origins> origins_;
  std::shared_ptr<nlohmann::json> record_;
};

/// One key of a rule across keys: the node it is read from and its name there.
struct KeyRef {
  KeyRef(const ConfigNode& n, std::string k) : node(&n), key(std::move(k)) {}
  const ConfigNode* node;
  std::string key;
};

/// A name that can be a folder and a CSV field: 1 to 100 characters of
/// [A-Za-z0-9._+-], not "." or ".." (scenario.name, campaign and cell names).
bool isValidName(const std::string& name);
/// `s` quoted for a one-line message: at most 40 characters, bytes outside
/// printable ASCII as \xNN.
std::string quoteForMessage(const std::string& s);

/// True for the origin of an embedded default ("<defaults>", "config/NAME.yaml").
bool isDefaultOrigin(const std::string& origin);

/// A ConfigError for a rule across keys. `message` is about keys[0] (e.g. "must
/// be >= target.distance_min_m (3)"). The error names the key(s) the user set
/// (origin not an embedded default) with their files, in the order given; keys[0]
/// when none was set. When keys[0] is not the only one named, the message is
/// prefixed by keys[0]'s dotted name, so the line still reads:
///   "my.yaml: sim.timestep_s: sim.log_rate_hz must divide the physics rate ..."
///   "my.yaml: sim.timestep_s and --set: sim.log_rate_hz: sim.log_rate_hz must ..."
[[noreturn]] void failAcross(std::initializer_list<KeyRef> keys, const std::string& message);

/// The rule "max >= min" across two keys, written once: unless max >= min,
/// failAcross({max_key, min_key}) with "must be >= MIN (min NOTE), got max",
/// MIN being `min_name` or, when empty, min_key's dotted path; with `values`
/// false just "must be >= MIN". `max` and `min` are the values compared (in
/// the struct's units; the message shows them as given).
void requireAtLeast(const KeyRef& max_key, double max, const KeyRef& min_key, double min,
                    const std::string& min_name = {}, const std::string& note = {}, bool values = true);

/// Limits of every YAML input (a file, a campaign, a --set value), checked by a
/// streaming pass before a node tree is built (yaml-cpp's tree costs ~1 KB per
/// node: a few MB of list would be GBs). docs/CONFIG.md#limits.
inline constexpr std::size_t kMaxYamlBytes = std::size_t{16} << 20;  ///< 16 MiB of text per input
inline constexpr std::size_t kMaxYamlNodes = 100000;                 ///< scalars + lists + maps (aliases expanded)
inline constexpr std::size_t kMaxYamlEntries = 10000;                ///< entries of one list or map
inline constexpr std::size_t kMaxYamlDepth = 32;                     ///< nested lists/maps

/// Parses YAML text; a syntax error is a one-line ConfigError naming `origin`,
/// the line and the column. Input beyond the limits above, a key given twice in
/// one map and a second document ('---') are ConfigErrors naming the line.
YAML::Node parseYaml(const std::string& text, const std::string& origin);
/// The whole content of a regular file. Anything else is a one-line ConfigError:
/// "FILE: not a file (a directory)" (or a FIFO, a device, ...; never read, so a
/// FIFO does not block), "FILE: cannot open file (REASON)", "FILE: cannot read file (REASON)".
std::string readConfigFile(const std::string& file);

/// A whole configuration: the merged tree plus where every leaf came from.
class Config {
 public:
  /// The embedded defaults (every config/*.yaml compiled into the binary).
  static Config defaults();
  /// Overlay a YAML file. Keys must exist in the tree already (else ConfigError).
  void overlayFile(const std::string& file);
  /// Overlay YAML text as if read from `origin` (tests, embedded scenarios).
  void overlayText(const std::string& text, const std::string& origin);
  /// Overlay one "dotted.key=value" (value parsed as YAML) from the command line.
  void overlaySet(const std::string& assignment);
  /// Overlay `value` at a dotted key ("target.speed_mps"), as if read from `origin`.
  void overlayKey(const std::string& dotted_key, const YAML::Node& value, const std::string& origin);

  ConfigNode root() const;
  ConfigNode section(const std::string& name) const { return root().child(name); }
  /// Deep copy (the YAML tree is shared by reference otherwise).
  Config clone() const;
  /// This configuration with a fresh, empty resolved record and nothing
  /// copied: what clone() gives, for a caller that hands its configuration
  /// over (loadScenario(Config&&)) and keeps no other handle to it.
  Config withFreshRecord() &&;
  /// A configuration that starts as this one without copying its tree: the
  /// two share every node, and an overlay on either (from then on) copies only
  /// the maps it changes, so neither sees the other's later overlays. The
  /// same tree, origins and dump as clone(), at the cost of the overlaid maps
  /// instead of the whole tree (a campaign derives one per cell). Configurations
  /// derived from one another share a node store: overlay them from one thread.
  /// A copy (Config b = a) of a derived one shares its origins, not its later tree.
  Config derive();
  /// Whole trees copied so far in this process (clone() and defaults(), each
  /// one copy): what loading a campaign costs grows with it (tests count it).
  static std::size_t treeCopies();
  /// The tree as given (defaults + overlays, scalars as written).
  const YAML::Node& tree() const { return tree_; }
  /// The resolved record: every key a loader read through root(), in its declared
  /// type, with each `auto` replaced by what was used (empty before a load; a
  /// clone starts a fresh one).
  const nlohmann::json& resolved() const { return *record_; }
  std::string dump() const;  ///< the resolved configuration as YAML text

 private:
  void overlay(const YAML::Node& src, const std::string& origin);
  struct NodePool;  ///< where derived configurations make their new nodes (config.cpp)
  YAML::Node tree_;
  std::shared_ptr<NodePool> pool_;  ///< set once derived from or derived: overlays copy on write
  std::shared_ptr<Origins> origins_ = std::make_shared<Origins>();
  std::shared_ptr<nlohmann::json> record_ = std::make_shared<nlohmann::json>(nlohmann::json::object());
};

}  // namespace rmpcatch::config
