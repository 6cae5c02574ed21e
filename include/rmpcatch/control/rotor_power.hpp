#pragma once
// The rotors' power, by momentum theory (docs/METRICS.md "Rotor energy"): a
// rotor of disc area A in air of density rho giving thrust T draws the ideal
// induced power T^(3/2) / sqrt(2 rho A) in hover; the figure of merit FM (< 1)
// is the ideal power over the shaft power, so the shaft power is that over FM.
// Climb, descent and forward flight change the induced velocity and add
// profile and parasite power; this model leaves them out (a hover-equivalent
// power, the usual first estimate of a multicopter's endurance).
#include <cmath>

namespace rmpcatch::control {

struct RotorPowerModel {
  double radius_m = 0.1;          ///< propeller radius (models/hexacopter.xml: the prop geoms' 0.1 m)
  double air_density_kgpm3 = 1.225;  ///< ISA sea level
  double figure_of_merit = 0.65;  ///< a small propeller's typical ideal-to-shaft power ratio

  /// Shaft power of one rotor at thrust T ≥ 0 (negative thrust counts as 0), W.
  double power_w(double thrust_n) const {
    const double area = M_PI * radius_m * radius_m;
    const double t = thrust_n > 0.0 ? thrust_n : 0.0;
    return t * std::sqrt(t) / (std::sqrt(2.0 * air_density_kgpm3 * area) * figure_of_merit);
  }
};

}  // namespace rmpcatch::control
