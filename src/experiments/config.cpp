#include "rmpcatch/experiments/config.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <mutex>
#include <sstream>

#include "rmpcatch/common/resources.hpp"
#include "rmpcatch/experiments/output.hpp"

namespace rmpcatch::experiments {

namespace {

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

const char* typeName(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Null: return "null";
    default: return "undefined";
  }
}

// Parses a YAML scalar strictly as a number (yaml-cpp's as<double> accepts
// "1.5abc" in some versions; we do not).
bool parseDouble(const std::string& s, double& out) {
  if (s.empty()) return false;
  std::istringstream is(s);
  is.imbue(std::locale::classic());
  is >> out;
  if (is.fail()) {
    if (s == ".inf" || s == "inf") { out = INFINITY; return true; }
    if (s == "-.inf" || s == "-inf") { out = -INFINITY; return true; }
    return false;
  }
  is >> std::ws;
  return is.eof();
}

}  // namespace

ConfigNode::ConfigNode(YAML::Node node, std::string path, std::shared_ptr<const Origins> origins)
    : node_(std::move(node)), path_(std::move(path)), origins_(std::move(origins)) {}

std::string ConfigNode::keyPath(const std::string& key) const { return join(path_, key); }

std::string ConfigNode::fileOf(const std::string& key) const {
  if (!origins_) return "<config>";
  // The most specific recorded origin: the key itself, else its nearest parent.
  std::string k = keyPath(key);
  while (true) {
    auto it = origins_->find(k);
    if (it != origins_->end()) return it->second;
    // "a.b[2]" came from wherever the list "a.b" came from.
    if (!k.empty() && k.back() == ']') {
      const auto open = k.rfind('[');
      if (open != std::string::npos && open > 0) {
        k = k.substr(0, open);
        continue;
      }
    }
    auto dot = k.rfind('.');
    if (dot == std::string::npos) break;
    k = k.substr(0, dot);
  }
  auto it = origins_->find("");
  return it != origins_->end() ? it->second : "<config>";
}

void ConfigNode::fail(const std::string& key, const std::string& message) const {
  throw ConfigError(fileOf(key) + ": " + keyPath(key) + ": " + message);
}

bool ConfigNode::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined();
}

YAML::Node ConfigNode::required(const std::string& key) const {
  if (!node_.IsMap()) fail(key, "parent is not a map");
  YAML::Node n = node_[key];
  if (!n.IsDefined()) fail(key, "missing key");
  return n;
}

ConfigNode ConfigNode::child(const std::string& key) const {
  YAML::Node n = required(key);
  if (!n.IsMap()) fail(key, std::string("must be a map, got ") + typeName(n));
  return ConfigNode(n, keyPath(key), origins_);
}

double ConfigNode::getDouble(const std::string& key, Range r) const {
  YAML::Node n = required(key);
  double x = 0.0;
  if (!n.IsScalar() || !parseDouble(n.Scalar(), x)) {
    fail(key, "must be a number in " + r.str() + ", got " +
                  (n.IsScalar() ? "'" + n.Scalar() + "'" : std::string(typeName(n))));
  }
  if (!r.contains(x)) fail(key, "must be in " + r.str() + ", got " + n.Scalar());
  return x;
}

int ConfigNode::getInt(const std::string& key, Range r) const {
  YAML::Node n = required(key);
  double x = 0.0;
  const bool num = n.IsScalar() && parseDouble(n.Scalar(), x);
  if (!num || std::floor(x) != x || std::fabs(x) > 2e9) {
    fail(key, "must be an integer in " + r.str() + ", got " +
                  (n.IsScalar() ? "'" + n.Scalar() + "'" : std::string(typeName(n))));
  }
  if (!r.contains(x)) fail(key, "must be in " + r.str() + ", got " + n.Scalar());
  return static_cast<int>(x);
}

std::uint64_t ConfigNode::getUint64(const std::string& key) const {
  YAML::Node n = required(key);
  const std::string s = n.IsScalar() ? n.Scalar() : std::string();
  bool ok = !s.empty() && s.size() <= 20;
  for (char c : s) ok = ok && (c >= '0' && c <= '9');
  std::uint64_t v = 0;
  if (ok) {
    try {
      std::size_t pos = 0;
      v = std::stoull(s, &pos);
      ok = pos == s.size();
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok) fail(key, "must be an integer in [0, 18446744073709551615], got '" + s + "'");
  return v;
}

bool ConfigNode::getBool(const std::string& key) const {
  YAML::Node n = required(key);
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "False" || s == "no" || s == "off") return false;
  }
  fail(key, "must be true or false, got " +
                (n.IsScalar() ? "'" + n.Scalar() + "'" : std::string(typeName(n))));
}

