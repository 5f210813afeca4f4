// The three image patterns of the pattern table (scene/pattern.hpp): image_pattern's value,
// bump_map's closed-form normal, and image_map (a pigment that is its own colour source:
// PigmentEval takes its colour from image_map_colour, never from a colour map). The image is
// read once per scene by the parser (parser/images.cpp); the lookups are image_map.hpp's.
#include "tracer/texture/image_map.hpp"
#include "tracer/texture/pattern_funcs.hpp"

namespace pov::tex {

// Only reached through a colour map, which an image_map pigment does not have: the image's
// grey value keeps it meaningful anyway.
double raw_image_map(const Vec3& p, const PatternEval& pat) {
    return pat.image ? image_pattern_value(*pat.image, p) : 0.0;
}

double raw_image_pattern(const Vec3& p, const PatternEval& pat) {
    return pat.image ? image_pattern_value(*pat.image, p) : 0.0;
}

// bump_map has no value of its own (normal only); its height is the grey value.
double raw_bump_map(const Vec3& p, const PatternEval& pat) {
    return pat.image ? image_pattern_value(*pat.image, p) : 0.0;
}

void normal_bump_map_fn(const Vec3& p, const PatternEval& pat, double amount, Vec3& n) {
    if (pat.image) n = image_bump_normal(*pat.image, p, n, amount);
}

}  // namespace pov::tex

namespace pov::tex {

bool image_map_opaque(const ImageMap& m) {
    if (m.once || m.has_transparency || m.all_filter != 0.0 || m.all_transmit != 0.0) return false;
    for (const auto& c : m.colour_map)
        if (c[3] != 0.0f || c[4] != 0.0f) return false;
    return true;
}

}  // namespace pov::tex
