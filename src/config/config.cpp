#include "rmpcatch/config/load_pilot.hpp"
#include "rmpcatch/config/config.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <cstring>
#include <mutex>
#include <sstream>

#include <yaml-cpp/eventhandler.h>

#include "rmpcatch/common/number_format.hpp"
#include "rmpcatch/common/resources.hpp"

namespace rmpcatch::config {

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

// The common spelling of a number, [-]digits[.digits][e[+-]digits], with
// std::from_chars: correctly rounded, as the stream's strtod below, so the same
// double, without building a stream (that was ~6 % of a one-flight campaign run,
// which reads ~80 scenarios' numbers). Anything else (a '+', hex, infinities,
// subnormals, overflow, junk) goes the stream's way, as before.
bool parsePlainDouble(const std::string& s, double& out) {
  const char* begin = s.data();
  const char* end = begin + s.size();
  const char* p = begin + (begin != end && *begin == '-' ? 1 : 0);
  if (p == end || !((*p >= '0' && *p <= '9') || *p == '.')) return false;
  double x = 0.0;
  const auto [stop, ec] = std::from_chars(begin, end, x);
  if (ec != std::errc() || stop != end || !(std::isnormal(x) || x == 0.0)) return false;
  out = x;
  return true;
}

// Parses a YAML scalar strictly as a number (yaml-cpp's as<double> accepts
// "1.5abc" in some versions; we do not).
bool parseDouble(const std::string& s, double& out) {
  if (s.empty()) return false;
  if (parsePlainDouble(s, out)) return true;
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

ConfigNode::ConfigNode(YAML::Node node, std::string path, std::shared_ptr<const Origins> origins,
                       std::shared_ptr<nlohmann::json> record)
    : node_(std::move(node)), path_(std::move(path)), origins_(std::move(origins)), record_(std::move(record)) {}

nlohmann::json* ConfigNode::slot(const std::string& key) const {
  if (!record_) return nullptr;
  // "a.b[2][0].c": names between dots, each followed by any [index].
  const std::string full = keyPath(key);
  nlohmann::json* cur = record_.get();
  std::size_t i = 0;
  while (i < full.size()) {
    const std::size_t end = full.find_first_of(".[", i);
    const std::string name = full.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (!name.empty()) {
      if (!cur->is_object()) *cur = nlohmann::json::object();
      cur = &(*cur)[name];
    }
    i = end == std::string::npos ? full.size() : end;
    while (i < full.size() && full[i] == '[') {
      const std::size_t close = full.find(']', i);
      if (close == std::string::npos) return nullptr;
      const std::size_t index = std::stoul(full.substr(i + 1, close - i - 1));
      if (!cur->is_array()) *cur = nlohmann::json::array();
      while (cur->size() <= index) cur->push_back(nullptr);
      cur = &(*cur)[index];
      i = close + 1;
    }
    if (i < full.size() && full[i] == '.') ++i;
  }
  return cur;
}

void ConfigNode::record(const std::string& key, nlohmann::json value) const {
  if (nlohmann::json* s = slot(key)) *s = std::move(value);
}

namespace {
// A double for the record: JSON has no infinities, the YAML spelling keeps them.
nlohmann::json recordDouble(double x) {
  if (std::isfinite(x)) return x;
  return std::isnan(x) ? nlohmann::json(".nan") : nlohmann::json(x > 0 ? ".inf" : "-.inf");
}
}  // namespace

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
  return ConfigNode(n, keyPath(key), origins_, record_);
}

double ConfigNode::getDouble(const std::string& key, Range r) const {
  YAML::Node n = required(key);
  double x = 0.0;
  if (!n.IsScalar() || !parseDouble(n.Scalar(), x)) {
    fail(key, "must be a number in " + r.str() + ", got " +
                  (n.IsScalar() ? "'" + n.Scalar() + "'" : std::string(typeName(n))));
  }
  if (!r.contains(x)) fail(key, "must be in " + r.str() + ", got " + n.Scalar());
  record(key, recordDouble(x));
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
  record(key, static_cast<int>(x));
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
  record(key, v);
  return v;
}

bool ConfigNode::getBool(const std::string& key) const {
  YAML::Node n = required(key);
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True" || s == "yes" || s == "on") {
      record(key, true);
      return true;
    }
    if (s == "false" || s == "False" || s == "no" || s == "off") {
      record(key, false);
      return false;
    }
  }
  fail(key, "must be true or false, got " +
                (n.IsScalar() ? "'" + n.Scalar() + "'" : std::string(typeName(n))));
}

