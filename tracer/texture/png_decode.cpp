// The direct PNG reader (png_decode.hpp): the chunks and unfiltered rows from png_chunks.hpp,
// the samples scaled as OpenImageIO scales them; palette images through png_palette.hpp.
#include "tracer/texture/png_decode.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "tracer/texture/png_chunks.hpp"
#include "tracer/texture/png_palette.hpp"

namespace pov::tex {

std::optional<ImageData> decode_png_direct(const std::vector<uint8_t>& file) {
    PngChunks c;
    std::string err;
    if (!read_png_chunks(file, c, err)) return std::nullopt;
    const uint32_t width = c.width, height = c.height;
    const int depth = c.depth, ctype = c.colour_type;
    const bool srgb = c.srgb, has_trns = c.has_trns;
    const double gama = c.gama;
    if (!c.header || !c.ended || c.interlace != 0 || width == 0 || height == 0 || width > (1u << 20) ||
        height > (1u << 20) || uint64_t(width) * height > (uint64_t(1) << 26))
        return std::nullopt;
    int samples = 0;  // per pixel in the file
    switch (ctype) {
        case 0: samples = 1; if (!(depth == 8 || depth == 16)) return std::nullopt; break;
        case 2: samples = 3; if (!(depth == 8 || depth == 16)) return std::nullopt; break;
        case 4: samples = 2; if (!(depth == 8 || depth == 16)) return std::nullopt; break;
        case 6: samples = 4; if (!(depth == 8 || depth == 16)) return std::nullopt; break;
        case 3: samples = 1; if (!(depth == 1 || depth == 2 || depth == 4 || depth == 8)) return std::nullopt; break;
        default: return std::nullopt;
    }
    if (has_trns && ctype != 3) return std::nullopt;  // a colour key: OpenImageIO adds an alpha channel
    // A palette image: its palette (with tRNS alpha) and indices from the palette reader.
    PngInfo info;
    if (ctype == 3) {
        auto parsed = png_info_from_chunks(std::move(c), err);  // c's data is not used after this
        if (!parsed || !parsed->indexed) return std::nullopt;
        info = std::move(*parsed);
    }
    const size_t bpp = size_t(std::max(1, samples * depth / 8));  // filter distance in bytes
    const size_t row_bytes = (size_t(width) * size_t(samples) * size_t(depth) + 7) / 8;
    std::vector<uint8_t> rows;
    if (ctype != 3 && !png_unfilter_rows(c, row_bytes, bpp, rows, err)) return std::nullopt;

    ImageData img;
    img.width = int(width);
    img.height = int(height);
    img.format = "png";
    img.bits_per_sample = ctype == 3 ? 8 : depth;  // a palette is expanded to 8-bit colours
    img.palette_in_file = ctype == 3;
    img.srgb_in_file = srgb;
    img.file_gamma = gama > 0.0 ? 1.0 / gama : 0.0;
    const bool alpha = ctype == 4 || ctype == 6 || (ctype == 3 && has_trns);
    const int colours = (ctype == 0 || ctype == 4) ? 1 : 3;
    img.channels = colours + (alpha ? 1 : 0);
    img.has_alpha = alpha;
    img.is_gray = colours == 1;
    img.pixels.assign(size_t(width) * height * 4, 1.0f);

    // OpenImageIO's integer-to-float conversion: a multiplication by the reciprocal
    const float scale = depth == 16 ? 1.0f / 65535.0f : 1.0f / 255.0f;
    for (uint32_t y = 0; y < height; ++y) {
        float* out = &img.pixels[size_t(y) * width * 4];
        if (ctype == 3) {
            for (uint32_t px = 0; px < width; ++px, out += 4) {
                const auto& e = info.palette[info.indices[size_t(y) * width + px]];  // bytes / 255
                for (int k = 0; k < 3; ++k) out[k] = float(int(e[size_t(k)] * 255.0f + 0.5f)) * scale;
                if (alpha) out[3] = float(int(e[3] * 255.0f + 0.5f)) * scale;
            }
            continue;
        }
        const uint8_t* cur = &rows[size_t(y) * (row_bytes + 1) + 1];
        for (uint32_t px = 0; px < width; ++px, out += 4) {
            float s[4];
            for (int k = 0; k < samples; ++k) {
                const size_t at = size_t(px) * size_t(samples) + size_t(k);
                s[k] = depth == 16 ? float(int(cur[at * 2]) << 8 | cur[at * 2 + 1]) * scale : float(cur[at]) * scale;
            }
            if (colours == 1) out[0] = out[1] = out[2] = s[0];
            else for (int k = 0; k < 3; ++k) out[k] = s[k];
            if (alpha) out[3] = s[samples - 1];
        }
    }
    if (ctype == 3) {
        img.indexed = true;
        img.indices = std::move(info.indices);
        img.palette = std::move(info.palette);
    }
    return img;
}

}  // namespace pov::tex