std::string ConfigNode::getString(const std::string& key) const {
  YAML::Node n = required(key);
  if (!n.IsScalar()) fail(key, std::string("must be a string, got ") + typeName(n));
  return n.Scalar();
}

std::string ConfigNode::getEnum(const std::string& key, const std::vector<std::string>& allowed) const {
  const std::string s = getString(key);
  std::string list;
  for (const auto& a : allowed) {
    if (a == s) return s;
    list += (list.empty() ? "" : ", ") + a;
  }
  fail(key, "must be one of {" + list + "}, got '" + s + "'");
}

std::vector<double> ConfigNode::getDoubles(const std::string& key, Range r, std::size_t min_count,
                                           std::size_t max_count) const {
  YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, std::string("must be a list of numbers, got ") + typeName(n));
  if (n.size() < min_count || n.size() > max_count) {
    fail(key, "must have " + std::to_string(min_count) +
                  (max_count == min_count ? "" : (max_count == SIZE_MAX ? " or more" : " to " + std::to_string(max_count))) +
                  " entries, got " + std::to_string(n.size()));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double x = 0.0;
    const std::string k = key + "[" + std::to_string(i) + "]";
    if (!n[i].IsScalar() || !parseDouble(n[i].Scalar(), x)) fail(k, "must be a number in " + r.str());
    if (!r.contains(x)) fail(k, "must be in " + r.str() + ", got " + n[i].Scalar());
    out.push_back(x);
  }
  return out;
}

std::vector<ConfigNode> ConfigNode::getList(const std::string& key) const {
  YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, std::string("must be a list, got ") + typeName(n));
  std::vector<ConfigNode> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) fail(k, std::string("must be a map, got ") + typeName(n[i]));
    out.emplace_back(n[i], keyPath(k), origins_);
  }
  return out;
}

Vec3 ConfigNode::getVec3(const std::string& key, Range r) const {
  const auto v = getDoubles(key, r, 3, 3);
  return Vec3(v[0], v[1], v[2]);
}

std::vector<Vec3> ConfigNode::getVec3List(const std::string& key, Range r) const {
  YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, "must be a list of [x, y, z], got " + std::string(typeName(n)));
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    // Each entry read as the key "KEY[i]" of a one-entry map, so that errors name
    // the entry and the file this node came from.
    YAML::Node wrap(YAML::NodeType::Map);
    const std::string k = key + "[" + std::to_string(i) + "]";
    wrap[k] = n[i];
    const ConfigNode entry(wrap, path_, origins_);
    if (!n[i].IsSequence()) entry.fail(k, "must be [x, y, z], got " + std::string(typeName(n[i])));
    out.push_back(entry.getVec3(k, r));
  }
  return out;
}

void ConfigNode::checkKeys(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) return;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.as<std::string>();
    bool ok = false;
    std::string list;
    for (const auto& a : allowed) {
      ok = ok || a == k;
      list += (list.empty() ? "" : ", ") + a;
    }
    if (!ok) fail(k, "unknown key (allowed here: " + list + ")");
  }
}

// ---------------------------------------------------------------------------

YAML::Node parseYaml(const std::string& text, const std::string& origin) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(origin + ": malformed YAML at line " + std::to_string(e.mark.line + 1) + ", column " +
                      std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

std::string readConfigFile(const std::string& file) {
  // Opened first, then checked on the open descriptor (no window in which the
  // path could change), without blocking: a FIFO would otherwise wait for a
  // writer. Only a regular file is configuration; a directory would read as
  // empty text, i.e. silently the embedded defaults.
  const std::string name = file.empty() ? "''" : file;
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw ConfigError(name + ": cannot open file (" + std::strerror(errno) + ")");
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw ConfigError(name + ": cannot open file (" + std::strerror(errno) + ")");
  if (!S_ISREG(st.st_mode)) {
    const char* what = S_ISDIR(st.st_mode)    ? "a directory"
                       : S_ISFIFO(st.st_mode) ? "a FIFO"
                       : S_ISSOCK(st.st_mode) ? "a socket"
                       : S_ISCHR(st.st_mode)  ? "a character device"
                       : S_ISBLK(st.st_mode)  ? "a block device"
                                              : "not a regular file";
    throw ConfigError(name + ": not a file (" + what + ")");
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      throw ConfigError(name + ": cannot read file (" + std::strerror(errno) + ")");
    }
    text.append(buf, static_cast<std::size_t>(n));
  }
  return text;
}

