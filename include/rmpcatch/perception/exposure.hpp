#pragma once
// Exposure-time blur (issue 10; docs/PERCEPTION.md "Exposure blur"). A frame
// stamped t integrates light over [t - T, t]; over T (milliseconds) the carrier
// and the targets move at constant velocity and body rate, so the scene at
// t - tau is extrapolated back from the state at t. Pure math, no MuJoCo.
#include "rmpcatch/common/types.hpp"

namespace rmpcatch::perception {

struct ExposureParams {
  double exposure_s = 0.0;  ///< T; 0 = no blur (the frame is the instant t)
  int samples = 5;          ///< K sub-frames at tau_j = T (j + 0.5) / K
  bool enabled() const { return exposure_s > 0.0 && samples > 1; }
  /// How far before the frame time sub-frame j (0 ... samples-1) is, s.
  double offset_s(int j) const { return exposure_s * (j + 0.5) / samples; }
};

/// The carrier tau seconds earlier: p - v tau, attitude rotated back by the
/// body rate (q exp(-omega tau)); velocity and rate kept.
CarrierState backExtrapolate(const CarrierState& s, double tau_s);

/// Pixels of a disc of `area_px` swept `smear_px` in a straight line at
/// constant speed during the exposure, counting a pixel when the disc covers
/// it for at least `lit_fraction` of the exposure (a colour threshold on an
/// emissive target against a dark background: min_r / 255). Closed form:
/// with R = sqrt(area/pi), L = smear, f = lit_fraction, a chord c(y) =
/// 2 sqrt(R^2 - y^2) is lit over c + L (1 - 2 f) wherever c >= f L, so
/// area = 2 [a sqrt(R^2 - a^2) + R^2 asin(a/R)] + 2 a L (1 - 2 f), a = sqrt(R^2 - (f L / 2)^2),
/// and 0 once f L > 2R (the blob is too faint anywhere to pass the threshold).
double sweptDiscAreaPx(double area_px, double smear_px, double lit_fraction);

}  // namespace rmpcatch::perception
