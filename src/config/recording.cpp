#include "rmpcatch/config/recording.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "rmpcatch/common/number_format.hpp"

#include "rmpcatch/config/config.hpp"

namespace rmpcatch::config {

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

namespace {

[[noreturn]] void failAt(const std::string& file, long line, const std::string& msg) {
  throw ConfigError(file + ":" + std::to_string(line) + ": " + msg);
}

/// Where the columns read are in the header: time, x, y, z and, when the file
/// has all four, the quaternion's (some but not all of them is an error).
struct ColumnPlan {
  std::vector<int> idx;
  std::vector<std::string> names;
  bool with_q = false;
};

ColumnPlan planColumns(const std::string& file, const std::string& header_text, const std::vector<std::string>& header,
                       const RecordingColumns& cols) {
  auto find = [&](const std::string& name) -> int {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<int>(i);
    }
    return -1;
  };
  ColumnPlan plan;
  for (const std::string* n : {&cols.time, &cols.x, &cols.y, &cols.z}) {
    const int i = find(*n);
    if (i < 0) failAt(file, 1, "column '" + *n + "' missing (header: " + header_text + ")");
    plan.idx.push_back(i);
  }
  int found_q = 0;
  std::vector<int> qidx;
  for (const auto& n : cols.quaternion) {
    const int i = find(n);
    qidx.push_back(i);
    if (i >= 0) ++found_q;
  }
  plan.with_q = found_q == 4;
  if (found_q != 0 && !plan.with_q) {
    for (std::size_t k = 0; k < qidx.size(); ++k) {
      if (qidx[k] < 0) {
        failAt(file, 1, "quaternion column '" + cols.quaternion[k] + "' missing (the file has some of them; all four or none)");
      }
    }
  }
  if (plan.with_q) plan.idx.insert(plan.idx.end(), qidx.begin(), qidx.end());
  plan.names = {cols.time, cols.x, cols.y, cols.z};
  if (plan.with_q) plan.names.insert(plan.names.end(), cols.quaternion.begin(), cols.quaternion.end());
  return plan;
}

/// Field `s` of column `column` as a finite number (locale-independent).
double finiteField(const std::string& file, long line, const std::string& column, const std::string& s) {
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
    failAt(file, line, "column '" + column + "': '" + s + "' is not a number");
  }
  if (nan_text || !std::isfinite(x)) failAt(file, line, "column '" + column + "': '" + s + "' is not finite");
  return x;
}

}  // namespace

sim::Recording readRecordingCsv(const std::string& file, const RecordingColumns& cols, double max_gap_s) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file + ": cannot open file");
  std::string text;
  long line = 0;
  if (!std::getline(in, text)) failAt(file, 1, "empty file (no header line)");
  line = 1;
  const std::vector<std::string> header = splitComma(text);
  const ColumnPlan plan = planColumns(file, text, header, cols);

  sim::Recording rec;
  rec.source = file;
  long prev_line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank lines
    const auto f = splitComma(text);
    if (f.size() != header.size()) {
      failAt(file, line,
             "expected " + std::to_string(header.size()) + " fields (as the header), got " + std::to_string(f.size()));
    }
    double v[8];
    for (std::size_t k = 0; k < plan.idx.size(); ++k) {
      v[k] = finiteField(file, line, plan.names[k], f[static_cast<std::size_t>(plan.idx[k])]);
    }
    if (!rec.t_s.empty()) {
      const double prev = rec.t_s.back();
      if (!(v[0] > prev)) {
        failAt(file, line, "column '" + cols.time + "': " + fmt(v[0]) + " does not increase (line " +
                               std::to_string(prev_line) + " has " + fmt(prev) + ")");
      }
      if (v[0] - prev > max_gap_s) {
        failAt(file, line, "a gap of " + fmt(v[0] - prev) + " s after line " + std::to_string(prev_line) +
                               " (target.recorded.max_gap_s is " + fmt(max_gap_s) + ")");
      }
    }
    if (plan.with_q) {
      const double n = std::sqrt(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7]);
      if (n < 1e-9) failAt(file, line, "the quaternion is zero");
      rec.q.emplace_back(v[7], v[4], v[5], v[6]);  // Eigen: (w, x, y, z)
    }
    rec.t_s.push_back(v[0]);
    rec.p.emplace_back(v[1], v[2], v[3]);
    prev_line = line;
  }
  if (rec.t_s.size() < 2) {
    failAt(file, line, std::to_string(rec.t_s.size()) + " sample(s); a recording needs at least 2");
  }
  return rec;
}

}  // namespace rmpcatch::config
