// libFuzzer target for the binary files povtrace reads with its own code: df3 density files,
// TrueType fonts (text), and the PNG and GIF palette readers (image_map, height_field). The
// first byte of an input picks the reader, the rest is the file. Each reader must return an
// error or a result: no crash, no sanitizer report, no exception other than the reader's own
// error type. See docs/fuzzing.md for the seeds and the runs.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "scene/font.hpp"
#include "tracer/texture/density_file.hpp"
#include "tracer/texture/gif_palette.hpp"
#include "tracer/texture/png_decode.hpp"
#include "tracer/texture/png_palette.hpp"

namespace {

void df3(const std::vector<std::uint8_t>& b) {
    std::string err;
    auto d = pov::tex::parse_df3(b, err);
    if (!d) return;
    // every interpolation, inside, on and outside the unit cube
    for (int interp = 0; interp < 3; ++interp)
        for (double t : {-0.1, 0.0, 0.25, 0.5, 0.999, 1.0})
            (void)d->sample(pov::Vec3(t, 0.5 * t, 1.0 - t), interp);
}

void font(const std::vector<std::uint8_t>& b) {
    try {
        const pov::font::Font f(b, (b.size() & 1) != 0);
        const unsigned n = std::min(f.glyph_count(), 64u);
        for (unsigned g = 0; g < n; ++g) {
            (void)f.outline(g, 'A' + g % 26);
            (void)f.advance(g);
            (void)f.lsb(g);
        }
        (void)pov::font::layout(f, U"AVTo.\u00e9 W", pov::Vec3(0.0));
    } catch (const pov::font::FontError&) {
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const std::vector<std::uint8_t> file(data + 1, data + size);
    std::string err;
    switch (data[0] % 4) {
        case 0: df3(file); break;
        case 1: font(file); break;
        case 2: (void)pov::tex::parse_png_info(file, err); (void)pov::tex::decode_png_direct(file); break;
        case 3: (void)pov::tex::parse_gif_indices(file, err); break;
    }
    return 0;
}
