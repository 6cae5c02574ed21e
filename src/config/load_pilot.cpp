#include "rmpcatch/config/load_pilot.hpp"

#include <cctype>
#include <charconv>
#include <filesystem>
#include <stdexcept>

#include "rmpcatch/common/number_format.hpp"


namespace rmpcatch::config {

namespace {

// A section read from a configuration: the typed, range-checked reads of
// ConfigNode (the defaults in the tree are the pilot's own).
class ConfigSection : public flight::PilotSection {
 public:
  ConfigSection(ConfigNode node, bool chosen) : node_(std::move(node)), chosen_(chosen) {}
  double number(const std::string& key, double, Range allowed) const override { return node_.getDouble(key, allowed); }
  int integer(const std::string& key, int, Range allowed) const override { return node_.getInt(key, allowed); }
  bool flag(const std::string& key, bool) const override { return node_.getBool(key); }
  std::string text(const std::string& key, const std::string&) const override { return node_.getString(key); }
  bool chosen() const override { return chosen_; }
  std::string file(const std::string& key) const override {
    namespace fs = std::filesystem;
    const std::string p = node_.getString(key);
    std::vector<std::string> tried{p};
#ifdef RMPCATCH_SOURCE_DIR
    if (!p.empty() && !fs::path(p).is_absolute()) tried.push_back((fs::path(RMPCATCH_SOURCE_DIR) / p).string());
#endif
    return node_.firstFile(key, tried, "file");
  }
  [[noreturn]] void fail(const std::string& key, const std::string& message) const override { node_.fail(key, message); }

 private:
  ConfigNode node_;
  bool chosen_;
};

// The shortest text that reads back as `x`, with a ".0" on whole numbers (as
// config/*.yaml writes them): the tree, and so the campaign hash, of a section
// is the same as if it were written in a file.
std::string yamlNumber(double x) {
  std::string s = formatShortest(x);
  if (s.find_first_of(".eEni") == std::string::npos) s += ".0";
  return s;
}

// A section's defaults: every read returns the pilot's own default and writes
// it into `out`, in the order read.
class DefaultsSection : public flight::PilotSection {
 public:
  DefaultsSection(std::string path, YAML::Node out) : path_(std::move(path)), out_(std::move(out)) {}
  double number(const std::string& key, double fallback, Range allowed) const override {
    check(key, fallback, allowed);
    out_[key] = yamlNumber(fallback);
    return fallback;
  }
  int integer(const std::string& key, int fallback, Range allowed) const override {
    check(key, fallback, allowed);
    out_[key] = std::to_string(fallback);
    return fallback;
  }
  bool flag(const std::string& key, bool fallback) const override {
    out_[key] = fallback ? "true" : "false";
    return fallback;
  }
  std::string text(const std::string& key, const std::string& fallback) const override {
    out_[key] = fallback;
    return fallback;
  }
  bool chosen() const override { return false; }  // the defaults name no file to read
  std::string file(const std::string& key) const override {
    throw std::logic_error(path_ + "." + key + ": a pilot's loader read a file while its defaults were built");
  }
  [[noreturn]] void fail(const std::string& key, const std::string& message) const override {
    throw std::logic_error(path_ + "." + key + ": the pilot's own defaults break its rule: " + message);
  }

 private:
  void check(const std::string& key, double fallback, Range allowed) const {
    if (!allowed.contains(fallback)) {
      throw std::logic_error(path_ + "." + key + ": the pilot's own default " + yamlNumber(fallback) +
                             " is outside " + allowed.str());
    }
  }
  std::string path_;
  mutable YAML::Node out_;
};

// "module:Class": dotted Python identifiers on both sides of one colon.
bool isImportPath(const std::string& path) {
  const std::size_t colon = path.find(':');
  if (colon == std::string::npos || path.find(':', colon + 1) != std::string::npos) return false;
  auto dotted = [](const std::string& s) {
    if (s.empty() || s.front() == '.' || s.back() == '.' || s.find("..") != std::string::npos) return false;
    bool start = true;
    for (const char c : s) {
      const bool letter = std::isalpha(static_cast<unsigned char>(c)) || c == '_';
      const bool digit = std::isdigit(static_cast<unsigned char>(c));
      if (c == '.') {
        start = true;
      } else if (letter || (digit && !start)) {
        start = false;
      } else {
        return false;
      }
    }
    return true;
  };
  return dotted(path.substr(0, colon)) && dotted(path.substr(colon + 1));
}

}  // namespace

YAML::Node pilotSectionDefaults(const flight::PilotEntry& entry) {
  if (!entry.load) return YAML::Node();
  YAML::Node section(YAML::NodeType::Map);
  entry.load(DefaultsSection("pilot." + entry.kind, section));
  return section;
}

YAML::Node pilotSectionDefaults() {
  YAML::Node sections(YAML::NodeType::Map);
  for (const flight::PilotEntry& e : flight::pilotRegistry()) {
    if (e.load) sections[e.kind] = pilotSectionDefaults(e);
  }
  return sections;
}

flight::PilotParams loadPilotParams(const ConfigNode& pilot) {
  flight::PilotParams p;
  p.kind = pilot.getEnum("kind", flight::pilotKinds());
  p.python = pilot.getString("python");
  const bool python = p.kind == flight::kHostedPilotKind;
  if (python && p.python.empty()) {
    pilot.fail("kind", "python needs pilot.python, the pilot's import path module:Class (e.g. my_pilots:Chase)");
  }
  if (!python && !p.python.empty()) pilot.fail("python", "set only with pilot.kind python (pilot.kind is " + p.kind + ")");
  if (python && !isImportPath(p.python)) {
    pilot.fail("python", "'" + p.python + "' is not an import path module:Class (dotted names, e.g. my_pilots:Chase)");
  }
  for (const flight::PilotEntry& e : flight::pilotRegistry()) {
    if (e.load) p.settings[e.kind] = e.load(ConfigSection(pilot.child(e.kind), e.kind == p.kind));
  }
  return p;
}

}  // namespace rmpcatch::config
