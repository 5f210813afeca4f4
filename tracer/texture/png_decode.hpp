#pragma once
// A direct reader for the common PNG files (non-interlaced; grey, grey+alpha, RGB, RGBA at 8
// or 16 bits, palette images), so that a scene whose images are all such
// PNGs does not load the OpenImageIO module (about a second of start-up: image.hpp). It gives
// the pixels exactly as the module would (samples scaled to [0,1] as stored, palettes expanded,
// alpha unassociated); for anything else it declines and load_image() asks OpenImageIO.
#include <cstdint>
#include <optional>
#include <vector>

#include "tracer/texture/image.hpp"

namespace pov::tex {

// The decoded image, or nullopt if this reader does not take the file (not a PNG, interlaced,
// a tRNS colour key outside a palette, corrupt...): the caller then reads it the general way.
std::optional<ImageData> decode_png_direct(const std::vector<std::uint8_t>& file);

}  // namespace pov::tex
