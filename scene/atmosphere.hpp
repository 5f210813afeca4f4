#pragma once
// The atmosphere of a scene as plain values: sky_sphere, fog and rainbow, as POV-Ray 3.7
// stores them after parsing (docs/atmosphere.md). The render form
// is tracer/render/atmosphere.hpp.
#include <memory>
#include <vector>

#include "scene/color.hpp"
#include "scene/math.hpp"
#include "scene/texture.hpp"

namespace pov {

struct SkySphere {
    // In the order written; the last one is the top layer.
    std::vector<std::shared_ptr<const Pigment>> pigments;
    RGB emission{1.0};
    Transform transform;  // the sky_sphere's own transforms (not its pigments')
};

struct Fog {
    int type = 1;            // 1 constant, 2 ground fog
    double distance = 0.0;   // 0: the fog has no effect
    RGBFT color;             // filter and transmit take part
    double offset = 0.0;     // fog_offset (ground fog)
    double alt = 0.0;        // fog_alt (ground fog)
    Vec3 up{0.0, 1.0, 0.0};  // unit after parsing (rotate/scale/matrix turn it)
    bool turbulent = false;  // any of turbulence/octaves/omega/lambda written
    Vec3 turbulence{0.0};
    int octaves = 6;
    double omega = 0.5;
    double lambda = 2.0;
    double turb_depth = 0.5;
};

struct Rainbow {
    // Angles as POV-Ray keeps them after parsing: `angle` is (angle - width / 2) in radians,
    // `width` in radians; arc_angle and falloff_angle are half the written degrees, in
    // radians (defaults: 180 and 180 left unconverted, which is every direction).
    double angle = 0.0;
    double width = 0.0;
    double distance = 1e7;
    double jitter = 0.0;
    double arc_angle = 180.0;
    double falloff_angle = 180.0;
    double falloff_width = 0.0;  // arc_angle - falloff_angle
    Vec3 antisolar{0.0};         // `direction`, unit after parsing
    Vec3 up{0.0, 1.0, 0.0};      // made perpendicular to antisolar, unit
    Vec3 right{1.0, 0.0, 0.0};   // up x antisolar, unit
    bool has_color_map = false;
    ColorMap color_map;
};

struct Atmosphere {
    std::shared_ptr<const SkySphere> sky_sphere;  // null: none
    std::vector<Fog> fogs;                        // file order
    std::vector<Rainbow> rainbows;                // file order
};

}  // namespace pov
