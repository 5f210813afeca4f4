#include "tracer/cli/region.hpp"

#include <algorithm>
#include <cmath>

namespace pov::cli {

namespace {

// 0-based inclusive start and end of one axis, as POV-Ray's View::StartRender computes them.
int region_start(double v, int size) {
    return (v >= 0.0 && v < 1.0) ? int(double(size) * v) : int(v) - 1;
}
int region_end(double v, int size) {
    return (v >= 0.0 && v <= 1.0) ? int(double(size) * v) - 1 : int(v - 1.0);
}

}  // namespace

PixelRect render_region(const RegionOptions& r, int width, int height) {
    for (const auto& v : {r.start_row, r.end_row, r.start_column, r.end_column})
        if (v && !(std::isfinite(*v) && *v >= 0.0))
            throw OptionError("start/end row and column must not be negative");
    const int left = r.start_column ? region_start(*r.start_column, width) : 0;
    const int top = r.start_row ? region_start(*r.start_row, height) : 0;
    const int right = r.end_column ? region_end(*r.end_column, width) : width - 1;
    const int bottom = r.end_row ? region_end(*r.end_row, height) : height - 1;
    if (left >= width || top >= height) throw OptionError("invalid start column or row (beyond the image)");
    if (right >= width || bottom >= height) throw OptionError("invalid end column or row (beyond the image)");
    PixelRect p{std::max(left, 0), std::max(top, 0), right + 1, bottom + 1};
    if (p.x1 < p.x0) p.x1 = p.x0;
    if (p.y1 < p.y0) p.y1 = p.y0;
    return p;
}

PixelRect tile_band(const PixelRect& area, int k, int n) {
    const long long h = area.y1 - area.y0;
    PixelRect b = area;
    b.y0 = area.y0 + int(h * (k - 1) / n);
    b.y1 = area.y0 + int(h * k / n);
    return b;
}

std::string tile_part_path(const std::string& path, int k, int n) {
    std::string kk = std::to_string(k);
    const std::string nn = std::to_string(n);
    if (kk.size() < nn.size()) kk.insert(0, nn.size() - kk.size(), '0');
    return path + ".tile" + kk + "of" + nn + ".part";
}

}  // namespace pov::cli
