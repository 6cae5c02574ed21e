#include "rmpcatch/common/number_format.hpp"

#include <charconv>
#include <cmath>

namespace rmpcatch {

void appendNumber(std::string& out, double x, int significant) {
  if (std::isnan(x)) {
    out += "nan";
    return;
  }
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, significant);
  out.append(buf, r.ptr);
}

std::string formatNumber(double x, int significant) {
  std::string s;
  appendNumber(s, x, significant);
  return s;
}

std::string formatFixed(double x, int decimals) {
  if (std::isnan(x)) return "nan";
  char buf[512];  // 1e308 with its decimals
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, decimals);
  if (r.ec != std::errc()) return "nan";  // not reached: buf holds any double at the precisions used
  return std::string(buf, r.ptr);
}

std::string formatShortest(double x) {
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

}  // namespace rmpcatch
