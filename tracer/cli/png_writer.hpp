#pragma once
// PNG files (ISO/IEC 15948) made here rather than through libpng so that the deflate
// stream is made in parallel: rows are Sub-filtered, split into pieces of >= 256 KiB (at most 16,
// whatever the core count, so the bytes never depend on the machine), each
// piece deflated on its own (primed with the 32 KiB before it, as pigz does) and the pieces
// joined into one zlib stream. At 1280x960 the single-threaded deflate was ~0.1 s of CPU.
#include <cstdint>
#include <vector>

namespace pov::cli {

// The bytes of a whole PNG file (signature, IHDR, sRGB, IDAT, IEND). codes: height rows of
// width * channels samples (channels 3 = RGB or 4 = RGBA), row 0 at the top, each an 8- or
// 16-bit code (bits 8 or 16). Throws std::runtime_error on a zlib failure.
std::vector<unsigned char> png_file(int width, int height, int channels, int bits, const uint16_t* codes);

}  // namespace pov::cli
