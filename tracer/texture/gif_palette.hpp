#pragma once
// The palette indices of a GIF file's first image, read directly from the file (OpenImageIO
// expands GIF palettes to colours). Used by load_image() (image.hpp).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pov::tex {

struct GifIndexed {
    int width = 0, height = 0;                 // of the first image (its frame)
    std::vector<uint8_t> indices;              // width*height, top row first (de-interlaced)
    std::vector<std::array<float, 4>> palette; // RGBA; alpha 0 for the transparent index;
                                               // extended with opaque black to cover every index used
};

// nullopt (and a reason) for a file that is not a GIF, or is corrupt or truncated.
std::optional<GifIndexed> read_gif_indices(const std::string& path, std::string& error);
// The same from the file's bytes.
std::optional<GifIndexed> parse_gif_indices(const std::vector<uint8_t>& file, std::string& error);

}  // namespace pov::tex
