#include "rmpcatch/experiments/recording.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "rmpcatch/common/number_format.hpp"

#include "rmpcatch/experiments/config.hpp"

namespace rmpcatch::experiments {

namespace {

std::vector<std::string> splitComma(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  for (auto& f : out) {
    const auto a = f.find_first_not_of(" \t\r");
    const auto b = f.find_last_not_of(" \t\r");
    f = a == std::string::npos ? std::string() : f.substr(a, b - a + 1);
  }
  return out;
}

std::string fmt(double x) { return formatNumber(x, 12); }

}  // namespace

RecordingColumns parseRecordingColumns(const std::string& names) {
  const auto f = splitComma(names);
  if (f.size() != 4 && f.size() != 8) {
    throw std::invalid_argument("must name 4 columns (time,x,y,z) or 8 (time,x,y,z,qx,qy,qz,qw), got " +
                                std::to_string(f.size()));
  }
  for (const auto& n : f) {
    if (n.empty()) throw std::invalid_argument("a column name is empty");
  }
  RecordingColumns c;
  c.time = f[0], c.x = f[1], c.y = f[2], c.z = f[3];
  c.quaternion.clear();
  if (f.size() == 8) c.quaternion = {f[4], f[5], f[6], f[7]};
  return c;
}

sim::Recording readRecordingCsv(const std::string& file, const RecordingColumns& cols, double max_gap_s) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file + ": cannot open file");
  auto fail = [&](long line, const std::string& msg) -> void {
    throw ConfigError(file + ":" + std::to_string(line) + ": " + msg);
  };
  std::string text;
  long line = 0;
  if (!std::getline(in, text)) fail(1, "empty file (no header line)");
  line = 1;
  const std::vector<std::string> header = splitComma(text);
  auto find = [&](const std::string& name) -> int {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<int>(i);
    }
    return -1;
  };
  std::vector<int> idx;
  for (const std::string* n : {&cols.time, &cols.x, &cols.y, &cols.z}) {
    const int i = find(*n);
    if (i < 0) fail(1, "column '" + *n + "' missing (header: " + text + ")");
    idx.push_back(i);
  }
  int found_q = 0;
  std::vector<int> qidx;
  for (const auto& n : cols.quaternion) {
    const int i = find(n);
    qidx.push_back(i);
    if (i >= 0) ++found_q;
  }
  const bool with_q = found_q == 4;
  if (found_q != 0 && !with_q) {
    for (std::size_t k = 0; k < qidx.size(); ++k) {
      if (qidx[k] < 0) fail(1, "quaternion column '" + cols.quaternion[k] + "' missing (the file has some of them; all four or none)");
    }
  }
  if (with_q) idx.insert(idx.end(), qidx.begin(), qidx.end());
  const std::vector<std::string> names = [&] {
    std::vector<std::string> v = {cols.time, cols.x, cols.y, cols.z};
    if (with_q) v.insert(v.end(), cols.quaternion.begin(), cols.quaternion.end());
    return v;
  }();

  sim::Recording rec;
  rec.source = file;
  long prev_line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank lines
    const auto f = splitComma(text);
    if (f.size() != header.size()) {
      fail(line, "expected " + std::to_string(header.size()) + " fields (as the header), got " + std::to_string(f.size()));
    }
    double v[8];
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const std::string& s = f[static_cast<std::size_t>(idx[k])];
      std::istringstream is(s);
      is.imbue(std::locale::classic());
      double x = 0.0;
      is >> x;
      std::string low;
      for (char c : s) {
        if (c != '+' && c != '-') low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      }
      const bool nan_text = low == "nan" || low == "inf" || low == "infinity";
      if (!nan_text && (s.empty() || is.fail() || !(is >> std::ws).eof())) {
        fail(line, "column '" + names[k] + "': '" + s + "' is not a number");
      }
      if (nan_text || !std::isfinite(x)) fail(line, "column '" + names[k] + "': '" + s + "' is not finite");
      v[k] = x;
    }
    if (!rec.t_s.empty()) {
      const double prev = rec.t_s.back();
      if (!(v[0] > prev)) {
        fail(line, "column '" + cols.time + "': " + fmt(v[0]) + " does not increase (line " + std::to_string(prev_line) +
                       " has " + fmt(prev) + ")");
      }
      if (v[0] - prev > max_gap_s) {
        fail(line, "a gap of " + fmt(v[0] - prev) + " s after line " + std::to_string(prev_line) +
                       " (target.recorded.max_gap_s is " + fmt(max_gap_s) + ")");
      }
    }
    if (with_q) {
      const double n = std::sqrt(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7]);
      if (n < 1e-9) fail(line, "the quaternion is zero");
      rec.q.emplace_back(v[7], v[4], v[5], v[6]);  // Eigen: (w, x, y, z)
    }
    rec.t_s.push_back(v[0]);
    rec.p.emplace_back(v[1], v[2], v[3]);
    prev_line = line;
  }
  if (rec.t_s.size() < 2) {
    fail(line, std::to_string(rec.t_s.size()) + " sample(s); a recording needs at least 2");
  }
  return rec;
}

}  // namespace rmpcatch::experiments
