// Indexed PNG reading: the indices and palette of a palette image (the chunks and rows: png_chunks.hpp).
#include "tracer/texture/png_palette.hpp"

#include "tracer/texture/file_bytes.hpp"
#include "tracer/texture/png_chunks.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <utility>

namespace pov::tex {

std::optional<PngInfo> read_png_info(const std::string& path, std::string& error) {
    std::vector<uint8_t> file;
    if (!read_file_bytes(path, file, error)) return std::nullopt;
    return parse_png_info(file, error);
}

std::optional<PngInfo> parse_png_info(const std::vector<uint8_t>& file, std::string& error) {
    PngChunks c;
    if (!read_png_chunks(file, c, error)) return std::nullopt;
    return png_info_from_chunks(std::move(c), error);
}

std::optional<PngInfo> png_info_from_chunks(PngChunks c, std::string& error) {
    if (!c.header) {
        error = "PNG without a header";
        return std::nullopt;
    }
    PngInfo out;
    out.srgb_chunk = c.srgb;
    out.gama = c.gama;
    out.width = int(c.width);
    out.height = int(c.height);
    out.colour_type = c.colour_type;
    if (c.colour_type != 3 || c.interlace != 0) return out;  // no indices to read (Adam7 not handled)
    const uint32_t width = c.width, height = c.height;
    const int depth = c.depth;
    if (!(depth == 1 || depth == 2 || depth == 4 || depth == 8) || width == 0 || height == 0 ||
        width > (1u << 20) || height > (1u << 20) || uint64_t(width) * height > (uint64_t(1) << 28) ||
        c.palette.empty()) {
        error = "bad indexed PNG header";
        return std::nullopt;
    }
    std::vector<std::array<float, 4>> palette = std::move(c.palette);
    for (size_t i = 0; i < c.trns.size() && i < palette.size(); ++i) palette[i][3] = c.trns[i] / 255.0f;

    const size_t row_bytes = (size_t(width) * size_t(depth) + 7) / 8;
    std::vector<uint8_t> rows;
    if (!png_unfilter_rows(c, row_bytes, 1, rows, error)) return std::nullopt;
    out.indices.resize(size_t(width) * height);
    int max_index = 0;
    for (uint32_t y = 0; y < height; ++y) {
        const uint8_t* cur = &rows[y * (row_bytes + 1) + 1];
        for (uint32_t x = 0; x < width; ++x) {
            const size_t bit = size_t(x) * size_t(depth);
            const int shift = 8 - depth - int(bit % 8);
            const int idx = (cur[bit / 8] >> shift) & ((1 << depth) - 1);
            out.indices[size_t(y) * width + x] = uint8_t(idx);
            max_index = std::max(max_index, idx);
        }
    }
    while (int(palette.size()) <= max_index) palette.push_back({0.0f, 0.0f, 0.0f, 1.0f});
    out.palette = std::move(palette);
    out.indexed = true;
    return out;
}

}  // namespace pov::tex
