// Patterns that read more than the point: pigment_pattern (a pigment's grey value),
// density_file (a df3 voxel file), slope and aoi (the surface normal and the ray, from the
// ShadingContext). POV-Ray 3.7
// pattern/pattern.cpp: pigment_pattern, slope_pattern, aoi_pattern.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "tracer/texture/density_file.hpp"
#include "tracer/texture/constants.hpp"
#include "tracer/texture/material.hpp"
#include "tracer/texture/pattern_funcs.hpp"

namespace pov::tex {

namespace {

// POV-Ray's wrap of a slope value into [0, 1): exactly 1 stays just below 1.
double wrap_unit(double v, bool near_one) {
    if (near_one) return v - kEps;
    return v < 0.0 ? 1.0 + std::fmod(v, 1.0) : std::fmod(v, 1.0);
}

double axis_or_dot(const Vec3& v, int base, const Vec3& dir) {
    if (base > 0) return v[base - 1];
    if (base < 0) return -v[-base - 1];
    return glm::dot(v, dir);
}
}  // namespace

// Colour::greyscale() of POV-Ray 3.7: 0.297 R + 0.589 G + 0.114 B.
double raw_pigment_pattern(const Vec3& p, const PatternEval& pat) {
    if (!pat.pigment) return 0.0;
    const RGBFT c = pat.pigment->eval(p);
    return 0.297 * c.rgb.r + 0.589 * c.rgb.g + 0.114 * c.rgb.b;
}

double raw_slope(const Vec3& p, const PatternEval& pat) {
    const ShadingContext* ctx = shading_context();
    if (!ctx) return 0.0;
    const SlopeParams& s = pat.slope;
    double v1;
    if (s.point_at) v1 = glm::dot(ctx->normal, glm::normalize(s.slope - ctx->point));
    else v1 = axis_or_dot(ctx->normal, pat.slope_base, s.slope);
    v1 = std::clamp(v1, -1.0, 1.0);
    v1 = std::asin(v1) / std::numbers::pi * 2.0;
    v1 = (v1 + 1.0) * 0.5;
    if (s.slope_mod.y != 0.0) v1 = (v1 - s.slope_mod.x) / s.slope_mod.y;
    if (s.altit_len == 0.0) return wrap_unit(v1, v1 == 1.0);
    double v2 = axis_or_dot(p, pat.altit_base, s.altitude);
    if (s.altit_mod.y != 0.0) v2 = (v2 - s.altit_mod.x) / s.altit_mod.y;
    const double v = s.slope_len * v1 + s.altit_len * v2;
    return wrap_unit(v, v - 1.0 < kEps && v >= 1.0);
}

double raw_density_file(const Vec3& p, const PatternEval& pat) {
    return pat.density ? pat.density->sample(p, pat.interpolate) : 0.0;
}

double raw_aoi(const Vec3&, const PatternEval&) {
    const ShadingContext* ctx = shading_context();
    if (!ctx) return 0.0;
    const double c = std::clamp(glm::dot(glm::normalize(ctx->normal), glm::normalize(ctx->ray_dir)), -1.0, 1.0);
    return std::acos(c) / std::numbers::pi;
}

}  // namespace pov::tex
