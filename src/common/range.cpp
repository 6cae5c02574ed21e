#include "rmpcatch/common/range.hpp"

#include <cmath>
#include <sstream>

namespace rmpcatch {

namespace {
std::string fmtNumber(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::ostringstream os;
  os << x;
  return os.str();
}
}  // namespace

bool Range::contains(double x) const {
  if (std::isnan(x)) return false;
  if (lo_open ? !(x > lo) : !(x >= lo)) return false;
  if (hi_open ? !(x < hi) : !(x <= hi)) return false;
  return true;
}

std::string Range::str() const {
  return std::string(lo_open ? "(" : "[") + fmtNumber(lo) + ", " + fmtNumber(hi) + (hi_open ? ")" : "]");
}

}  // namespace rmpcatch
