#pragma once
// Patterns as plain data: which pattern, its parameters, its wave and its warps (transforms
// included), in POV-Ray 3.7's terms. The tracer prepares its own evaluators from these
// (tracer/texture/); nothing here evaluates a pattern.
//
// Adding a pattern: one POVTRACE_PATTERNS line below (keyword, default wave, flags) and one
// function in tracer/texture/ registered under the same name.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "scene/math.hpp"

namespace pov {

namespace tex { struct ImageMap; }  // tracer/texture/image_map.hpp: an image read once per scene
namespace fn { struct Function; }  // scene/function.hpp
namespace tex { struct DensityFile; }  // tracer/texture/density_file.hpp: a df3 file read once per scene
struct Pigment;  // scene/texture.hpp: pigment_pattern's pigment

// The object pattern's question about its object: is a world point inside it? (The parser
// answers it with the object's render form, tracer/geometry, built once per pattern.)
struct InsideTest {
    virtual ~InsideTest() = default;
    virtual bool inside(const Vec3& p) const = 0;
};

// mandel, julia and magnet (POV-Ray 3.7 pattern.cpp, the fractal patterns): iterations, the
// exponent (mandel/julia 2..33), magnet's formula (1 or 2), the Julia constant, and the
// value given to points that escape (exterior type 0..8 and factor) or stay (interior 0..6).
struct FractalParams {
    int iterations = 0;
    int exponent = 2;
    int magnet = 1;  // magnet formula 1 or 2
    bool julia = false;  // magnet: the julia form
    Vec2 c{0.0};  // julia, magnet julia
    int exterior = 1, interior = 0;
    double efactor = 1.0, ifactor = 1.0;
};

// slope (POV-Ray 3.7 parstxtr.cpp / pattern.cpp): the normal against a direction (or towards
// a point), optionally mixed with the altitude along a second direction.
struct SlopeParams {
    Vec3 slope{0.0, 1.0, 0.0};  // normalised
    Vec3 altitude{0.0};         // normalised, or zero
    double slope_len = 1.0, altit_len = 0.0;  // weights (sum 1)
    Vec2 slope_mod{0.0}, altit_mod{0.0};      // offset, range (0: none)
    bool point_at = false;
};

// Pattern flags (POV-Ray 3.7 parser/parstxtr.cpp, Parse_Pattern):
//   kNoFreq   frequency forced to 0 (no frequency/phase/wave step: list patterns, quilted)
//   kList2/3/4/6  a list pattern with that many items (checker A, B)
//   kTurbInside  the pattern uses the turbulence itself (marble, wood): the classic
//                turbulence displacement of the point is skipped
//   kNoise    needs POV-Ray's noise tables
//   kNormalOnly  only as a normal (facets)
//   kTodo     parsed, but not drawn yet: reported as not supported where used
//   kAverage  no value: the map's entries are averaged with their weights (average)
//   kInternal no keyword of its own: made by the parser (material_map's image index)
enum PatternFlag : unsigned {
    kNoFreq = 1u, kList2 = 2u, kList3 = 4u, kList4 = 8u, kList6 = 16u, kTurbInside = 32u,
    kNoise = 64u, kNormalOnly = 128u, kTodo = 256u, kAverage = 512u, kInternal = 1024u,
};

// X(keyword, default wave, flags)
#define POVTRACE_PATTERNS(X)                          \
    X(agate, Ramp, kNoise)                            \
    X(average, Ramp, kNoFreq | kAverage)              \
    X(boxed, Ramp, 0)                                 \
    X(bozo, Ramp, kNoise)                             \
    X(brick, Ramp, kNoFreq | kList2)                  \
    X(bumps, Ramp, kNoise)                            \
    X(cells, Ramp, kNoise)                            \
    X(checker, Ramp, kNoFreq | kList2)                \
    X(crackle, Ramp, kNoise)                          \
    X(cubic, Ramp, kNoFreq | kList6)                  \
    X(cylindrical, Ramp, 0)                           \
    X(dents, Ramp, kNoise)                            \
    X(density_file, Ramp, 0)                          \
    X(facets, Ramp, kNoise | kNormalOnly)             \
    X(function, Ramp, 0)                              \
    X(gradient, Ramp, 0)                              \
    X(granite, Ramp, kNoise)                          \
    X(hexagon, Ramp, kNoFreq | kList3)                \
    X(julia, Ramp, 0)                                 \
    X(magnet, Ramp, 0)                                \
    X(object, Ramp, kNoFreq | kList2)                 \
    X(mandel, Ramp, 0)                                \
    X(material_map, Ramp, kNoFreq | kInternal)        \
    X(pigment_pattern, Ramp, 0)                       \
    X(slope, Ramp, 0)                                 \
    X(aoi, Ramp, 0)                                   \
    X(image_map, Ramp, kNoFreq)                       \
    X(image_pattern, Ramp, 0)                         \
    X(bump_map, Ramp, kNoFreq | kNormalOnly)          \
    X(leopard, Ramp, 0)                               \
    X(marble, Triangle, kNoise | kTurbInside)         \
    X(onion, Ramp, 0)                                 \
    X(planar, Ramp, 0)                                \
    X(quilted, Ramp, kNoFreq)                         \
    X(radial, Ramp, 0)                                \
    X(ripples, Ramp, kNoise)                          \
    X(spherical, Ramp, 0)                             \
    X(spiral1, Triangle, 0)                           \
    X(spiral2, Triangle, 0)                           \
    X(spotted, Ramp, kNoise)                          \
    X(square, Ramp, kNoFreq | kList4)                 \
    X(tiling, Ramp, 0)                                \
    X(triangular, Ramp, kNoFreq | kList6)             \
    X(waves, Ramp, kNoise)                            \
    X(wood, Triangle, kNoise | kTurbInside)           \
    X(wrinkles, Ramp, kNoise)

enum class WaveType : std::uint8_t { Ramp, Triangle, Sine, Scallop, Cubic, Poly };

enum class PatternType : std::uint8_t {
    Plain,  // a solid colour (pigments) or no perturbation (normals)
#define POVTRACE_PATTERN_ENUM(name, wave, flags) name,
    POVTRACE_PATTERNS(POVTRACE_PATTERN_ENUM)
#undef POVTRACE_PATTERN_ENUM
    Count
};

struct PatternInfo {
    const char* name;
    WaveType wave;
    unsigned flags;
    int list_items() const {
        return (flags & kList2) ? 2 : (flags & kList3) ? 3 : (flags & kList4) ? 4 : (flags & kList6) ? 6 : 0;
    }
};
const PatternInfo& pattern_info(PatternType t);
// The pattern whose keyword is `name`, or PatternType::Count.
PatternType pattern_from_name(const std::string& name);

// Octaves, omega, lambda of a turbulence (POV-Ray's defaults).
struct TurbulenceParams {
    Vec3 amount{0.0};
    int octaves = 6;
    double omega = 0.5;
    double lambda = 2.0;
};

// One node of a pattern's warp list (POV-Ray 3.7 pattern/warps.cpp). The list is evaluated
// from the head: transforms written later come first.
struct Warp {
    enum class Kind : std::uint8_t { Transform, Turbulence, Repeat, BlackHole, Cylindrical, Spherical,
                                     Toroidal, Planar };
    Kind kind = Kind::Transform;
    Transform transform;      // Transform: pattern space -> world space (inverse applied)
    TurbulenceParams turb;    // Turbulence; BlackHole: `turbulence` jitters repeated holes
    Vec3 vector{0.0};         // Repeat: direction; BlackHole: centre; mappings: orientation
    Vec3 offset{0.0};         // Repeat offset; BlackHole repeat
    Vec3 flip{1.0};           // Repeat flip: -1 per flipped axis, else 1
    double radius = 1.0;      // BlackHole
    double strength = 1.0;    // BlackHole
    double falloff = 2.0;     // BlackHole
    bool inverse = false;     // BlackHole
    double dist_exp = 0.0;    // Cylindrical/Spherical/Toroidal
    double major_radius = 1.0;  // Toroidal
    double plane_offset = 0.0;  // Planar
};

struct Pattern {
    PatternType type = PatternType::Plain;
    // Parameters, meaning per pattern (defaults as POV-Ray's parser sets them).
    Vec3 gradient{0.0, 1.0, 0.0};       // gradient: the (normalized) axis
    Vec3 brick_size{8.0, 3.0, 4.5};
    double mortar = 0.5;                // as written
    Vec3 crackle_form{-1.0, 1.0, 0.0};
    double crackle_metric = 2.0;
    double crackle_offset = 0.0;
    bool crackle_solid = false;
    double control0 = 1.0, control1 = 1.0;  // quilted
    int arms = 0;                            // spiral1/2
    int tiling = 1;                          // tiling: which of the 27 (1..27)
    int materials = 0;                       // material_map: how many textures
    double agate_turb = 1.0;
    double facets_size = 0.1, facets_coords = 0.0, facets_metric = 2.0;
    int noise_generator = 0;  // 0: the scene's
    FractalParams fractal;    // mandel, julia, magnet
    SlopeParams slope;        // slope
    std::shared_ptr<const Pigment> pigment;  // pigment_pattern
    std::shared_ptr<const tex::DensityFile> density;  // density_file
    int interpolate = 0;                     // density_file: 0 none, 1 trilinear, else tricubic
    std::shared_ptr<const tex::ImageMap> image;  // image_map, image_pattern, bump_map (parser/images.cpp)
    std::shared_ptr<const fn::Function> function;  // function { ... } (a float function of x, y, z)
    std::shared_ptr<const InsideTest> object;      // object { OBJ item item }
    // The value pipeline (POV-Ray's Evaluate_TPat).
    double frequency = 1.0;
    double phase = 0.0;
    WaveType wave = WaveType::Ramp;
    double exponent = 1.0;  // poly_wave
    // The classic turbulence node (turbulence/octaves/omega/lambda in the block): always last.
    bool has_turbulence = false;
    TurbulenceParams turbulence;
    std::vector<Warp> warps;  // head (applied first to the world point) to tail

    // An object or texture transform (POV-Ray's Transform_Tpattern): merged into the head
    // transform node, or a new head.
    void add_transform(const Transform& t);
    bool is_plain() const { return type == PatternType::Plain; }
};

}  // namespace pov
