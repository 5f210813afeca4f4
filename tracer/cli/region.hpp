#pragma once
// Partial renders: POV-Ray's +SR +ER +SC +EC in pixels, and the bands of --tile K/N
// (docs/animation.md).
#include <string>

#include "tracer/cli/options.hpp"

namespace pov::cli {

// Half-open pixel bounds, row 0 at the top.
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    long long area() const { return empty() ? 0 : (long long)(x1 - x0) * (y1 - y0); }
    bool operator==(const PixelRect&) const = default;
};

// The render area POV-Ray 3.7 computes from the four values: a start in [0,1) or an end in [0,1]
// is a fraction of the image size, anything else a 1-based row/column; both ends are included.
// A start or end outside the image is an error (POV-Ray's "Invalid start/end column or row");
// an end before its start leaves the area empty (POV-Ray then writes an all-black image).
PixelRect render_region(const RegionOptions& r, int width, int height);

// Band k (1-based) of n of `area`, in whole rows: rows [y0 + (k-1)h/n, y0 + kh/n).
PixelRect tile_band(const PixelRect& area, int k, int n);

// The part file of tile k of n for the output `path`: "<path>.tile<k>of<n>.part", k padded
// to the width of n.
std::string tile_part_path(const std::string& path, int k, int n);

}  // namespace pov::cli
