#pragma once
// What POV-Ray (through libpng) sees in a PNG file and OpenImageIO does not tell: the sRGB and
// gAMA chunks (OpenImageIO's colour space can come from its own text metadata instead) and
// the palette indices of an indexed PNG (OpenImageIO expands palettes to colours). Read
// directly from the file by load_image() (image.hpp).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tracer/texture/png_chunks.hpp"

namespace pov::tex {

struct PngInfo {
    int width = 0, height = 0;
    int colour_type = -1;      // 3: indexed
    bool srgb_chunk = false;
    double gama = 0.0;         // the gAMA chunk's encoding gamma (e.g. 0.45455), or 0
    bool indexed = false;      // indices and palette filled (non-interlaced indexed PNG)
    std::vector<uint8_t> indices;                // width*height, top row first
    std::vector<std::array<float, 4>> palette;   // RGBA in [0,1] as stored (tRNS alpha, else 1);
                                                 // extended with opaque black to cover every index used
};

// nullopt (and a reason) for a file that is not a PNG or is corrupt. An interlaced indexed
// PNG gives its chunks but no indices.
std::optional<PngInfo> read_png_info(const std::string& path, std::string& error);
// The same from the file's bytes.
std::optional<PngInfo> parse_png_info(const std::vector<uint8_t>& file, std::string& error);
// The same from its chunks, already read.
std::optional<PngInfo> png_info_from_chunks(PngChunks chunks, std::string& error);

}  // namespace pov::tex
