#pragma once
// The render form of a pattern: POV-Ray 3.7's Warp_EPoint and Evaluate_TPat
// (pattern/warps.cpp, pattern/pattern.cpp) over parameters prepared once per scene.
#include <vector>

#include "scene/pattern.hpp"

namespace pov::fn { class Program; }

namespace pov::tex {

struct PatternEval;
struct PigmentEval;  // material.hpp
struct DensityFile;  // density_file.hpp
struct WaveTable;    // noise.hpp

// What the surface offers the few patterns that look beyond the point (slope, aoi,
// uv_mapping): POV-Ray passes its Intersection and Ray to every pattern; povtrace sets this
// per shading point instead (ShadingScope), so the pattern functions keep one signature.
struct ShadingContext {
    Vec3 point{0.0};       // world intersection point
    Vec3 normal{0.0, 1.0, 0.0};  // unit normal facing the ray (POV-Ray's PNormal before the layers)
    Vec3 ray_dir{0.0, 0.0, 1.0};
    Vec2 uv{0.0};          // the shape's uv coordinates (see tracer/geometry/shape_uv.hpp)
};
// The context of the point being shaded on this thread (null outside shading).
const ShadingContext* shading_context();
// Sets the context for its lifetime and restores the previous one (reflected and refracted
// rays shade other points in between).
class ShadingScope {
public:
    explicit ShadingScope(const ShadingContext* c);
    ~ShadingScope();
    ShadingScope(const ShadingScope&) = delete;
    ShadingScope& operator=(const ShadingScope&) = delete;
private:
    const ShadingContext* prev_;
};
// A pattern's raw value at a warped point (before frequency, phase and wave).
using PatternFn = double (*)(const Vec3& p, const PatternEval& pat);
// A closed-form normal perturbation (bumps, dents, ...): adds to `n` at the warped point.
using NormalFn = void (*)(const Vec3& p, const PatternEval& pat, double amount, Vec3& n);

// Per pattern: its raw function, and its normal closed form if it has one. Index =
// PatternType; null where the pattern is not drawn (yet).
struct PatternFunctions {
    PatternFn value = nullptr;
    NormalFn normal = nullptr;
};
const PatternFunctions& pattern_functions(PatternType t);

struct WarpEval {
    Warp::Kind kind;
    Mat4 inv{1.0};     // Transform: world -> pattern
    Mat4 m{1.0};       // Transform: pattern -> world (for normals)
    Warp w;            // the other kinds' parameters
    int axis = 0;      // Repeat
    float width = 1.0f;
};

struct PatternEval {
    PatternType type = PatternType::Plain;
    PatternFn fn = nullptr;
    NormalFn normal_fn = nullptr;
    // parameters, as the pattern functions read them
    Vec3 vec{0.0};          // gradient axis; brick size; crackle form
    double mortar = 0.5;    // brick (float, minus 2e-10, as POV-Ray's parser stores it)
    double metric = 2.0, offset = 0.0;  // crackle
    bool solid = false;                 // crackle
    double c0 = 1.0, c1 = 1.0;          // quilted
    int arms = 0;
    int tiling = 1;  // tiling_patterns.cpp
    int materials = 0;  // material_map (material_map.cpp)
    double agate_turb = 1.0;
    double facets_size = 0.1, facets_coords = 0.0, facets_metric = 2.0;
    int noise_generator = 2;  // resolved (never 0)
    FractalParams fractal;    // mandel, julia, magnet
    SlopeParams slope;
    int slope_base = 0, altit_base = 0;  // +-(axis + 1) when that vector is an axis, else 0
    const PigmentEval* pigment = nullptr;  // pigment_pattern (owned by the TexturePool)
    const DensityFile* density = nullptr;  // density_file (owned by the scene)
    const WaveTable* waves = nullptr;      // waves, ripples: the scene's number_of_waves (null: 10)
    int interpolate = 0;
    const ImageMap* image = nullptr;  // image_map, image_pattern, bump_map (owned by the scene)
    std::shared_ptr<const fn::Program> function;  // function pattern, compiled for this scene
    std::shared_ptr<const InsideTest> object;     // object pattern
    // value pipeline
    double frequency = 1.0, phase = 0.0;  // float precision, as POV-Ray keeps them
    WaveType wave = WaveType::Ramp;
    double exponent = 1.0;
    // classic turbulence (last in the warp list)
    bool turbulence = false;     // displaces the point (not for marble/wood)
    bool has_turb_params = false;  // the pattern reads them (agate, marble, wood, spirals)
    TurbulenceParams turb;
    std::vector<WarpEval> warps;
    bool any_transform_warp = false;

    PatternEval() = default;
    PatternEval(const Pattern& p, int scene_noise_generator);

    // The world point moved through the warp list (POV-Ray's Warp_EPoint).
    Vec3 warp(const Vec3& world) const;
    // Raw value, then frequency/phase, then the wave (Evaluate_TPat) at a warped point.
    double value(const Vec3& warped) const;
    double operator()(const Vec3& world) const { return value(warp(world)); }
    // A normal into pattern space and back (Warp_Normal / UnWarp_Normal).
    Vec3 warp_normal(const Vec3& n, bool no_scale) const;
    Vec3 unwarp_normal(const Vec3& n, bool no_scale) const;
};

// The wave step on a value already in [0, 1) (exposed for tests).
double apply_wave(double v, WaveType wave, double exponent);
// Frequency/phase step then wave (POV-Ray's Evaluate_TPat tail).
double shape_value(double raw, const PatternEval& pat);

}  // namespace pov::tex
