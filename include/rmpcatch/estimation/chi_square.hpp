#pragma once
// The chi-square distribution, computed (not tabulated): the innovation gate's
// threshold comes from a probability, and the consistency tests compute their
// 95 % bands with the same functions.
namespace rmpcatch::estimation {

/// P(X <= x) for X ~ chi-square with `dof` degrees of freedom (dof > 0, x >= 0):
/// the regularised lower incomplete gamma P(dof/2, x/2).
double chiSquareCdf(double x, double dof);

/// The x with chiSquareCdf(x, dof) = p, for p in (0, 1); relative accuracy ~1e-12.
double chiSquareQuantile(double p, double dof);

}  // namespace rmpcatch::estimation