std::string ConfigNode::getString(const std::string& key) const {
  YAML::Node n = required(key);
  if (!n.IsScalar()) fail(key, std::string("must be a string, got ") + typeName(n));
  record(key, n.Scalar());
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
  nlohmann::json list = nlohmann::json::array();
  for (double x : out) list.push_back(recordDouble(x));
  record(key, std::move(list));
  return out;
}

std::vector<ConfigNode> ConfigNode::getList(const std::string& key) const {
  YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, std::string("must be a list, got ") + typeName(n));
  if (nlohmann::json* s = slot(key); s && !s->is_array()) *s = nlohmann::json::array();  // entries fill it
  std::vector<ConfigNode> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) fail(k, std::string("must be a map, got ") + typeName(n[i]));
    out.emplace_back(n[i], keyPath(k), origins_, record_);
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
  if (nlohmann::json* s = slot(key); s && !s->is_array()) *s = nlohmann::json::array();
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    // Each entry read as the key "KEY[i]" of a one-entry map, so that errors name
    // the entry and the file this node came from.
    YAML::Node wrap(YAML::NodeType::Map);
    const std::string k = key + "[" + std::to_string(i) + "]";
    wrap[k] = n[i];
    const ConfigNode entry(wrap, path_, origins_, record_);
    if (!n[i].IsSequence()) entry.fail(k, "must be [x, y, z], got " + std::string(typeName(n[i])));
    out.push_back(entry.getVec3(k, r));
  }
  return out;
}

std::string ConfigNode::firstFile(const std::string& key, const std::vector<std::string>& candidates,
                                  const std::string& what) const {
  namespace fs = std::filesystem;
  std::string list;
  for (const auto& c : candidates) {
    if (fs::is_regular_file(c)) return fs::path(c).lexically_normal().string();
    list += (list.empty() ? "" : ", ") + c;
  }
  fail(key, what + " not found (tried " + list + ")");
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

bool isValidName(const std::string& s) {
  if (s.empty() || s.size() > 100 || s == "." || s == "..") return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '+' || c == '-';
    if (!ok) return false;
  }
  return true;
}

std::string quoteForMessage(const std::string& s) {
  std::string out = "'";
  for (std::size_t i = 0; i < s.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      static const char* kHex = "0123456789abcdef";
      out += std::string("\\x") + kHex[c >> 4] + kHex[c & 15];
    }
  }
  out += "'";
  if (s.size() > 40) out += "... (" + std::to_string(s.size()) + " characters)";
  return out;
}

bool isDefaultOrigin(const std::string& origin) {
  if (origin == "<defaults>") return true;
  const std::string prefix = "config/", suffix = ".yaml";
  return origin.size() > prefix.size() + suffix.size() && origin.compare(0, prefix.size(), prefix) == 0 &&
         origin.compare(origin.size() - suffix.size(), suffix.size(), suffix) == 0 &&
         origin.find('/', prefix.size()) == std::string::npos;
}

void failAcross(std::initializer_list<KeyRef> keys, const std::string& message) {
  std::vector<const KeyRef*> named;
  for (const KeyRef& k : keys) {
    if (!isDefaultOrigin(k.node->fileOf(k.key))) named.push_back(&k);
  }
  if (named.empty()) named.push_back(keys.begin());
  std::string where;
  for (const KeyRef* k : named) {
    where += (where.empty() ? "" : " and ") + k->node->fileOf(k->key) + ": " + k->node->keyPath(k->key);
  }
  const bool first_alone = named.size() == 1 && named[0] == keys.begin();
  throw ConfigError(where + ": " + (first_alone ? "" : keys.begin()->node->keyPath(keys.begin()->key) + " ") + message);
}

