#pragma once
// Real polynomial roots on an interval, after Yuksel 2022 ("High-Performance Polynomial Root
// Finding for Graphics"): the roots of the derivative split [lo, hi] into monotonic pieces;
// each piece whose ends differ in sign holds exactly one root, found by Newton's method
// safeguarded by bisection inside the bracket. Recursion on the derivative handles any degree.
namespace pov::trace {

constexpr int kMaxPolyDegree = 35;  // POV-Ray 3.7 allows poly orders up to 35

// p(x) = c[0] + c[1] x + ... + c[degree] x^degree.
double poly_eval(const double* c, int degree, double x);

// Roots of odd multiplicity in [lo, hi] (where p changes sign), sorted ascending, written to
// roots[] (room for `degree` values). A root of even multiplicity (a tangency) is reported
// only when p is exactly zero at a critical point. Returns the number of roots.
int polynomial_roots(const double* c, int degree, double lo, double hi, double* roots);

// Whether polynomial_roots(c, degree, lo, hi) would report a root, decided from the signs
// of p at lo, hi and the derivative's roots between them (found as polynomial_roots finds
// them): a sign change between neighbours, or p exactly 0 at one of them. Skips the Newton
// search for the roots themselves (any-hit shadow tests need only their existence).
bool polynomial_has_root(const double* c, int degree, double lo, double hi);

// The monotonic pieces polynomial_roots splits [lo, hi] into, for callers that want only some
// of the roots: x[0] = lo < x[1] < ... < x[n-1] = hi (the derivative's roots between, found
// exactly as polynomial_roots finds them) and f[i] = p(x[i]). Returns n (at most degree + 1;
// 0 when the polynomial is constant, degree > kMaxPolyDegree, or lo > hi). For degree >= 3.
int polynomial_pieces(const double* c, int degree, double lo, double hi, double* x, double* f);
// The root polynomial_roots reports in a piece [a, b] whose ends' values fa, fb are nonzero and
// of opposite signs: the same bits.
double polynomial_piece_root(const double* c, int degree, double a, double b, double fa, double fb);

}  // namespace pov::trace
