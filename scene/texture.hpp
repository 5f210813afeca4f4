#pragma once
// Pigments, normals, finishes, textures and interiors as plain values.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "scene/color.hpp"
#include "scene/diagnostic.hpp"
#include "scene/media.hpp"
#include "scene/pattern.hpp"

namespace pov {

struct ColorMapEntry {
    double value = 0.0;
    RGBFT color;
};

// A colour_map: entries in ascending order of value (POV-Ray keeps the values as floats).
// Outside the first/last value the end colour holds.
struct ColorMap {
    std::vector<ColorMapEntry> entries;
    RGBFT eval(double v) const;
};

// POV-Ray 3.7's default colour map of a pattern (texture/pigment.cpp: bozo, wood, agate,
// radial, marble, mandel, brick, hexagon, checker and the other list patterns; else black to
// white).
// List patterns take their missing items from it, entry i for item i.
ColorMap default_color_map(PatternType t);

struct Pigment;
struct NormalPerturbation;
struct Texture;

// A pigment: a solid colour (pattern Plain) or a pattern looked up in a colour map, a
// pigment map, or (list patterns: checker, hexagon, brick...) a list of items. A list is
// kept as a map with entries at 0, 1, 2...; `map_kind` says which map is used. With
// MapKind::Default the pattern's default colours apply (POV-Ray's default maps).
struct Pigment {
    enum class MapKind : std::uint8_t { Default, Color, Pigment };
    Pattern pattern;
    RGBFT color;                       // Plain
    MapKind map_kind = MapKind::Default;
    ColorMap map;                      // MapKind::Color
    struct Entry { double value; std::shared_ptr<const Pigment> pigment; };
    std::vector<Entry> pigments;       // MapKind::Pigment
    std::string unsupported;           // keyword, when a part of it cannot be drawn yet
    SourceLoc where;                   // where the pigment (or the unsupported part) was written
    // uv_mapping: evaluated at <u, v, 0> of the surface, not moved by object transforms.
    bool uv_mapping = false;

    bool solid() const { return pattern.is_plain(); }
};

// Surface normal perturbation: a pattern with a bump size, or a normal_map / list of normals.
struct NormalPerturbation {
    Pattern pattern;
    double amount = 0.5;         // bump_size (POV-Ray keeps it as a float)
    double accuracy = 0.02;      // the numerical gradient's step
    bool no_bump_scale = false;
    struct SlopeEntry { double value; Vec2 slope; };  // <height, slope>
    std::vector<SlopeEntry> slope_map;
    struct Entry { double value; std::shared_ptr<const NormalPerturbation> normal; };
    std::vector<Entry> normals;  // normal_map or list items (null normal: unperturbed)
    std::string unsupported;     // empty = drawable
    SourceLoc where;
    bool uv_mapping = false;     // as Pigment::uv_mapping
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
    // irid (thin film interference): amount 0 = none
    double irid = 0.0, irid_thickness = 0.0;
    Vec3 irid_turbulence{0.0};
    double crand = 0.0;
    std::string unsupported;  // e.g. "subsurface", when used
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
// A patterned texture (texture_map, checker texture{..} texture{..}, ...) has `pattern` set
// and `map` (entries ascending, or 0, 1, 2... for list patterns) instead of layers.
struct Texture {
    std::vector<TextureLayer> layers;
    std::shared_ptr<const Pattern> pattern;  // null: plain (layered) texture
    struct Entry { double value; std::shared_ptr<const Texture> texture; };
    std::vector<Entry> map;
    // uv_mapping (in the texture, or the object's): the whole texture is evaluated at
    // <u, v, 0> of the surface and is not moved by object transforms.
    bool uv_mapping = false;
    bool patterned() const { return pattern != nullptr; }
};

struct Interior {
    double ior = 1.0;  // 0 in the file means "the atmosphere's" (1.0)
    double fade_distance = 0.0;
    double fade_power = 0.0;
    RGB fade_color{0.0};
    double caustics = 0.0;  // fake caustics power in shadow rays: 45 x interior{caustics c}, or finish{caustics c}
    double dispersion = 1.0;
    int dispersion_samples = 7;
    // POV-Ray's Old_Refract: scales the light through the surface (`refraction` of finish{}).
    double refraction = 1.0;
    std::vector<Media> media;  // interior media (docs/media.md)
};

}  // namespace pov