void requireAtLeast(const KeyRef& max_key, double max, const KeyRef& min_key, double min,
                    const std::string& min_name, const std::string& note, bool values) {
  if (!(max < min)) return;
  const std::string name = min_name.empty() ? min_key.node->keyPath(min_key.key) : min_name;
  failAcross({max_key, min_key}, "must be >= " + name +
                                     (values ? " (" + formatNumber(min) + note + "), got " + formatNumber(max) : ""));
}

// ---------------------------------------------------------------------------

namespace {

// A streaming pass over the YAML events (no node tree is built) that refuses,
// before yaml-cpp's tree would amplify them: too many nodes (an alias counts as
// the nodes it stands for), too many entries in one list or map, too deep a
// nesting, a key given twice in one map, and a second document.
class YamlPrePass : public YAML::EventHandler {
 public:
  YamlPrePass(const std::string& origin, const std::string& base) : origin_(origin), base_(base) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) fail(mark, "", "a second YAML document ('---') is not allowed");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    beginChild(mark, nullptr);
    add(mark, anchor < anchor_size_.size() ? anchor_size_[anchor] : 1);
    endChild();
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string& value) override {
    leaf(mark, anchor, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(mark, anchor, true);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    bool map = false;
    bool expect_key = true;  // maps: the next node is a key
    std::size_t entries = 0;
    std::size_t first_node = 0;  // nodes_ before this collection (its anchor's size)
    YAML::anchor_t anchor = 0;
    std::string key;  // maps: the key whose value is being read
    std::map<std::string, std::size_t> key_lines;
  };

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& path, const std::string& message) const {
    throw ConfigError(origin_ + ": line " + std::to_string(mark.line + 1) + ": " + (path.empty() ? "" : path + ": ") +
                      message);
  }
  // The dotted key of the node being read (frames [0, upto)).
  std::string path(std::size_t upto) const {
    std::string p = base_;
    for (std::size_t i = 0; i < upto && i < stack_.size(); ++i) {
      const Frame& f = stack_[i];
      if (f.map) {
        p += (p.empty() ? "" : ".") + f.key;
      } else if (f.entries > 0) {
        p += "[" + std::to_string(f.entries - 1) + "]";
      }
    }
    return p;
  }
  void add(const YAML::Mark& mark, std::size_t n) {
    nodes_ += n;
    if (nodes_ > kMaxYamlNodes) {
      fail(mark, path(stack_.size()), "more than " + std::to_string(kMaxYamlNodes) + " YAML nodes in one input");
    }
  }
  // A node starts in the current collection: count it; a scalar map key is
  // checked against the keys before it.
  void beginChild(const YAML::Mark& mark, const std::string* scalar) {
    if (stack_.empty()) return;
    Frame& f = stack_.back();
    if (f.map && !f.expect_key) return;  // a value: its key was counted
    if (++f.entries > kMaxYamlEntries) {
      fail(mark, path(stack_.size() - 1), "more than " + std::to_string(kMaxYamlEntries) + " entries in one " +
                                              (f.map ? "map" : "list"));
    }
    if (!f.map) return;
    f.key = scalar ? *scalar : "?";
    if (!scalar) return;
    const auto [it, fresh] = f.key_lines.emplace(*scalar, mark.line + 1);
    if (!fresh) fail(mark, path(stack_.size()), "duplicate key (first at line " + std::to_string(it->second) + ")");
  }
  // A node ended in the current collection: in a map, a key is followed by its value.
  void endChild() {
    if (!stack_.empty() && stack_.back().map) stack_.back().expect_key = !stack_.back().expect_key;
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string* scalar) {
    beginChild(mark, scalar);
    add(mark, 1);
    if (anchor != 0) setAnchor(anchor, 1);
    endChild();
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool map) {
    beginChild(mark, nullptr);
    if (stack_.size() >= kMaxYamlDepth) {
      fail(mark, path(stack_.size()), "nested deeper than " + std::to_string(kMaxYamlDepth) + " levels");
    }
    Frame f;
    f.map = map;
    f.first_node = nodes_;
    f.anchor = anchor;
    add(mark, 1);
    stack_.push_back(std::move(f));
  }
  void close() {
    if (stack_.empty()) return;
    if (stack_.back().anchor != 0) setAnchor(stack_.back().anchor, nodes_ - stack_.back().first_node);
    stack_.pop_back();
    endChild();
  }
  void setAnchor(YAML::anchor_t anchor, std::size_t size) {
    if (anchor_size_.size() <= anchor) anchor_size_.resize(anchor + 1, 1);
    anchor_size_[anchor] = size;
  }

  const std::string& origin_;
  const std::string& base_;
  int documents_ = 0;
  std::size_t nodes_ = 0;
  std::vector<Frame> stack_;
  std::vector<std::size_t> anchor_size_;
};

