#include "tracer/geometry/polynomial.hpp"

#include <cmath>
#include <limits>

namespace pov::trace {

double poly_eval(const double* c, int degree, double x) {
    double v = c[degree];
    for (int i = degree - 1; i >= 0; --i) v = v * x + c[i];
    return v;
}

namespace {

void eval_with_derivative(const double* c, int degree, double x, double& f, double& df) {
    f = c[degree];
    df = 0.0;
    for (int i = degree - 1; i >= 0; --i) {
        df = df * x + f;
        f = f * x + c[i];
    }
}

// The single root in [a, b] given p(a), p(b) of opposite signs. Newton safeguarded by
// bisection; it stops when a step is below `tol` relative, when the bracket is an ulp wide,
// or when |p(x)| is within the rounding bound of Horner's rule at x (Higham, Accuracy and
// Stability of Numerical Algorithms, 5.1: |error| <= 2 n eps sum |c_i| |x|^i), after one
// more Newton step: there the computed sign of p is noise, so bisecting on it could not place
// the root better. Without that
// last test a root near x = 0 (where tol * |x| is far below the noise) was bisected down to
// the ulp: 20 steps per root on average for the torus's quartic instead of 5.
double bracketed_root(const double* c, int degree, double a, double b, double fa, double fb, double tol) {
    constexpr double eps = std::numeric_limits<double>::epsilon();
    // regula falsi start: good when the piece is nearly linear
    double x = a - fa * (b - a) / (fb - fa);
    if (!(x > a && x < b)) x = 0.5 * (a + b);
    const bool neg_a = fa < 0.0;
    for (int it = 0; it < 200; ++it) {
        double f, df;
        eval_with_derivative(c, degree, x, f, df);
        if (f == 0.0) return x;
        double size = std::abs(c[degree]);
        for (int i = degree - 1; i >= 0; --i) size = size * std::abs(x) + std::abs(c[i]);
        if (std::abs(f) <= 4.0 * degree * eps * size) {
            // one last Newton step, kept if it lowers |p|: the bound is pessimistic where p
            // is well conditioned, and from this close one step reaches the rounding level
            const double xn = (df != 0.0) ? x - f / df : x;
            if (xn > a && xn < b && xn != x && std::abs(poly_eval(c, degree, xn)) < std::abs(f)) return xn;
            return x;
        }
        if ((f < 0.0) == neg_a) a = x;
        else b = x;
        double xn = (df != 0.0) ? x - f / df : a;
        if (!(xn > a && xn < b)) xn = 0.5 * (a + b);  // Newton left the bracket: bisect
        const double scale = std::max(std::abs(xn), std::numeric_limits<double>::min());
        if (std::abs(xn - x) <= tol * scale || (b - a) <= 2.0 * eps * std::max(std::abs(a), std::abs(b)))
            return xn;
        x = xn;
    }
    return x;
}

int quadratic_roots(const double* c, double lo, double hi, double* roots) {
    const double a = c[2], b = c[1], k = c[0];
    const double disc = b * b - 4.0 * a * k;
    if (disc < 0.0) return 0;
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    double r0, r1;
    if (q == 0.0) {
        r0 = r1 = 0.0;
    } else {
        r0 = q / a;
        r1 = k / q;
    }
    if (r0 > r1) std::swap(r0, r1);
    int n = 0;
    if (r0 >= lo && r0 <= hi) roots[n++] = r0;
    if (r1 >= lo && r1 <= hi && (n == 0 || r1 != roots[0])) roots[n++] = r1;
    return n;
}

}  // namespace

// `tol`: relative step size at which Newton stops. Roots of derivatives only split the
// interval into monotonic pieces; an error d in a critical point changes p there by
// O(d^2) only, so they are found to 1e-9 instead of full precision (about half the work).
static int roots_impl(const double* c, int degree, double lo, double hi, double* roots, double tol) {
    while (degree > 0 && c[degree] == 0.0) --degree;
    if (degree <= 0 || !(lo <= hi)) return 0;
    if (degree == 1) {
        const double x = -c[0] / c[1];
        if (x >= lo && x <= hi) {
            roots[0] = x;
            return 1;
        }
        return 0;
    }
    if (degree == 2) return quadratic_roots(c, lo, hi, roots);
    if (degree > kMaxPolyDegree) return 0;

    double dc[kMaxPolyDegree];
    for (int i = 0; i < degree; ++i) dc[i] = c[i + 1] * double(i + 1);
    double pts[kMaxPolyDegree + 1];
    int np = 0;
    pts[np++] = lo;
    double crit[kMaxPolyDegree];
    const int nc = roots_impl(dc, degree - 1, lo, hi, crit, 1e-9);
    for (int i = 0; i < nc; ++i)
        if (crit[i] > pts[np - 1]) pts[np++] = crit[i];
    if (hi > pts[np - 1]) pts[np++] = hi;

    int n = 0;
    double fa = poly_eval(c, degree, pts[0]);
    if (fa == 0.0) roots[n++] = pts[0];
    for (int i = 0; i + 1 < np; ++i) {
        const double a = pts[i], b = pts[i + 1];
        const double fb = poly_eval(c, degree, b);
        if (fb == 0.0) {
            if (n == 0 || roots[n - 1] != b) roots[n++] = b;
        } else if (fa != 0.0 && ((fa < 0.0) != (fb < 0.0))) {
            roots[n++] = bracketed_root(c, degree, a, b, fa, fb, tol);
        }
        fa = fb;
    }
    return n;
}

bool polynomial_has_root(const double* c, int degree, double lo, double hi) {
    while (degree > 0 && c[degree] == 0.0) --degree;
    if (degree <= 0 || !(lo <= hi)) return false;
    if (degree <= 2 || degree > kMaxPolyDegree) {
        double roots[kMaxPolyDegree];
        return roots_impl(c, degree, lo, hi, roots, 2.0 * std::numeric_limits<double>::epsilon()) > 0;
    }
    double dc[kMaxPolyDegree];
    for (int i = 0; i < degree; ++i) dc[i] = c[i + 1] * double(i + 1);
    double crit[kMaxPolyDegree];
    const int nc = roots_impl(dc, degree - 1, lo, hi, crit, 1e-9);
    // the same piece ends as roots_impl: lo, the increasing critical points, hi
    double prev = lo;
    double fa = poly_eval(c, degree, lo);
    if (fa == 0.0) return true;
    for (int i = 0; i <= nc; ++i) {
        double b;
        if (i < nc) {
            if (!(crit[i] > prev)) continue;
            b = crit[i];
        } else {
            if (!(hi > prev)) break;
            b = hi;
        }
        const double fb = poly_eval(c, degree, b);
        if (fb == 0.0 || (fa < 0.0) != (fb < 0.0)) return true;
        fa = fb;
        prev = b;
    }
    return false;
}

int polynomial_pieces(const double* c, int degree, double lo, double hi, double* x, double* f) {
    while (degree > 0 && c[degree] == 0.0) --degree;
    if (degree < 3 || degree > kMaxPolyDegree || !(lo <= hi)) return 0;
    // roots_impl's top level, step for step
    double dc[kMaxPolyDegree];
    for (int i = 0; i < degree; ++i) dc[i] = c[i + 1] * double(i + 1);
    int np = 0;
    x[np++] = lo;
    double crit[kMaxPolyDegree];
    const int nc = roots_impl(dc, degree - 1, lo, hi, crit, 1e-9);
    for (int i = 0; i < nc; ++i)
        if (crit[i] > x[np - 1]) x[np++] = crit[i];
    if (hi > x[np - 1]) x[np++] = hi;
    for (int i = 0; i < np; ++i) f[i] = poly_eval(c, degree, x[i]);
    return np;
}

double polynomial_piece_root(const double* c, int degree, double a, double b, double fa, double fb) {
    while (degree > 0 && c[degree] == 0.0) --degree;
    return bracketed_root(c, degree, a, b, fa, fb, 2.0 * std::numeric_limits<double>::epsilon());
}

int polynomial_roots(const double* c, int degree, double lo, double hi, double* roots) {
    return roots_impl(c, degree, lo, hi, roots, 2.0 * std::numeric_limits<double>::epsilon());
}

}  // namespace pov::trace
