// The patterns that need no noise, and the table of every pattern's functions. Formulas from
// POV-Ray 3.7 source/backend/pattern/pattern.cpp (the <name>_pattern functions).
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "tracer/texture/pattern_funcs.hpp"
#include "tracer/texture/constants.hpp"
#include "tracer/texture/noise.hpp"

namespace pov::tex {

namespace {

// POV-Ray's FLOOR macro (texture.h): floor for x >= 0, -floor(-x) - 1 below (so a negative
// whole number goes one lower).
double pov_floor(double x) { return x >= 0.0 ? std::floor(x) : (0.0 - std::floor(0.0 - x) - 1.0); }

// Fractional part after a C cast to int, made positive (brick_pattern).
double brick_frac(double t) {
    double f = t - std::trunc(t);
    if (f < 0.0) f += 1.0;
    return f;
}

// d < 0 gives 1, d > 1 gives 0, else 1 - d (spherical, cylindrical, planar, boxed).
double falloff(double d) {
    if (d < 0.0) return 1.0;
    if (d > 1.0) return 0.0;
    return 1.0 - d;
}
}  // namespace

double raw_average(const Vec3&, const PatternEval&) { return 0.0; }  // see PigmentEval

double raw_boxed(const Vec3& p, const PatternEval&) {
    return falloff(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}));
}

double raw_brick(const Vec3& q, const PatternEval& pat) {
    const double fudge = kEps + pat.mortar;
    const double x = q.x + fudge, y = q.y + fudge, z = q.z + fudge;
    const double w = pat.vec.x, h = pat.vec.y, d = pat.vec.z;
    const double mw = pat.mortar / w, mh = pat.mortar / h, md = pat.mortar / d;
    if (brick_frac(y / h) <= mh) return 0.0;
    const double by = brick_frac((y / h) * 0.5);
    const double bx = brick_frac(x / w);
    if (bx <= mw && by <= 0.5) return 0.0;
    const double bx2 = brick_frac(x / w + 0.5);
    if (bx2 <= mw && by > 0.5) return 0.0;
    const double bz = brick_frac(z / d);
    if (bz <= md && by > 0.5) return 0.0;
    const double bz2 = brick_frac(z / d + 0.5);
    if (bz2 <= md && by <= 0.5) return 0.0;
    return 1.0;
}

// Cell parity. POV-Ray 3.7 adds EPSILON before flooring (3.6 added 1e-3): faces on integer
// planes (y = +-1e-17) stay in one cell.
double raw_checker(const Vec3& p, const PatternEval&) {
    const double s = std::floor(p.x + kEps) + std::floor(p.y + kEps) + std::floor(p.z + kEps);
    return (static_cast<long long>(s) & 1) ? 1.0 : 0.0;
}

double raw_cubic(const Vec3& p, const PatternEval&) {
    const double x = p.x, y = p.y, z = p.z;
    const double ax = std::abs(x), ay = std::abs(y), az = std::abs(z);
    if (x >= 0 && x >= ay && x >= az) return 0.0;
    if (y >= 0 && y >= ax && y >= az) return 1.0;
    if (z >= 0 && z >= ax && z >= ay) return 2.0;
    if (x < 0 && x <= -ay && x <= -az) return 3.0;
    if (y < 0 && y <= -ax && y <= -az) return 4.0;
    return 5.0;
}

double raw_cylindrical(const Vec3& p, const PatternEval&) { return falloff(std::sqrt(p.x * p.x + p.z * p.z)); }

// p . axis, reduced with fmod above 1 (negative values pass through to the wave step).
double raw_gradient(const Vec3& p, const PatternEval& pat) {
    double v = glm::dot(p, pat.vec);
    if (v > 1.0) v = std::fmod(v, 1.0);
    return v;
}

double raw_hexagon(const Vec3& p, const PatternEval&) {
    constexpr double xfactor = 0.5, zfactor = 0.866025404;
    const double x = std::abs(p.x);
    const double z = p.z < 0.0 ? 5.196152424 - std::abs(p.z) : p.z;
    double xs = x / xfactor, zs = z / zfactor;
    xs -= std::floor(xs / 6.0) * 6.0;
    zs -= std::floor(zs / 6.0) * 6.0;
    const int xm = int(pov_floor(xs)) % 6;
    const int zm = int(pov_floor(zs)) % 6;
    switch (xm) {
        case 0: case 5:
            return (zm == 0 || zm == 5) ? 0.0 : (zm <= 2 ? 1.0 : 2.0);
        case 2: case 3:
            return zm <= 1 ? 2.0 : (zm <= 3 ? 0.0 : 1.0);
        default: {
            double xl = xs - xm;
            const double zl = zs - zm;
            if (((xm + zm) % 2) == 1) xl = 1.0 - xl;
            if (xl == 0.0) xl = 0.0001;
            if (zl / xl < 1.0) return (zm == 0 || zm == 3) ? 0.0 : ((zm == 2 || zm == 5) ? 1.0 : 2.0);
            return (zm == 0 || zm == 3) ? 2.0 : ((zm == 2 || zm == 5) ? 0.0 : 1.0);
        }
    }
}

