// Q(a, x) by series below a + 1 and by continued fraction above (the Numerical Recipes
// formulation, section 6.2), inverted by bisection.
#include "tracer/render/chi_square.hpp"

#include <algorithm>
#include <cmath>

namespace pov::trace {

namespace {
// Regularized incomplete gamma functions (series below a + 1, continued fraction above).
double gamma_p_series(double a, double x) {
    double sum = 1.0 / a, term = sum, ap = a;
    for (int i = 0; i < 1000; ++i) {
        ap += 1.0;
        term *= x / ap;
        sum += term;
        if (std::abs(term) < std::abs(sum) * 1e-15) break;
    }
    return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}
double gamma_q_fraction(double a, double x) {
    // Lentz's method for the continued fraction of Q(a, x).
    const double tiny = 1e-300;
    double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
    for (int i = 1; i < 1000; ++i) {
        const double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        if (std::abs(d) < tiny) d = tiny;
        c = b + an / c;
        if (std::abs(c) < tiny) c = tiny;
        d = 1.0 / d;
        const double del = d * c;
        h *= del;
        if (std::abs(del - 1.0) < 1e-15) break;
    }
    return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}
double gamma_q(double a, double x) {
    if (x <= 0.0) return 1.0;
    return x < a + 1.0 ? 1.0 - gamma_p_series(a, x) : gamma_q_fraction(a, x);
}
}  // namespace

double chi_square_inverse_upper(double df, double y) {
    if (!(df > 0.0) || !(y > 0.0) || !(y < 1.0)) return 0.0;
    const double a = 0.5 * df;
    double lo = 0.0, hi = std::max(1.0, df);
    while (gamma_q(a, 0.5 * hi) > y && hi < 1e6) hi *= 2.0;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (gamma_q(a, 0.5 * mid) > y) lo = mid;
        else hi = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace pov::trace
