// Warps and the value pipeline of a pattern (POV-Ray 3.7 pattern/warps.cpp Warp_EPoint,
// Warp_Normal, UnWarp_Normal; pattern/pattern.cpp Evaluate_TPat).
#include "tracer/texture/pattern_eval.hpp"
#include "tracer/texture/constants.hpp"
#include "tracer/function/program.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tracer/texture/noise.hpp"

namespace pov::tex {

namespace {
constexpr double kCoordinateLimit = 1.0e17;

Turbulence turb_of(const TurbulenceParams& t) { return Turbulence{t.octaves, t.omega, t.lambda}; }

// Angle of (x, z) from +x towards +z, in [0, 2 pi) (the warps' theta).
double xz_angle(double x, double z, double len) {
    if (z == 0.0) return x > 0.0 ? 0.0 : std::numbers::pi;
    double theta = std::acos(x / len);
    if (z < 0.0) theta = kTwoPi - theta;
    return theta;
}

double dist_scale(double v, double len, double e) {
    if (e == 1.0) return v * len;
    if (e != 0.0) return v * std::pow(len, e);
    return v;
}

// The mapping warps' output: (u, v, w) turned to the orientation o.
Vec3 orient(const Vec3& o, double x, double y, double z) {
    return {o.x * z + o.y * x + o.z * x, o.x * y + o.y * -z + o.z * y, o.x * -x + o.y * y + o.z * z};
}

void black_hole(Vec3& p, const Warp& w) {
    Vec3 c = w.vector;
    if (w.offset != Vec3(0.0)) {  // repeat
        constexpr double eps = 1e-10;
        int b[3] = {0, 0, 0};
        for (int i = 0; i < 3; ++i)
            if (w.offset[i] >= eps) b[i] = int(std::floor(p[i] / w.offset[i]));
        if (w.turb.amount != Vec3(0.0)) {
            const int seed = hash3d(b[0], b[1], b[2]);
            for (int i = 0; i < 3; ++i) c[i] += pattern_rand(seed + i) * w.turb.amount[i];
        }
        for (int i = 0; i < 3; ++i) c[i] += w.offset[i] * b[i];
    }
    Vec3 d = p - c;
    double len = glm::length(d);
    if (len >= w.radius) return;
    len = (w.radius - len) / w.radius;
    double s = std::pow(len, w.falloff) * w.strength;
    if (s > 1.0) s = 1.0;
    p += d * (w.inverse ? -s : s);
}
}  // namespace

namespace {
thread_local const ShadingContext* t_context = nullptr;
}
const ShadingContext* shading_context() { return t_context; }
ShadingScope::ShadingScope(const ShadingContext* c) : prev_(t_context) { t_context = c; }
ShadingScope::~ShadingScope() { t_context = prev_; }

PatternEval::PatternEval(const Pattern& p, int scene_noise_generator) {
    type = p.type;
    const PatternFunctions& f = pattern_functions(p.type);
    fn = f.value;
    normal_fn = f.normal;
    const PatternInfo& info = pattern_info(p.type);
    switch (p.type) {
        case PatternType::gradient: vec = p.gradient; break;
        case PatternType::brick: vec = p.brick_size; break;
        case PatternType::crackle: vec = p.crackle_form; break;
        default: break;
    }
    mortar = double(float(p.mortar - 2.0e-10));
    metric = p.crackle_metric;
    offset = p.crackle_offset;
    solid = p.crackle_solid;
    c0 = p.control0;
    c1 = p.control1;
    arms = p.arms;
    tiling = p.tiling;
    materials = p.materials;
    agate_turb = p.agate_turb;
    facets_size = p.facets_size;
    facets_coords = p.facets_coords;
    facets_metric = p.facets_metric;
    image = p.image.get();
    if (p.function) {
        fn::CompileOptions o;
        o.noise_generator = p.noise_generator != 0 ? p.noise_generator : scene_noise_generator;
        function = fn::compile(*p.function, o);
    }
    fractal = p.fractal;
    density = p.density.get();
    object = p.object;
    interpolate = p.interpolate;
    slope = p.slope;
    for (int i = 0; i < 3; ++i) {  // POV-Ray's shortcut for an axis-aligned slope or altitude
        if (slope_base == 0 && std::abs(slope.slope[i]) == 1.0) slope_base = slope.slope[i] > 0 ? i + 1 : -(i + 1);
        if (altit_base == 0 && std::abs(slope.altitude[i]) == 1.0) altit_base = slope.altitude[i] > 0 ? i + 1 : -(i + 1);
    }
    noise_generator = p.noise_generator != 0 ? p.noise_generator : scene_noise_generator;
    frequency = double(float(p.frequency));
    phase = double(float(p.phase));
    wave = p.wave;
    exponent = double(float(p.exponent));
    has_turb_params = p.has_turbulence;
    turb = p.turbulence;
    turbulence = p.has_turbulence && !(info.flags & kTurbInside) && p.turbulence.amount != Vec3(0.0);
    for (const Warp& w : p.warps) {
        WarpEval e;
        e.kind = w.kind;
        e.w = w;
        if (w.kind == Warp::Kind::Transform) {
            e.inv = w.transform.inv;
            e.m = w.transform.m;
            any_transform_warp = true;
        }
        if (w.kind == Warp::Kind::Repeat) {
            e.axis = w.vector.x != 0.0 ? 0 : (w.vector.y != 0.0 ? 1 : 2);
            e.width = float(w.vector[e.axis]);
        }
        warps.push_back(e);
    }
}

Vec3 PatternEval::warp(const Vec3& world) const {
    Vec3 p = world;
    for (const WarpEval& e : warps) {
        switch (e.kind) {
            case Warp::Kind::Transform: {
                // e.inv * <p, 1> without the fourth row, summed as glm sums it:
                // (c0 x + c1 y) + (c2 z + c3), the same to the bit
                const Mat4& m = e.inv;
                p = Vec3((m[0][0] * p.x + m[1][0] * p.y) + (m[2][0] * p.z + m[3][0]),
                         (m[0][1] * p.x + m[1][1] * p.y) + (m[2][1] * p.z + m[3][1]),
                         (m[0][2] * p.x + m[1][2] * p.y) + (m[2][2] * p.z + m[3][2]));
                break;
            }
            case Warp::Kind::Turbulence: {
                const Vec3 d = dturbulence(p, turb_of(e.w.turb));
                p += d * e.w.turb.amount;
                break;
            }
            case Warp::Kind::Repeat: {
                // POV-Ray keeps the width and the block number in single precision.
                const int a = e.axis;
                const float blk = float(std::floor(p[a] / double(e.width)));
                Vec3 r = p;
                r[a] = p[a] - double(blk * e.width);
                if (int(blk) & 1) {
                    r *= e.w.flip;
                    if (e.w.flip[a] < 0.0) r[a] = double(e.width) + r[a];
                }
                r += double(blk) * e.w.offset;
                p = r;
                break;
            }
            case Warp::Kind::BlackHole: black_hole(p, e.w); break;
            case Warp::Kind::Cylindrical: {
                const double len = std::sqrt(p.x * p.x + p.z * p.z);
                if (len == 0.0) break;
                const double theta = dist_scale(xz_angle(p.x, p.z, len) / kTwoPi, len, e.w.dist_exp);
                p = orient(e.w.vector, theta, p.y, len);
                break;
            }
            case Warp::Kind::Spherical: {
                const double dist = glm::length(p);
                if (dist == 0.0) break;
                const Vec3 u = p / dist;
                double phi = 0.5 + std::asin(u.y) / std::numbers::pi;
                const double len = std::sqrt(u.x * u.x + u.z * u.z);
                double theta = len == 0.0 ? 0.0 : xz_angle(u.x, u.z, len) / kTwoPi;
                theta = dist_scale(theta, dist, e.w.dist_exp);
                phi = dist_scale(phi, dist, e.w.dist_exp);
                p = orient(e.w.vector, theta, phi, dist);
                break;
            }
            case Warp::Kind::Toroidal: {
                double len = std::sqrt(p.x * p.x + p.z * p.z);
                if (len == 0.0) break;
                double theta = -xz_angle(p.x, p.z, len);
                const double x = len - e.w.major_radius;
                len = std::sqrt(x * x + p.y * p.y);
                double phi = std::acos(-x / len);
                if (p.y > 0.0) phi = kTwoPi - phi;
                theta /= -kTwoPi;
                phi /= kTwoPi;
                theta = dist_scale(theta, len, e.w.dist_exp);
                phi = dist_scale(phi, len, e.w.dist_exp);
                p = orient(e.w.vector, theta, phi, len);
                break;
            }
            case Warp::Kind::Planar:
                p = orient(e.w.vector, p.x, p.y, e.w.plane_offset);
                break;
        }
    }
    if (turbulence) p += dturbulence(p, turb_of(turb)) * turb.amount;
    for (int i = 0; i < 3; ++i) p[i] = std::clamp(p[i], -kCoordinateLimit, kCoordinateLimit);
    return p;
}

double apply_wave(double v, WaveType wave, double exponent) {
    switch (wave) {
        case WaveType::Ramp: return v;
        case WaveType::Sine: return (1.0 + cycloidal(v)) * 0.5;
        case WaveType::Triangle: return triangle_wave(v);
        case WaveType::Scallop: return std::abs(cycloidal(v * 0.5));
        case WaveType::Cubic: return v * v * (-2.0 * v + 3.0);
        case WaveType::Poly: return std::pow(v, exponent);
    }
    return v;
}

double shape_value(double v, const PatternEval& pat) {
    if (pat.frequency != 0.0) v = std::fmod(v * pat.frequency + pat.phase, 1.00001);
    if (v < 0.0) v -= std::floor(v);
    return apply_wave(v, pat.wave, pat.exponent);
}

double PatternEval::value(const Vec3& p) const { return shape_value(fn(p, *this), *this); }

namespace {
// transpose(m) * <v, 0> without forming the transpose, summed as glm's mat4 * vec4 sums
// ((c0 x + c1 y) + (c2 z + c3 0)), so the result is the same to the bit.
inline Vec3 transpose_times(const Mat4& m, const Vec3& v) {
    return Vec3((m[0][0] * v.x + m[0][1] * v.y) + m[0][2] * v.z, (m[1][0] * v.x + m[1][1] * v.y) + m[1][2] * v.z,
                (m[2][0] * v.x + m[2][1] * v.y) + m[2][2] * v.z);
}
}  // namespace

Vec3 PatternEval::warp_normal(const Vec3& n, bool no_scale) const {
    Vec3 r = no_scale ? n : glm::normalize(n);
    if (!any_transform_warp) return r;
    for (const WarpEval& e : warps)
        if (e.kind == Warp::Kind::Transform) r = transpose_times(e.m, r);
    return no_scale ? r : glm::normalize(r);
}

Vec3 PatternEval::unwarp_normal(const Vec3& n, bool no_scale) const {
    Vec3 r = no_scale ? n : glm::normalize(n);
    if (!any_transform_warp) return r;
    for (auto it = warps.rbegin(); it != warps.rend(); ++it)
        if (it->kind == Warp::Kind::Transform) r = transpose_times(it->inv, r);
    return no_scale ? r : glm::normalize(r);
}

}  // namespace pov::tex
