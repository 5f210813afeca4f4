#pragma once
// The PNG container as both PNG readers need it (png_palette.cpp for the indices of palette
// images, png_decode.cpp for whole images): the chunks they use, then the one zlib stream over
// the IDAT chunks inflated and its row filters undone. PNG specification, ISO/IEC 15948.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace pov::tex {

struct PngChunks {
    std::uint32_t width = 0, height = 0;
    int depth = 0, colour_type = -1, interlace = 0;
    bool header = false;   // an IHDR chunk was read
    bool ended = false;    // the IEND chunk was reached
    bool srgb = false;     // an sRGB chunk
    double gama = 0.0;     // the gAMA chunk's encoding gamma (e.g. 0.45455), or 0
    bool has_trns = false;
    std::vector<std::uint8_t> trns;               // the tRNS chunk's bytes
    std::vector<std::array<float, 4>> palette;    // PLTE as RGBA in [0,1] (alpha 1), at most 256
    std::vector<std::uint8_t> idat;               // the IDAT chunks' data, joined
};

// The chunks after the signature, up to IEND or the end of the file. False, with a reason, for
// a file without PNG's signature or with a chunk longer than what is left of the file.
bool read_png_chunks(const std::vector<std::uint8_t>& file, PngChunks& out, std::string& error);

// Inflates the image data and undoes each row's filter in place: row y's row_bytes bytes start
// at rows[y * (row_bytes + 1) + 1] (after its filter byte). bpp is the filter distance in bytes
// (a whole pixel, at least 1). False, with a reason, for data that cannot hold the rows, a zlib
// error or an unknown filter.
bool png_unfilter_rows(const PngChunks& c, std::size_t row_bytes, std::size_t bpp,
                       std::vector<std::uint8_t>& rows, std::string& error);

}  // namespace pov::tex