// Throws ConfigError for input beyond the limits (kMaxYaml*), a duplicate key or
// a second document; YAML::Exception for a syntax error. `base` prefixes the
// keys in messages (the dotted key of a --set value).
void checkYaml(const std::string& text, const std::string& origin, const std::string& base) {
  if (text.size() > kMaxYamlBytes) {
    throw ConfigError(origin + ": " + std::to_string(text.size()) + " bytes of YAML; at most " +
                      std::to_string(kMaxYamlBytes) + " (" + std::to_string(kMaxYamlBytes >> 20) + " MiB) allowed");
  }
  std::istringstream in(text);
  YAML::Parser parser(in);
  YamlPrePass pass(origin, base);
  while (parser.HandleNextDocument(pass)) {
  }
}

}  // namespace

YAML::Node parseYaml(const std::string& text, const std::string& origin) {
  try {
    checkYaml(text, origin, "");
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

namespace {
std::atomic<std::size_t> g_tree_copies{0};
}  // namespace

std::size_t Config::treeCopies() { return g_tree_copies.load(); }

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
    // Each pilot's own section: its defaults are in its file (its loader), not in config/.
    const YAML::Node pilots = pilotSectionDefaults();
    for (auto it = pilots.begin(); it != pilots.end(); ++it) {
      const std::string kind = it->first.as<std::string>();
      if (c.tree_["pilot"][kind].IsDefined()) {
        throw ConfigError((*c.origins_)["pilot"] + ": pilot." + kind + ": the pilot's own section (its defaults are in its file)");
      }
      c.tree_["pilot"][kind] = it->second;
      (*c.origins_)["pilot." + kind] = "<defaults>";
    }
    (*c.origins_)[""] = "<defaults>";
    return c;
  }();
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  return kParsed.clone();  // counted there
}

