#pragma once
// Pigments, normals, finishes, textures and interiors as plain values.
#include <memory>
#include <string>
#include <vector>

#include "scene/color.hpp"
#include "scene/diagnostic.hpp"

namespace pov {

struct ColorMapEntry {
    double value = 0.0;
    RGBFT color;
};

// A colour_map: entries sorted by value. Outside the first/last value the end colour holds.
struct ColorMap {
    std::vector<ColorMapEntry> entries;
    RGBFT eval(double v) const;
};

enum class PatternKind {
    Solid,      // `color`
    Checker,    // two colours, unit cubes
    Gradient,   // fractional part of p . axis, through the colour map
    Unsupported // a pattern the parser accepts but the renderer does not draw yet
};

struct Pigment {
    PatternKind kind = PatternKind::Solid;
    RGBFT color;                       // Solid
    RGBFT checker[2];                  // Checker
    Vec3 gradient_axis{0.0, 1.0, 0.0}; // Gradient
    ColorMap map;                      // Gradient (and future patterns)
    bool has_map = false;
    Transform transform;               // pattern space -> world space
    std::string unsupported;           // keyword, when kind == Unsupported
    SourceLoc where;                   // where the pigment was written

    // Colour at a world-space point.
    RGBFT eval(const Vec3& world_point) const;
};

// Surface normal perturbation. Only "none" renders today; patterns are kept by name
// so that using one is reported at its location rather than silently dropped.
struct NormalPerturbation {
    std::string unsupported;  // empty = no perturbation
    SourceLoc where;
    Transform transform;
};

struct Reflection {
    RGB min{0.0};
    RGB max{0.0};
    bool fresnel = false;
    double falloff = 1.0;
    double exponent = 1.0;
    double metallic = 0.0;
    bool any() const { return min != RGB(0.0) || max != RGB(0.0); }
};

struct Finish {
    RGB ambient{0.1};
    RGB emission{0.0};
    double diffuse = 0.6;
    double diffuse_back = 0.0;  // second value of `diffuse a, b`
    double brilliance = 1.0;
    double phong = 0.0;
    double phong_size = 40.0;
    double specular = 0.0;
    double roughness = 0.05;
    double metallic = 0.0;
    Reflection reflection;
    bool conserve_energy = false;
    std::string unsupported;  // e.g. "irid", when used
    SourceLoc where;
    // Old syntax (POV-Ray 3.0) `ior`, `caustics`, `refraction` inside finish{}: POV-Ray 3.7 moves
    // them to the object's interior when the scene is complete (-1: not given).
    double old_ior = -1.0, old_caustics = -1.0, old_refraction = 1.0;
};

struct TextureLayer {
    std::shared_ptr<const Pigment> pigment;  // never null after parsing
    std::shared_ptr<const Finish> finish;    // never null after parsing
    std::shared_ptr<const NormalPerturbation> normal;  // may be null
};

// Layers are stored top first: layers[0] is the last `texture{}` written.
struct Texture {
    std::vector<TextureLayer> layers;
};

struct Interior {
    double ior = 1.0;  // 0 in the file means "the atmosphere's" (1.0)
    double fade_distance = 0.0;
    double fade_power = 0.0;
    RGB fade_color{0.0};
    double caustics = 0.0;  // accepted, not used by a Whitted tracer
    double dispersion = 1.0;
    int dispersion_samples = 7;
    // POV-Ray's Old_Refract: scales the light through the surface (`refraction` of finish{}).
    double refraction = 1.0;
};

}  // namespace pov