Config Config::defaults() {
  // Parsed once per process (a campaign builds one configuration per cell:
  // parsing every embedded file again was most of a campaign's start-up), then
  // deep-copied; the copy is the same tree, marks and styles included.
  static const Config kParsed = [] {
    Config c;
    c.tree_.reset(YAML::Node(YAML::NodeType::Map));
    for (const auto& name : resourceNames("config/")) {
      if (name.find('/', 7) != std::string::npos) continue;  // only config/*.yaml
      const auto text = resource(name);
      const YAML::Node doc = parseYaml(std::string(*text), name);
      if (!doc.IsMap()) throw ConfigError(name + ": must be a map of sections");
      for (auto it = doc.begin(); it != doc.end(); ++it) {
        const std::string key = it->first.as<std::string>();
        if (c.tree_[key].IsDefined()) throw ConfigError(name + ": section '" + key + "' defined twice");
        c.tree_[key] = it->second;
        (*c.origins_)[key] = name;
      }
    }
    (*c.origins_)[""] = "<defaults>";
    return c;
  }();
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  return kParsed.clone();
}

namespace {

// Keys that existed in earlier versions: the error says where they went.
std::string movedKeyHint(const std::string& dotted_key) {
  static const std::pair<const char*, const char*> kMoved[] = {
      {"scenario.pilot", "moved to pilot.kind (planner is now rmp; waypoints, hover unchanged)"},
      {"detector.noise.seed_stream", "removed: the noise stream is fixed (common/seed_streams.hpp)"},
  };
  for (const auto& [key, hint] : kMoved) {
    if (dotted_key == key) return hint;
  }
  return "";
}

// Recursively overlays src onto dst. Maps in the defaults are schemas: their
// keys are the allowed keys. A default that is an empty map ({}) is open: any
// keys may be added below it. Scalars and lists are replaced whole.
void overlayNode(YAML::Node dst, const YAML::Node& src, const std::string& path, const std::string& origin,
                 Origins& origins) {
  for (auto it = src.begin(); it != src.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    const std::string kp = join(path, key);
    YAML::Node d = dst[key];
    if (!d.IsDefined()) {
      if (dst.size() > 0) {
        std::string allowed;
        for (auto jt = dst.begin(); jt != dst.end(); ++jt) {
          allowed += (allowed.empty() ? "" : ", ") + jt->first.as<std::string>();
        }
        const std::string moved = movedKeyHint(kp);
        throw ConfigError(origin + ": " + kp + ": " +
                          (moved.empty() ? "unknown key (allowed here: " + allowed + ")" : moved));
      }
      dst[key] = YAML::Clone(it->second);
      origins[kp] = origin;
      continue;
    }
    if (d.IsMap() && d.size() > 0) {
      if (!it->second.IsMap()) {
        throw ConfigError(origin + ": " + kp + ": must be a map, got " + typeName(it->second));
      }
      overlayNode(d, it->second, kp, origin, origins);
    } else {
      dst[key] = YAML::Clone(it->second);
      origins[kp] = origin;
    }
  }
}

}  // namespace

void Config::overlay(const YAML::Node& src, const std::string& origin) {
  if (src.IsNull()) return;  // empty file
  if (!src.IsMap()) throw ConfigError(origin + ": must be a map of sections, got " + typeName(src));
  overlayNode(tree_, src, "", origin, *origins_);
}

void Config::overlayText(const std::string& text, const std::string& origin) {
  overlay(parseYaml(text, origin), origin);
}

void Config::overlayFile(const std::string& file) { overlayText(readConfigFile(file), file); }

void Config::overlaySet(const std::string& assignment) {
  const auto eq = assignment.find('=');
  const std::string origin = "--set " + assignment;
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set: '" + assignment + "': expected key=value with a dotted key, e.g. sim.duration_s=20");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  YAML::Node v;
  try {
    v = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set: " + key + ": malformed value '" + value + "': " + e.msg);
  }
  overlayKey(key, v, "--set");
}

void Config::overlayKey(const std::string& key, const YAML::Node& value, const std::string& origin) {
  // Build {a: {b: {c: value}}} and overlay it, so the schema check is shared.
  YAML::Node root(YAML::NodeType::Map);
  YAML::Node cur = root;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw ConfigError(origin + ": '" + key + "': empty component in dotted key");
    if (dot == std::string::npos) {
      cur[part] = YAML::Clone(value);
      break;
    }
    cur[part] = YAML::Node(YAML::NodeType::Map);
    cur.reset(cur[part]);  // rebind; operator= would overwrite the node's value
    start = dot + 1;
  }
  overlay(root, origin);
}

ConfigNode Config::root() const { return ConfigNode(tree_, "", origins_); }

Config Config::clone() const {
  Config c;
  c.tree_.reset(YAML::Clone(tree_));
  c.origins_ = std::make_shared<Origins>(*origins_);
  return c;
}

std::string Config::dump() const {
  YAML::Emitter out;
  out << tree_;
  return out.c_str();
}

}  // namespace rmpcatch::experiments
