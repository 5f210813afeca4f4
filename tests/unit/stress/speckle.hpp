#pragma once
// Speckle counting (items 5 and 7). Scenes use flat colours (tests/stress/scenes/flat.inc:
// no lights, ambient 1, diffuse 0, no anti-aliasing), so a pixel's colour names the surface
// its camera ray hit. Rule: an interior pixel is a speckle when its four edge neighbours
// all have the same colour and its own colour differs from theirs (any channel by more than
// 0.1 on the 0..1 scale). A noisy coincident face or a pin-hole in a surface shows up as
// such isolated pixels; edges between surfaces never do.
#include <cmath>
#include <string>
#include <vector>

namespace stress {

struct RgbImage {
    int w = 0, h = 0;
    std::vector<float> rgb;  // 3 per pixel, row 0 at the top, 0..1
    const float* at(int x, int y) const { return &rgb[3 * (std::size_t(y) * std::size_t(w) + std::size_t(x))]; }
};

inline bool same_colour(const float* a, const float* b) {
    for (int c = 0; c < 3; ++c)
        if (std::abs(a[c] - b[c]) > 0.1f) return false;
    return true;
}

inline int count_speckles(const RgbImage& im) {
    int n = 0;
    for (int y = 1; y + 1 < im.h; ++y)
        for (int x = 1; x + 1 < im.w; ++x) {
            const float* l = im.at(x - 1, y);
            if (!same_colour(l, im.at(x + 1, y)) || !same_colour(l, im.at(x, y - 1)) || !same_colour(l, im.at(x, y + 1)))
                continue;
            if (!same_colour(l, im.at(x, y))) ++n;
        }
    return n;
}

}  // namespace stress