namespace {

// Keys that existed in earlier versions: the error says where they went.
std::string movedKeyHint(const std::string& dotted_key) {
  static const std::pair<const char*, const char*> kMoved[] = {
      {"scenario.pilot", "moved to pilot.kind (planner is now rmp; waypoints, hover unchanged)"},
      {"detector.noise.seed_stream", "removed: the noise stream is fixed (common/seed_streams.hpp)"},
      {"video.ffmpeg", "removed: a scenario may not choose a program to run; set the environment variable "
                       "RMPCATCH_FFMPEG (default: ffmpeg on PATH)"},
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

/// The node store of derived configurations. yaml-cpp keeps the nodes of a
/// tree in one store, and putting a node into a node of another store copies
/// the giver's whole list of nodes into the receiver's: putting the shared
/// nodes into a new map would copy every node of the tree. So the new maps of
/// an overlay are made inside the shared store (as entries of a hidden list in
/// it), and what goes into them is either of it already or a small new value.
struct Config::NodePool {
  explicit NodePool(const YAML::Node& tree) : made(YAML::NodeType::Sequence) { made.push_back(tree); }

  /// A new, empty map in the store, styled and tagged like `like`.
  YAML::Node newMap(const YAML::Node& like) {
    made.push_back(YAML::Node(YAML::NodeType::Map));
    YAML::Node n = made[count++];
    n.SetStyle(like.Style());
    n.SetTag(like.Tag());
    return n;
  }

  /// overlayNode's result as a new map: `dst` (never changed) overlaid with
  /// `src`; what src leaves alone is shared. The same checks in the same order,
  /// the same messages, origins and key order as overlayNode in place.
  YAML::Node overlaid(const YAML::Node& dst, const YAML::Node& src, const std::string& path, const std::string& origin,
                      Origins& origins) {
    std::vector<std::pair<std::string, YAML::Node>> changed;  // key → new value, in src order
    std::vector<std::string> added;                           // keys dst did not have, in src order
    for (auto it = src.begin(); it != src.end(); ++it) {
      const std::string key = it->first.as<std::string>();
      const std::string kp = join(path, key);
      const YAML::Node d = dst[key];  // const: never inserts
      if (!d.IsDefined()) {
        if (dst.size() + added.size() > 0) {
          std::string allowed;
          for (auto jt = dst.begin(); jt != dst.end(); ++jt) {
            allowed += (allowed.empty() ? "" : ", ") + jt->first.as<std::string>();
          }
          for (const auto& a : added) allowed += (allowed.empty() ? "" : ", ") + a;
          const std::string moved = movedKeyHint(kp);
          throw ConfigError(origin + ": " + kp + ": " +
                            (moved.empty() ? "unknown key (allowed here: " + allowed + ")" : moved));
        }
        changed.emplace_back(key, YAML::Clone(it->second));
        added.push_back(key);
        origins[kp] = origin;
        continue;
      }
      if (d.IsMap() && d.size() > 0) {
        if (!it->second.IsMap()) {
          throw ConfigError(origin + ": " + kp + ": must be a map, got " + typeName(it->second));
        }
        changed.emplace_back(key, overlaid(d, it->second, kp, origin, origins));
      } else {
        changed.emplace_back(key, YAML::Clone(it->second));
        origins[kp] = origin;
      }
    }
    YAML::Node out = newMap(dst);
    for (auto it = dst.begin(); it != dst.end(); ++it) {
      const std::string key = it->first.as<std::string>();
      YAML::Node value = it->second;
      for (const auto& c : changed) {
        if (c.first == key) value.reset(c.second);  // reset rebinds; operator= would write into the shared node
      }
      out.force_insert(it->first, value);
    }
    for (const auto& a : added) {
      for (const auto& c : changed) {
        if (c.first == a) out.force_insert(a, c.second);
      }
    }
    return out;
  }

  YAML::Node made;  ///< the maps made so far (after the first tree), which keeps them in the store
  std::size_t count = 1;
};

void Config::overlay(const YAML::Node& src, const std::string& origin) {
  if (src.IsNull()) return;  // empty file
  if (!src.IsMap()) throw ConfigError(origin + ": must be a map of sections, got " + typeName(src));
  if (pool_) {
    tree_.reset(pool_->overlaid(tree_, src, "", origin, *origins_));
  } else {
    overlayNode(tree_, src, "", origin, *origins_);
  }
}

Config Config::derive() {
  if (!pool_) pool_ = std::make_shared<NodePool>(tree_);
  Config c;
  c.tree_.reset(tree_);
  c.origins_ = std::make_shared<Origins>(*origins_);
  c.pool_ = pool_;
  return c;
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
    checkYaml(value, "--set", key);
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

ConfigNode Config::root() const { return ConfigNode(tree_, "", origins_, record_); }

Config Config::clone() const {
  ++g_tree_copies;
  Config c;
  c.tree_.reset(YAML::Clone(tree_));
  c.origins_ = std::make_shared<Origins>(*origins_);
  return c;
}

Config Config::withFreshRecord() && {
  Config c;
  c.tree_.reset(tree_);
  c.origins_ = std::move(origins_);
  c.pool_ = std::move(pool_);
  origins_ = std::make_shared<Origins>();
  tree_.reset(YAML::Node());
  return c;
}

std::string Config::dump() const {
  YAML::Emitter out;
  out << tree_;
  return out.c_str();
}

}  // namespace rmpcatch::config
