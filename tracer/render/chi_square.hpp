#pragma once
// The inverse of the chi-square distribution's upper tail, for the sample-count thresholds of
// focal blur (camera confidence/variance) and of media method 1/2 (confidence/variance), which
// POV-Ray 3.7 both derive from it (Cephes' chdtri in POV-Ray's chi2.cpp).

namespace pov::trace {

// The x with P(X > x) = p for X chi-square with df degrees of freedom: Q(df/2, x/2) = p,
// Q the regularised upper incomplete gamma function. 0 for df <= 0 or p outside (0, 1).
double chi_square_inverse_upper(double df, double p);

}  // namespace pov::trace
