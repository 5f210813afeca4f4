#include "tracer/render/optics.hpp"

#include <cmath>
#include <numbers>

#include "tracer/render/constants.hpp"

namespace pov::trace {

RGB reflectivity(const Reflection& r, double c, double ior_ratio, double& weight) {
    if (!r.fresnel) {
        weight *= glm::max(max3(r.max), max3(r.min));
        // The falloff exponent is skipped when it is 1 (POV-Ray avoids pow there).
        const double frac =
            std::abs(r.falloff - 1.0) > kEpsilon ? std::pow(1.0 - c, r.falloff) : 1.0 - c;
        if (std::abs(frac) < kEpsilon) return r.min;
        if (std::abs(frac - 1.0) < kEpsilon) return r.max;
        return frac * r.max + (1.0 - frac) * r.min;
    }
    // Unpolarised Fresnel with g = sqrt(n^2 + c^2 - 1) (Cook & Torrance form).
    RGB out;
    const double sqx = ior_ratio * ior_ratio + c * c - 1.0;
    if (sqx > 0.0) {
        const double g = std::sqrt(sqx);
        double f = 0.5 * ((g - c) * (g - c)) / ((g + c) * (g + c));
        const double a = c * (g + c) - 1.0;
        const double b = c * (g - c) + 1.0;
        f *= 1.0 + (a * a) / (b * b);
        f = glm::clamp(f, 0.0, 1.0);
        out = f * r.max + (1.0 - f) * r.min;
    } else {
        out = r.max;
    }
    weight *= max3(out);
    return out;
}

RGB metallic_tint(double metallic, double cos_angle, const RGB& pigment) {
    const double x = std::abs(std::acos(glm::clamp(cos_angle, -1.0, 1.0))) / (std::numbers::pi / 2.0);
    double fr = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903;
    fr = glm::clamp(fr, 0.0, 1.0);
    return RGB(1.0) + (metallic * (1.0 - fr)) * (pigment - RGB(1.0));
}

Vec3 reflection_direction(const Vec3& d, const Vec3& normal, const Vec3& raw_normal) {
    Vec3 dir = d - 2.0 * glm::dot(d, normal) * normal;
    const double below = glm::dot(dir, raw_normal);
    if (below < 0.0) {
        if (glm::dot(dir, normal) < 0.0) dir = d - 2.0 * glm::dot(d, raw_normal) * raw_normal;
        else dir += (-2.0 * below) * raw_normal;
    }
    return glm::normalize(dir);
}

bool refract_direction(const Vec3& d, const Vec3& n_facing, double eta, Vec3& out) {
    const double n = -glm::dot(d, n_facing);
    const double t = 1.0 + eta * eta * (n * n - 1.0);
    if (t < 0.0) return false;
    out = eta * d + (eta * n - std::sqrt(t)) * n_facing;
    return true;
}

RGB interior_fade(const Interior& in, double distance) {
    if (std::abs(in.fade_distance) <= kEpsilon) return RGB(1.0);
    if (in.fade_power >= 1000.0)
        return glm::exp(-(RGB(1.0) - in.fade_color) * (distance / in.fade_distance));
    // fade_power 0 gives 1 + 1 = 2 here, exactly as POV-Ray (half the light passes).
    const double att = 1.0 + std::pow(distance / in.fade_distance, in.fade_power);
    return in.fade_color + (RGB(1.0) - in.fade_color) / att;
}

namespace {
// x^t for the tightness exponents: 0, 1 and 2 exactly as pow gives them; other small whole
// numbers by repeated squaring (within an ulp or two of pow, and several times faster: a
// spotlight's tightness is computed for every shadow ray and every media sample it lights).
double tightness_pow(double x, double t) {
    if (t == 0.0) return 1.0;
    if (t == 1.0) return x;
    if (t > 0.0 && t <= 64.0 && t == std::floor(t)) {
        unsigned n = unsigned(t);
        double r = 1.0, b = x;
        for (;;) {
            if (n & 1u) r *= b;
            n >>= 1u;
            if (!n) return r;
            b *= b;
        }
    }
    return std::pow(x, t);
}
}  // namespace

double spotlight_factor(double cos_theta, double tightness, double cos_radius, double cos_falloff) {
    if (cos_theta <= 0.0) return 0.0;
    double s = 1.0;
    if (cos_radius > 0.0 && cos_theta < cos_radius) {
        // Hermite smoothstep between the falloff and radius cones (nothing outside the falloff).
        if (cos_theta < cos_falloff) return 0.0;
        s = (cos_theta - cos_falloff) / (cos_radius - cos_falloff);
        return tightness_pow(cos_theta, tightness) * ((3.0 - 2.0 * s) * s * s);
    }
    return tightness_pow(cos_theta, tightness);
}

double cylinder_factor(double from_axis, double tightness, double radius, double falloff) {
    if (!(from_axis < falloff)) return 0.0;
    const double dist = 1.0 - from_axis / falloff;
    double a = tightness_pow(dist, tightness);
    if (radius > 0.0 && from_axis > radius) {
        const double hi = 1.0 - radius / falloff;  // 0 at the falloff, 1 at the radius
        if (dist < hi) {
            const double s = dist / hi;
            a *= (3.0 - 2.0 * s) * s * s;
        }
    }
    return a;
}

double light_fade(const Light& l, double distance) {
    if (l.fade_power > 0.0 && std::abs(l.fade_distance) > kEpsilon)
        return 2.0 / (1.0 + std::pow(distance / l.fade_distance, l.fade_power));
    return 1.0;
}

}  // namespace pov::trace
