// The fractal patterns mandel, julia and magnet on the pattern's x-y plane (POV-Ray 3.7
// pattern/pattern.cpp: mandel*_pattern, julia*_pattern, magnet*_pattern and the exterior and
// interior colourings). See docs/textures.md, "Fractal patterns".
#include <array>
#include <cmath>

#include "tracer/texture/pattern_funcs.hpp"

namespace pov::tex {

namespace {
constexpr int kMaxExponent = 33;

// Binomial coefficients with POV-Ray's signs: row n holds C(n, k), negated where k & 2, so
// that sum_k c[k] a^(n-k) b^k over even k is Re((a + bi)^n) and over odd k is Im.
struct Binomials {
    std::array<int, (kMaxExponent + 1) * (kMaxExponent + 2) / 2> c{};
    Binomials() {
        for (int n = 0; n <= kMaxExponent; ++n) {
            int* row = &c[std::size_t(n * (n + 1) / 2)];
            row[0] = 1;
            row[n] = 1;
            const int* up = n > 0 ? &c[std::size_t((n - 1) * n / 2)] : nullptr;
            for (int k = 1; k < n; ++k) row[k] = up[k - 1] + up[k];
        }
        for (int n = 1; n <= kMaxExponent; ++n) {
            int* row = &c[std::size_t(n * (n + 1) / 2)];
            for (int k = 1; k <= n; ++k)
                if (k & 2) row[k] = -row[k];
        }
    }
};
const Binomials kBinomials;

double exterior(const FractalParams& f, int iters, double a, double b) {
    const double e = f.efactor;
    switch (f.exterior) {
        case 0: return e;
        case 1: return double(iters) / double(f.iterations);
        case 2: return a * e;
        case 3: return b * e;
        case 4: return a * a * e;
        case 5: return b * b * e;
        case 6: return std::sqrt(a * a + b * b) * e;
        case 7: {
            const unsigned m = unsigned(e);
            return m == 0 ? 0.0 : double(unsigned(iters) % m) / e;
        }
        case 8: return double(unsigned(iters) % unsigned(1.0 + e)) / e;
        default: return 0.0;
    }
}

double interior(const FractalParams& f, double a, double b, double mindist2) {
    const double i = f.ifactor;
    switch (f.interior) {
        case 0: return i;
        case 1: return std::sqrt(mindist2) * i;
        case 2: return a * i;
        case 3: return b * i;
        case 4: return a * a * i;
        case 5: return b * b * i;
        case 6: return a * a + b * b * i;  // sic: POV-Ray scales only b^2
        default: return 0.0;
    }
}

// z -> z^n + c, escape when |z|^2 > 4; z starts at (x, y); c = (x, y) for mandel.
double escape_time(double a, double b, double cr, double ci, const FractalParams& f) {
    double a2 = a * a, b2 = b * b;
    double mindist2 = a2 + b2;
    const int n = f.exponent;
    const int* bin = &kBinomials.c[std::size_t((n + 1) * n / 2)];
    for (int col = 0; col < f.iterations; ++col) {
        switch (n) {
            case 2:
                b = 2.0 * a * b + ci;
                a = a2 - b2 + cr;
                break;
            case 3:
                b = 3.0 * a2 * b - b2 * b + ci;
                a = a2 * a - 3.0 * a * b2 + cr;
                break;
            case 4:
                b = 4.0 * (a2 * a * b - a * b2 * b) + ci;
                a = a2 * a2 - 6.0 * a2 * b2 + b2 * b2 + cr;
                break;
            default: {
                double na = std::pow(a, n);
                for (int k = 2; k <= n; k += 2) na += bin[k] * std::pow(a, n - k) * std::pow(b, k);
                double nb = 0.0;
                for (int k = 1; k <= n; k += 2) nb += bin[k] * std::pow(a, n - k) * std::pow(b, k);
                a = na + cr;
                b = nb + ci;
                break;
            }
        }
        a2 = a * a;
        b2 = b * b;
        const double d2 = a2 + b2;
        if (d2 < mindist2) mindist2 = d2;
        if (d2 > 4.0) return exterior(f, col, a, b);
    }
    return interior(f, a, b, mindist2);
}

// The magnet formulas: z -> ((z^2 + c - 1) / (2z + c - 2))^2 (type 1) or the cubic form
// (type 2); escape when |z|^2 > 10000 or z is within 0.01 of 1.
double magnet_time(double a, double b, double cr, double ci, double mindist2, const FractalParams& f) {
    double a2 = a * a, b2 = b * b;
    const double c1r = cr - 1.0, c2r = cr - 2.0;
    const double c1c2r = c1r * c2r - ci * ci, c1c2i = (c1r + c2r) * ci;
    for (int col = 0; col < f.iterations; ++col) {
        double t1r, t1i, t2r, t2i;
        if (f.magnet == 1) {
            t1r = a2 - b2 + cr - 1;
            t1i = 2 * a * b + ci;
            t2r = 2 * a + cr - 2;
            t2i = 2 * b + ci;
        } else {
            t1r = a2 * a - 3 * a * b2 + 3 * (a * c1r - b * ci) + c1c2r;
            t1i = 3 * a2 * b - b2 * b + 3 * (a * ci + b * c1r) + c1c2i;
            t2r = 3 * (a2 - b2) + 3 * (a * c2r - b * ci) + c1c2r + 1;
            t2i = 6 * a * b + 3 * (a * ci + b * c2r) + c1c2i;
        }
        const double t = t2r * t2r + t2i * t2i;
        a = (t1r * t2r + t1i * t2i) / t;
        b = (t1i * t2r - t1r * t2i) / t;
        b2 = b * b;
        b = 2 * a * b;
        a = a * a - b2;
        a2 = a * a;
        b2 = b * b;
        const double d2 = a2 + b2;
        if (d2 < mindist2) mindist2 = d2;
        const double am1 = a - 1;
        if (d2 > 10000.0 || am1 * am1 + b2 < 1 / 10000.0) return exterior(f, col, a, b);
    }
    return interior(f, a, b, mindist2);
}
}  // namespace

double raw_mandel(const Vec3& p, const PatternEval& pat) { return escape_time(p.x, p.y, p.x, p.y, pat.fractal); }

double raw_julia(const Vec3& p, const PatternEval& pat) {
    return escape_time(p.x, p.y, pat.fractal.c.x, pat.fractal.c.y, pat.fractal);
}

double raw_magnet(const Vec3& p, const PatternEval& pat) {
    const FractalParams& f = pat.fractal;
    if (f.julia) return magnet_time(p.x, p.y, f.c.x, f.c.y, p.x * p.x + p.y * p.y, f);
    return magnet_time(0.0, 0.0, p.x, p.y, 10000.0, f);  // the mandel form starts at z = 0
}

}  // namespace pov::tex
