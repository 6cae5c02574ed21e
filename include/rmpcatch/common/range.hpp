#pragma once
// An interval of allowed values. The layers that own a parameter state its
// range once (e.g. control/controller_params.hpp); the configuration loader
// checks the YAML against the same Range and prints it in its errors, and the
// layer's own validate() checks values set from code.
#include <limits>
#include <string>

namespace rmpcatch {

/// An interval for range checks; formats itself as "[0, inf)" etc.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  static Range any() { return {}; }
  static Range atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, true}; }
  static Range above(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, true}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range halfOpen(double lo, double hi) { return {lo, hi, false, true}; }  ///< [lo, hi)
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }
  static Range openClosed(double lo, double hi) { return {lo, hi, true, false}; }  ///< (lo, hi]
  bool contains(double x) const;
  std::string str() const;
};

}  // namespace rmpcatch
