// POV-Ray 3.7's internal functions (functions.inc: `function { internal(N) }`), written from
// the formulas of its vm/fnintern.cpp (docs/functions.md lists them). a[0..2] = x, y, z,
// a[3..] = the extra parameters P0, P1, ...
#include <algorithm>
#include <cmath>

#include "scene/function.hpp"
#include "tracer/function/program.hpp"
#include "tracer/texture/noise.hpp"

namespace pov::fn {

namespace {
constexpr double kDeg = kPi / 180.0;

// Most algebraic surfaces: the polynomial r scaled by the field strength and clamped to +-10.
double field(double strength, double r) { return std::min(10.0, std::max(strength * r, -10.0)); }

// The "_2d" functions' optional surface of revolution: with sor > 0 the curve in (x, y) is
// revolved about y (x := sqrt(x^2 + z^2) - offset), then turned by `angle` degrees.
void sor2d(double sor, double offset, double angle, double& x, double& y, double z, double& x2, double& y2) {
    if (!(sor > 0.0)) return;
    const double rx = std::sqrt(x2 + z * z) - offset;
    const double th = angle * kDeg;
    if (th != 0.0) {
        const double nx = rx * std::cos(th) - y * std::sin(th);
        y = rx * std::sin(th) + y * std::cos(th);
        x = nx;
    } else {
        x = rx;
    }
    x2 = x * x;
    y2 = y * y;
}

// The cross-section norm of the helices and the spiral: 1 circle, 0 square, else the
// L(2/s) norm.
double section(double s, double u, double v) {
    if (s == 1.0) return std::sqrt(u * u + v * v);
    if (s != 0.0) {
        const double k = 2.0 / s;
        return std::pow(std::pow(std::abs(u), k) + std::pow(std::abs(v), k), s * 0.5);
    }
    return std::max(std::abs(u), std::abs(v));
}

double noise_at(double x, double y, double z, int gen) { return tex::noise(Vec3(x, y, z), gen); }
}  // namespace

double internal_function(int n, const double* a, int noise_generator) {
    double x = a[0], y = a[1], z = a[2];
    const double* P = a + 3;
    double x2 = x * x, y2 = y * y, z2 = z * z;
    switch (n) {
        case 0: {  // f_algbr_cyl1
            sor2d(P[2], P[3], P[4], x, y, z, x2, y2);
            const double r = -(x2 * std::abs(x) - x2 + y2);
            return -std::min(P[1], std::max(P[0] * r, -P[1]));
        }
        case 1: case 2: case 3: {  // f_algbr_cyl2..4
            sor2d(P[2], P[3], P[4], x, y, z, x2, y2);
            double r;
            if (n == 1) r = -(2 * x2 * x2 - 3 * x2 * y + y2 - 2 * y2 * y + y2 * y2);
            else if (n == 2) r = -(x2 * x2 + x2 * y2 - 2 * x2 * y - x * y2 + y2);
            else r = -(x2 * x2 + y2 * y2 + 2 * x2 * y2 + 3 * x2 * y - y2 * y);
            return std::min(P[1], std::max(P[0] * r, -P[1]));
        }
        case 4: {  // f_bicorn
            const double s2 = P[1] * P[1];
            const double q = x2 + z2 + 2 * P[1] * y - s2;
            return field(P[0], y2 * (s2 - (x2 + z2)) - q * q);
        }
        case 5: {  // f_bifolia
            const double r = x2 + y2 + z2;
            return field(P[0], -(r * r - P[1] * (x2 + z2) * y));
        }
        case 6: {  // f_blob
            const double h = P[0] * 0.5;
            const double r1 = std::min(1.0, ((x + h) * (x + h) + y2 + z2) * P[2] * P[2]);
            const double r2 = std::min(1.0, ((x - h) * (x - h) + y2 + z2) * P[4] * P[4]);
            return -(P[1] * (1 - r1) * (1 - r1) + P[3] * (1 - r2) * (1 - r2));
        }
        case 7: {  // f_blob2
            const double r = std::exp(-(x2 + y2 + z2) * P[1]) + std::exp(-((x - P[0]) * (x - P[0]) + y2 + z2) * P[1]);
            return P[3] - r * P[2];
        }
        case 8: {  // f_boy_surface
            const double w = 1 - z, q = x2 + y2, s2 = std::sqrt(2.0);
            const double r =
                P[1] * (64 * w * w * w * z2 * z - 48 * w * w * z2 * (3 * x2 + 3 * y2 + 2 * z2) +
                        12 * w * z * (27 * q * q - 24 * z2 * q + 36 * s2 * y * z * (y2 - 3 * x2) + 4 * z2 * z2) +
                        (9 * x2 + 9 * y2 - 2 * z2) * (-81 * q * q - 72 * z2 * q + 108 * s2 * x * z * (x2 - 3 * y2) + 4 * z2 * z2));
            return field(P[0], r);
        }
        case 9: {  // f_comma
            if (x == 0 && z == 0) x = 0.0001;
            const double th = std::atan2(z, x);
            const double s = P[0];
            const double r = std::sqrt((x + s * 0.25) * (x + s * 0.25) + z * z);
            double t = std::cos(th * 0.5) * s * 0.5 - std::sqrt((r - s * 0.75) * (r - s * 0.75) + y * y);
            t = std::min(z, t);
            const double r2 = s * 0.5 - std::sqrt((x - s * 0.5) * (x - s * 0.5) + z * z + y * y);
            return -std::max(t, r2);
        }
        case 10: case 19: case 32: {  // f_cross_ellipsoids (max), f_flange_cover (sum), f_isect_ellipsoids (min)
            const double e1 = std::exp(-(x2 * P[0] + y2 * P[0] + z2) * P[1]);
            const double e2 = std::exp(-(x2 * P[0] + y2 + z2 * P[0]) * P[1]);
            const double e3 = std::exp(-(x2 + y2 * P[0] + z2 * P[0]) * P[1]);
            const double r = n == 10 ? std::max(std::max(e1, e2), e3) : n == 19 ? e1 + e2 + e3 : std::min(std::min(e1, e2), e3);
            return P[3] - r * P[2];
        }
        case 11: return field(P[0], x2 * z2 - y);                    // f_crossed_trough
        case 12: return field(P[0], -(x2 * x - y2 * y - z));         // f_cubic_saddle
        case 13: case 43:                                            // f_cushion, f_odd
            return field(P[0], z2 * x2 - z2 * z2 - 2 * z * x2 + 2 * z2 * z + x2 - z2 - (x2 - z) * (x2 - z) - y2 * y2 -
                                   2 * x2 * y2 - y2 * z2 + 2 * y2 * z + y2);
        case 14: return field(P[0], -(x2 * x2 + 2 * x2 * z2 - 0.36 * x2 - y2 * y2 + 0.25 * y2 + z2 * z2));  // f_devils_curve
        case 15:  // f_devils_curve_2d
            sor2d(P[3], P[4], P[5], x, y, z, x2, y2);
            return field(P[0], -(x2 * (x2 - P[1] * P[1]) - y2 * (y2 - P[2] * P[2])));
        case 16: {  // f_dupin_cyclid
            const double r2 = P[5] * P[5], ph = P[2] * P[2], th = P[4] * P[4];
            const double p1 = ph - th - (P[3] + P[1]) * (P[3] + P[1]);
            const double p2 = ph - th - (P[3] - P[1]) * (P[3] - P[1]);
            const double p3 = P[3] * P[3], p4 = P[1] * P[1];
            const double r = -(p1 * p2 * (x2 * x2 + y2 * y2 + z2 * z2) + 2 * (p1 * p2 * (x2 * y2 + x2 * z2 + y2 * z2)) +
                               2 * r2 * ((-th - p3 + ph + p4) * (2 * x * P[3] + 2 * y * P[4] - r2) - 4 * P[4] * ph * y) *
                                   (x2 + y2 + z2) +
                               4 * r2 * r2 * (P[3] * x + P[4] * y) * (-r2 + P[4] * y + P[3] * x) + 4 * r2 * r2 * p4 * y2 +
                               r2 * r2 * r2 * r2);
            return field(P[0], r);
        }
        case 17: return std::sqrt(x2 * P[0] * P[0] + y2 * P[1] * P[1] + z2 * P[2] * P[2]);  // f_ellipsoid
        case 18: {  // f_enneper: POV-Ray's integer divisions (2/3, 1/4, 8/9, 2/9) are 0
            if (std::abs(z) < 0.2) z = 0.2;
            const double r = (y2 - x2) / (2 * z) + 2 * z2 / 9;
            const double r2 = (y2 - x2) / (4 * z);
            return field(P[0], -(r * r * r - 6 * r2 * r2));
        }
        case 20: return field(P[0], (y2 + z2) * (1 + (P[2] - 4 * P[1]) * x) + x2 * (1 + P[2]));  // f_folium_surface
        case 21:  // f_folium_surface_2d
            sor2d(P[3], P[4], P[5], x, y, z, x2, y2);
            return field(P[0], -(y2 * (1 + (P[2] - 4 * P[1]) * x) + x2 * (1 + P[2])));
        case 22: return field(P[0], 0.5 * x2 * x2 * x + 0.5 * x2 * x2 - (y2 + z2));  // f_glob
        case 23: {  // f_heart
            const double q = 2 * x2 + y2 + z2 - 1;
            return field(P[0], -(q * q * q - 0.1 * x2 * z2 * z - y2 * z2 * z));
        }
        case 24: {  // f_helical_torus
            double rr = std::sqrt(x2 + z2);
            if (x == 0 && z == 0) x = 0.000001;
            const double ph = std::atan2(x, z);
            double t = std::atan2(rr - P[0], y);
            const double r = std::sqrt((rr - P[0]) * (rr - P[0]) + y2);
            double th = std::fmod(ph * P[1] + t * P[2], 2 * kPi);
            if (th < 0) th += 2 * kPi;
            t = std::atan2((th - kPi) * P[8], r - P[5]);
            t = std::cos(t * P[7] + ph * P[9]) * P[3] + P[4];
            rr = P[4] + P[5] - P[0] - rr;
            th -= kPi;
            t -= std::min(std::sqrt((r - P[5]) * (r - P[5]) + th * th * P[6]), r + P[5]);
            return -std::max(rr, t);
        }
        case 25: {  // f_helix1
            const double r = std::sqrt(x2 + z2);
            if (x == 0 && z == 0) x = 0.000001;
            double th = std::fmod(std::atan2(z, x) * P[0] + y * P[1] * P[0], 2 * kPi);
            if (th < 0) th += 2 * kPi;
            double v = (th - kPi) / P[4] / (P[1] * P[0]);
            double u = r - P[3];
            double r2;
            if (P[5] == 1) {
                r2 = std::sqrt(u * u + v * v);
            } else {
                if (P[6] != 0) {
                    const double c = std::cos(P[6] * kDeg), s = std::sin(P[6] * kDeg);
                    const double nu = u * c - v * s;
                    v = u * s + v * c;
                    u = nu;
                }
                r2 = section(P[5], u, v);
            }
            return -P[2] + std::min(P[3] + r, r2);
        }
        case 26: {  // f_helix2
            const double th = y * P[1];
            const double c = std::cos(th), s = std::sin(th);
            const double dx = x - P[3] * c, dz = z - P[3] * s;
            const double u = dx * c + dz * s, v = -dx * s + dz * c;
            return section(P[5], u, v) - P[2];
        }
        case 27: case 28: {  // f_hex_x, f_hex_y
            const double s3 = std::sqrt(3.0);
            double x1 = std::abs(std::fmod(std::abs(x), s3) - s3 / 2);
            double y1 = std::abs(std::fmod(std::abs(y), 3.0) - 1.5);
            const double xx = s3 / 2 - x1, yy = 1.5 - y1;
            if (x1 * x1 + y1 * y1 > xx * xx + yy * yy) {
                x1 = xx;
                y1 = yy;
            }
            const double th = std::atan2(y1, x1);
            if (th < kPi / 6) return n == 27 ? x1 : y1;
            if (n == 27) return std::cos(kPi / 3) * x1 + std::sin(kPi / 3) * y1;
            return std::abs(-std::sin(kPi / 3) * x1 + std::cos(kPi / 3) * y1);
        }
        case 29: {  // f_hetero_mf
            const int gen = int(P[5]) & 3;
            Vec3 p(x, y, z);
            double sig = (tex::noise(p, gen) * 2 - 1) + P[3];
            p *= P[1];
            const double step = std::pow(P[1], -P[0]);
            double w = step;
            for (int i = 1; i < P[2]; ++i) {
                double inc = ((tex::noise(p, gen) * 2 - 1) + P[3]) * w;
                for (int k = int(P[4]); k > 0; --k) inc *= sig;
                sig += inc;
                p *= P[1];
                w *= step;
            }
            const double rem = P[2] - double(int(P[2]));
            if (rem != 0.0) sig += rem * ((tex::noise(p, gen) * 2 - 1) + P[3]) * w * sig;
            return sig;
        }
        case 30: {  // f_hunt_surface
            const double q = x2 + y2 + z2 - 13, w = 3 * x2 + y2 - 4 * z2 - 12;
            return field(P[0], -(4 * q * q * q + 27 * w * w));
        }
        case 31: {  // f_hyperbolic_torus
            const double R = P[1] * P[1], r = P[2] * P[2];
            return field(P[0], -(x2 * x2 + 2 * x2 * y2 - 2 * x2 * z2 - 2 * (R + r) * x2 + y2 * y2 - 2 * y2 * z2 +
                                  2 * (R - r) * y2 + z2 * z2 + 2 * (R + r) * z2 + (R - r) * (R - r)));
        }
        case 33: return field(P[0], -((y2 + z2) - P[2] * P[2] * x2 * x2 + P[2] * P[2] * P[1] * P[1] * x2));  // f_kampyle_of_eudoxus
        case 34:  // f_kampyle_of_eudoxus_2d (POV-Ray multiplies by P1*P2 here, not P1^2)
            sor2d(P[3], P[4], P[5], x, y, z, x2, y2);
            return field(P[0], -(y2 - P[2] * P[2] * x2 * x2 + P[2] * P[2] * P[1] * P[2] * x2));
        case 35: {  // f_klein_bottle
            const double s = x2 + y2 + z2;
            const double m = s - 2 * y - 1;
            return field(P[0], -((s + 2 * y - 1) * (m * m - 8 * z2) + 16 * x * z * m));
        }
        case 36: return field(P[0], -(x2 * x2 + y2 * y2 + z2 * z2 - x2 - y2 - z2 - x2 * y2 - x2 * z2 - y2 * z2 + 1));  // f_kummer_surface_v1
        case 37:  // f_kummer_surface_v2
            return field(P[0], -(x2 * x2 + y2 * y2 + z2 * z2 + P[1] * (x2 + y2 + z2) + P[2] * (x2 * y2 + x2 * z2 + y2 * z2) +
                                  P[3] * x * y * z - 1));
        case 38: return field(P[0], -(x2 * x2 - x2 + y2 + z2));  // f_lemniscate_of_gerono
        case 39:  // f_lemniscate_of_gerono_2d
            sor2d(P[3], P[4], P[5], x, y, z, x2, y2);
            return field(P[0], -(y2 - P[2] * P[2] * P[1] * P[1] * x2 + P[2] * P[2] * x2 * x2));
        case 40: {  // f_mesh1
            const double thx = kPi / P[0], phz = kPi / P[1];
            auto wire = [&](double c, double period, double h) {
                double r = std::fmod(c, period * 2);
                if (r < 0) r += period * 2;
                r = std::abs(r - period) * P[2];
                const double q = h * P[4];
                return -std::sqrt(q * q + r * r);
            };
            double t = wire(x, P[0], y - std::cos(z * phz) * P[3]);
            t = std::max(wire(x - P[0], P[0], y + std::cos(z * phz) * P[3]), t);
            t = std::max(wire(z, P[1], y + std::cos(x * thx) * P[3]), t);
            return -std::max(wire(z - P[1], P[1], y - std::cos(x * thx) * P[3]), t);
        }
        case 41: return field(P[0], -(4 * x2 * (x2 + y2 + z2) - y2 * (1 - y2 - z2)));  // f_mitre
        case 42: return field(P[0], -(y2 * y + z2 * z - 6 * y * z));                   // f_nodal_cubic
        case 44: {  // f_ovals_of_cassini
            const double q = x2 + y2 + z2 + P[1] * P[1];
            return field(P[0], -(q * q - P[3] * P[1] * P[1] * (x2 + z2) - P[2] * P[2]));
        }
        case 45: return field(P[0], -(x2 - y + z2));  // f_paraboloid
        case 46: {  // f_parabolic_torus
            const double R = P[1] * P[1], r = P[2] * P[2];
            return field(P[0], -(x2 * x2 + 2 * x2 * y2 - 2 * x2 * z - (R + r) * x2 + y2 * y2 - 2 * y2 * z + (R - r) * y2 +
                                  z2 + (R + r) * z + (R - r) * (R - r)));
        }
        case 47: return std::atan2(std::sqrt(x2 + z2), y);  // f_ph
        case 48: return field(P[0], x2 * x2 + y2 * y2 + z2 * z2 - (x2 + y2 + z2));  // f_pillow
        case 49: return -field(P[0], -((x2 * x2 - x2 * x) + y2 + z2));             // f_piriform
        case 50:  // f_piriform_2d
            sor2d(P[4], P[5], P[6], x, y, z, x2, y2);
            return field(P[0], -(y * y - P[1] * P[3] * P[3] * x2 * x - P[2] * P[3] * P[3] * x2 * x2));
        case 51: {  // f_poly4
            const double t = std::max(-5.0, P[0] + P[1] * y + P[2] * y2 + P[3] * y2 * y + P[4] * y2 * y2);
            return -t + std::sqrt(x2 + z2);
        }
        case 52: {  // f_polytubes
            const double r2 = P[1] + P[2] * y + P[3] * y2 + P[4] * y2 * y + P[5] * y2 * y2;
            double r = -10000;
            for (int i = 0; i < int(P[0]); ++i) {
                const double dx = x - r2 * std::sin(2 * kPi / P[0] * i), dz = z - r2 * std::cos(2 * kPi / P[0] * i);
                r = std::max(r, -std::sqrt(dx * dx + dz * dz));
            }
            return -r;
        }
        case 53: {  // f_quantum
            if (x == 0 && z == 0) x = 1e-6;
            double r = std::sqrt(x * x + z2);
            const double th = std::cos(std::atan2(r, y));
            r = std::sqrt(r * r + y2) * 2.0;
            const double t = r * r * std::exp(-r * 0.33333333) * (3.0 * th * th - 1);
            return (t * t - 12.0) * -0.1;
        }
        case 54: return field(P[0], -(x2 * x2 + z2 * z2 - y));  // f_quartic_paraboloid
        case 55: return field(P[0], -(x2 * x2 - z2 * z2 - y));  // f_quartic_saddle
        case 56: return field(P[0], -((x2 + z2) * y2 + P[2] * P[2] * (x2 + z2) - P[2] * P[2] * P[1] * P[1]));  // f_quartic_cylinder
        case 57: return std::sqrt(x2 + y2 + z2);  // f_r
        case 58: {  // f_ridge
            const int gen = int(P[5]) & 3;
            const Vec3 p(x, y, z);
            const double lambda = P[0], omega = P[2], off = P[3], ridge = P[4];
            const int octaves = int(P[1]);
            const double rscale = 1.0 / std::max(ridge, 1.0 - ridge), scale = 1.0 / std::max(off, 1.0 - off);
            const double resid = P[1] - double(octaves);
            double l = lambda, o = omega, tot = 1.0;
            double value = std::abs(tex::noise(p, gen) - ridge) * rscale - off;
            for (int i = 2; i <= octaves; ++i) {
                value += o * (std::abs(tex::noise(p * l, gen) - ridge) * rscale - off);
                tot += o;
                l *= lambda;
                o *= omega;
            }
            if (resid != 0.0) {
                value += o * (std::abs(tex::noise(p * l, gen) - ridge) * rscale - off) * resid;
                tot += o * resid;
            }
            return value * scale / tot;
        }
        case 59: {  // f_ridged_mf
            const int gen = int(P[5]) & 3;
            Vec3 p(x, y, z);
            auto ridged = [&](const Vec3& q) {
                const double s = P[3] - std::abs(tex::noise(q, gen) * 2.0 - 1.0);
                return s * s;
            };
            double sig = ridged(p), result = sig, freq = P[1];
            for (int i = 1; i < P[2]; ++i) {
                p *= P[1];
                const double weight = std::clamp(sig * P[4], 0.0, 1.0);
                sig = ridged(p) * weight;
                result += sig * std::pow(freq, -P[0]);
                freq *= P[1];
            }
            return result;
        }
        case 60: {  // f_rounded_box: P0 corner radius, P1..P3 half sizes
            auto out = [&](double c, double half) {
                const double inner = half - P[0];
                return std::max(c < inner ? 0.0 : c - inner, c > -inner ? 0.0 : -inner - c);
            };
            const double dx = out(x, P[1]), dy = out(y, P[2]), dz = out(z, P[3]);
            return -P[0] + std::sqrt(dx * dx + dy * dy + dz * dz) - 1e-6;
        }
        case 61: return -P[0] + std::sqrt(x2 + y2 + z2);  // f_sphere
        case 62: {  // f_spikes
            const double r = std::exp(-(x2 + y2 + z2) * P[3]) * P[4] - std::exp(-(x2 * P[0] + y2 * P[0] + z2) * P[1]) -
                             std::exp(-(x2 * P[0] + y2 + z2 * P[0]) * P[1]) - std::exp(-(x2 + y2 * P[0] + z2 * P[0]) * P[1]);
            return -r * P[2];
        }
        case 63: return -(P[0] * std::cos(P[1] * x) * std::cos(P[2] * z) * std::exp(-P[3] * (x2 + z2)) - y);  // f_spikes_2d
        case 64: {  // f_spiral
            double r = std::sqrt(x2 + z2);
            if (x == 0 && z == 0) x = 0.000001;
            r += P[0] * std::atan2(z, x) / (2 * kPi);
            double r2 = std::fmod(r, P[0]) - P[0] * 0.5;
            if (P[5] == 1) r2 = std::sqrt(r2 * r2 + y2);
            else if (P[5] != 0) {
                const double k = 2 / P[5];
                r2 = std::pow(std::pow(std::abs(r2), k) + std::pow(std::abs(y), k), 1.0 / k);
            } else {
                r2 = std::max(std::abs(r2), std::abs(y));
            }
            const double d = std::sqrt(x * x + y2 + z2);
            return -std::min(P[2] - d, P[1] - std::min(r2, d));
        }
        case 65: return field(P[0], -(x2 * y2 + x2 * z2 + y2 * z2 + x * y * z));  // f_steiners_roman
        case 66: {  // f_strophoid
            const double q = P[3] * P[3];
            return field(P[0], -((P[2] - x) * (y2 + z2) - q * P[1] * x2 - q * x2 * x));
        }
        case 67: {  // f_strophoid_2d
            sor2d(P[4], P[5], P[6], x, y, z, x2, y2);
            const double q = P[3] * P[3];
            return field(P[0], -((P[2] - x) * y2 - q * P[1] * x2 - q * x2 * x));
        }
        case 68: {  // f_superellipsoid
            const double p = 2 / P[0], m = 1 / P[1];
            return 1 - std::pow(std::pow(std::pow(std::abs(x), p) + std::pow(std::abs(y), p), P[0] * m) +
                                    std::pow(std::abs(z), 2 * m),
                                P[1] * 0.5);
        }
        case 69: return std::atan2(x, z);  // f_th
        case 70: {  // f_torus
            const double u = std::sqrt(x2 + z2) - P[0];
            return -P[1] + std::sqrt(u * u + y2);
        }
        case 71: {  // f_torus2
            const double R = P[1] * P[1], r = P[2] * P[2];
            return field(P[0], -(x2 * x2 + y2 * y2 + z2 * z2 + 2 * x2 * y2 + 2 * x2 * z2 + 2 * y2 * z2 - 2 * (R + r) * x2 +
                                  2 * (R - r) * y2 - 2 * (R + r) * z2 + (R - r) * (R - r)));
        }
        case 72: return field(P[0], -(4 * (x2 * x2 + (y2 + z2) * (y2 + z2)) + 17 * x2 * (y2 + z2) - 20 * (x2 + y2 + z2) + 17));  // f_torus_gumdrop
        case 73: return field(P[0], -(x2 - y * z2));  // f_umbrella
        case 74: return field(P[0], -(P[1] * (y - 1) + (x2 + z2) * y));  // f_witch_of_agnesi
        case 75:  // f_witch_of_agnesi_2d
            sor2d(P[3], P[4], P[5], x, y, z, x2, y2);
            return field(P[0], -(P[1] * P[1] * y + x2 * y - P[2]));
        case 76: return noise_at(x, y, z, noise_generator);            // f_noise3d
        case 78: return noise_at(x, y, z, int(P[0]) & 3);              // f_noise_generator
        default: return 0.0;
    }
}

}  // namespace pov::fn
