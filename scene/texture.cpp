#include "scene/texture.hpp"

#include <cmath>

namespace pov {

// POV-Ray's blend-map search: at or above the last value -> last entry; otherwise the first
// entry whose value is >= v, blended with its predecessor; an exact hit on an entry's value
// takes that entry unblended (so two entries at one value make a sharp step).
RGBFT ColorMap::eval(double v) const {
    if (entries.empty()) return RGBFT();
    const size_t last = entries.size() - 1;
    if (v >= entries[last].value) return entries[last].color;
    size_t cur = 0;
    size_t prev = 0;
    while (v > entries[cur].value) {
        prev = cur;
        ++cur;
    }
    if (v == entries[cur].value || prev == cur) return entries[cur].color;
    const double span = entries[cur].value - entries[prev].value;
    const double w = (v - entries[prev].value) / span;
    // POV-Ray computes cur*w + prev*(1-w) on all five channels.
    const RGBFT& a = entries[prev].color;
    const RGBFT& b = entries[cur].color;
    return {b.rgb * w + a.rgb * (1.0 - w), b.filter * w + a.filter * (1.0 - w),
            b.transmit * w + a.transmit * (1.0 - w)};
}

namespace {

// Checker cell parity. POV-Ray 3.6 added SMALL_TOLERANCE (1e-3) before flooring; 3.7 adds
// EPSILON (1e-10): measured on POV-Ray 3.7.0 renders, x = -1e-9 lies in cell -1 and
// x = -1e-11 in cell 0. The offset keeps faces on integer planes (y = +-1e-17) in one cell.
int checker_parity(const Vec3& p) {
    constexpr double eps = 1e-10;
    const double s = std::floor(p.x + eps) + std::floor(p.y + eps) + std::floor(p.z + eps);
    return static_cast<int>(static_cast<long long>(s) & 1);
}

// gradient: p . axis (axis normalised, as POV-Ray's parser does: `gradient 2*x` == `gradient x`),
// reduced with fmod when above 1, then the general pattern wave step with frequency 1, phase 0:
// fmod(v, 1.00001) and negative values wrapped into [0, 1).
double gradient_value(const Vec3& p, const Vec3& axis) {
    const double len = glm::length(axis);
    const Vec3 a = len > 0.0 ? axis / len : axis;
    double v = glm::dot(p, a);
    if (v > 1.0) v = std::fmod(v, 1.0);
    v = std::fmod(v, 1.00001);
    if (v < 0.0) v -= std::floor(v);
    return v;
}

// No colour_map on a gradient: POV-Ray ramps from black to white.
RGBFT default_ramp(double v) { return RGBFT(RGB(v)); }

}  // namespace

RGBFT Pigment::eval(const Vec3& world_point) const {
    switch (kind) {
        case PatternKind::Solid:
            return color;
        case PatternKind::Checker: {
            const Vec3 p = transform.inv_point(world_point);
            return checker[checker_parity(p)];
        }
        case PatternKind::Gradient: {
            const Vec3 p = transform.inv_point(world_point);
            const double v = gradient_value(p, gradient_axis);
            return has_map ? map.eval(v) : default_ramp(v);
        }
        case PatternKind::Unsupported:
            break;
    }
    // The parser reports unsupported patterns at their location before rendering starts;
    // POV-Ray's default pigment is black.
    return RGBFT();
}

}  // namespace pov