double raw_leopard(const Vec3& p, const PatternEval&) {
    const double t = (std::sin(p.x) + std::sin(p.y) + std::sin(p.z)) / 3.0;
    return t * t;
}

// object (pattern.cpp, object_pattern): 1 inside the object, else 0.
double raw_object(const Vec3& p, const PatternEval& pat) { return pat.object && pat.object->inside(p) ? 1.0 : 0.0; }

double raw_onion(const Vec3& p, const PatternEval&) { return std::fmod(glm::length(p), 1.0); }

double raw_planar(const Vec3& p, const PatternEval&) { return falloff(std::abs(p.y)); }

double raw_quilted(const Vec3& p, const PatternEval& pat) {
    Vec3 v(p.x - pov_floor(p.x) - 0.5, p.y - pov_floor(p.y) - 0.5, p.z - pov_floor(p.z) - 0.5);
    const double t = glm::length(v);
    const double it = 1.0 - t;
    const double c = (t * t * t + 3.0 * t * it * it * pat.c0 + 3.0 * t * t * it * pat.c1) * 1.154700538;
    v *= c;
    return (std::abs(v.x) + std::abs(v.y) + std::abs(v.z)) / 3.0;
}

double raw_radial(const Vec3& p, const PatternEval&) {
    if (std::abs(p.x) < 0.001 && std::abs(p.z) < 0.001) return 0.25;
    return 0.25 + (std::atan2(p.x, p.z) + std::numbers::pi) / kTwoPi;
}

double raw_spherical(const Vec3& p, const PatternEval&) { return falloff(glm::length(p)); }

namespace {
// The spiral value without the turbulence term: z + r + arms * angle / 2 pi.
double spiral_base(const Vec3& p, const PatternEval& pat, double& rad) {
    rad = std::sqrt(p.x * p.x + p.y * p.y);
    double phi = 0.0;
    if (rad != 0.0)
        phi = p.x < 0.0 ? 3.0 * std::numbers::pi / 2.0 - std::asin(p.y / rad)
                        : std::numbers::pi / 2.0 + std::asin(p.y / rad);
    return p.z + rad + double(pat.arms) * phi / kTwoPi;
}
double spiral_turb(const Vec3& p, const PatternEval& pat) {
    if (!pat.has_turb_params || pat.turb.amount.x == 0.0) return 0.0;
    return pat.turb.amount.x * turbulence(p, Turbulence{pat.turb.octaves, pat.turb.omega, pat.turb.lambda},
                                          pat.noise_generator);
}
}  // namespace

double raw_spiral1(const Vec3& p, const PatternEval& pat) {
    double rad;
    return spiral_base(p, pat, rad) + spiral_turb(p, pat);
}

double raw_spiral2(const Vec3& p, const PatternEval& pat) {
    double rad;
    const double s = spiral_base(p, pat, rad) + spiral_turb(p, pat);
    return triangle_wave(rad) + triangle_wave(s);
}

double raw_square(const Vec3& p, const PatternEval&) {
    const int x = int(std::floor(p.x)), z = int(std::floor(p.z));
    if (x & 1) return (z & 1) ? 2.0 : 3.0;
    return (z & 1) ? 1.0 : 0.0;
}

double raw_triangular(const Vec3& p, const PatternEval&) {
    constexpr double kSqrt3 = 1.7320508075688772935274463415059;
    constexpr double kSqrt3_2 = 0.86602540378443864676372317075294;
    double xs = p.x - 3.0 * std::floor(p.x / 3.0);
    double zs = p.z - kSqrt3 * std::floor(p.z / kSqrt3);
    const int a = int(std::floor(xs));
    xs -= a;
    const bool b = !(zs < kSqrt3_2);
    if (b) zs = kSqrt3 - zs;
    const double k = 1.0 - xs;
    double answer = 1.0;
    if (xs != 0.0 && k != 0.0) {
        const double s1 = zs / xs, s2 = zs / k;
        switch ((s1 < kSqrt3 ? 1 : 0) + (s2 < kSqrt3 ? 2 : 0)) {
            case 3: answer = 0.0; break;
            case 2: answer = 1.0; break;
            case 1: answer = 3.0; break;
            default: answer = 0.0; break;
        }
    }
    const int mask = int(answer);
    answer = (mask & 1) ? std::fmod(answer + 2.0 * a, 6.0) : std::fmod(6.0 + answer - 2.0 * a, 6.0);
    if (b) answer = 5.0 - answer;
    return answer;
}

const PatternFunctions& pattern_functions(PatternType t) {
    static const std::array<PatternFunctions, std::size_t(PatternType::Count)> table = {{
        {nullptr, nullptr},
#define POVTRACE_PATTERN_FN(name, wave, flags) {&raw_##name, special_normal<PatternType::name>},
        POVTRACE_PATTERNS(POVTRACE_PATTERN_FN)
#undef POVTRACE_PATTERN_FN
    }};
    return table[std::size_t(t)];
}

}  // namespace pov::tex
