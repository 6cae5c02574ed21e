#include "rmpcatch/estimation/chi_square.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace rmpcatch::estimation {

namespace {

// Regularised lower incomplete gamma P(a, x): the power series where it converges
// fast (x < a + 1), else 1 - Q(a, x) with Q from its continued fraction (modified
// Lentz). Both are the standard expansions of Abramowitz & Stegun 6.5.29 / 6.5.31.
double lowerGammaRegularised(double a, double x) {
  if (x <= 0.0) return 0.0;
  const double log_prefactor = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1.0) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 10000; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::fabs(term) < std::fabs(sum) * 1e-16) break;
    }
    return sum * std::exp(log_prefactor);
  }
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int n = 1; n < 10000; ++n) {
    const double an = -n * (n - a);
    b += 2.0;
    d = an * d + b;
    if (std::fabs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < 1e-16) break;
  }
  return 1.0 - std::exp(log_prefactor) * h;
}

}  // namespace

double chiSquareCdf(double x, double dof) {
  if (!(dof > 0.0)) throw std::invalid_argument("chiSquareCdf: dof must be > 0");
  return lowerGammaRegularised(0.5 * dof, 0.5 * x);
}

double chiSquareQuantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("chiSquareQuantile: p must be in (0, 1)");
  if (!(dof > 0.0)) throw std::invalid_argument("chiSquareQuantile: dof must be > 0");
  // Bracket, then bisect: the CDF is monotone, so this cannot miss.
  double lo = 0.0, hi = dof + 10.0 * std::sqrt(2.0 * dof) + 10.0;
  while (chiSquareCdf(hi, dof) < p) hi *= 2.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (chiSquareCdf(mid, dof) < p) lo = mid; else hi = mid;
    if (hi - lo <= 1e-13 * hi) break;
  }
  return 0.5 * (lo + hi);
}

}  // namespace rmpcatch::estimation
