// material_map's pattern: which of the map's textures an image picks at a point. POV-Ray 3.7
// support/imageutil.cpp (material_map): off the image (`once`) the first texture; else the
// pixel's palette index, or for an image without a palette int(red * 255); a number above
// the texture count is taken modulo the count, and the count itself picks the last texture
// (the texture search of the map clamps there). docs/textures.md, "material_map".
#include "tracer/texture/image_map.hpp"
#include "tracer/texture/pattern_funcs.hpp"

namespace pov::tex {

double raw_material_map(const Vec3& p, const PatternEval& pat) {
    if (!pat.image || pat.materials <= 0) return 0.0;
    const std::optional<ImageCoords> at = image_map_coords(*pat.image, p);
    if (!at) return 0.0;
    const ImageSample s = image_colour_at(*pat.image, at->x, at->y, false);
    int n = s.index == -1 ? int(s.colour.rgb.r * 255.0) : s.index;
    if (n > pat.materials) n %= pat.materials;
    return double(n);
}

}  // namespace pov::tex
