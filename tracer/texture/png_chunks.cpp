// PNG chunks and rows (png_chunks.hpp).
#include "tracer/texture/png_chunks.hpp"

#include <zlib.h>

#include <cstdlib>
#include <cstring>

namespace pov::tex {

namespace {

std::uint32_t png_chunk_be32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

int png_paeth_predictor(int a, int b, int c) {
    const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    if (pa <= pb && pa <= pc) return a;
    return pb <= pc ? b : c;
}

}  // namespace

bool read_png_chunks(const std::vector<std::uint8_t>& file, PngChunks& out, std::string& error) {
    static const std::uint8_t kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    if (file.size() < 8 || std::memcmp(file.data(), kSignature, 8) != 0) {
        error = "not a PNG file";
        return false;
    }
    for (std::size_t pos = 8; pos + 12 <= file.size();) {
        const std::uint32_t len = png_chunk_be32(&file[pos]);
        if (len > file.size() - pos - 12) {
            error = "truncated chunk";
            return false;
        }
        const std::uint8_t* type = &file[pos + 4];
        const std::uint8_t* data = &file[pos + 8];
        if (std::memcmp(type, "IHDR", 4) == 0 && len >= 13) {
            out.width = png_chunk_be32(data);
            out.height = png_chunk_be32(data + 4);
            out.depth = data[8];
            out.colour_type = data[9];
            out.interlace = data[12];
            out.header = true;
        } else if (std::memcmp(type, "PLTE", 4) == 0) {
            for (std::uint32_t i = 0; i + 3 <= len && out.palette.size() < 256; i += 3)
                out.palette.push_back({data[i] / 255.0f, data[i + 1] / 255.0f, data[i + 2] / 255.0f, 1.0f});
        } else if (std::memcmp(type, "tRNS", 4) == 0) {
            out.has_trns = true;
            out.trns.assign(data, data + len);
        } else if (std::memcmp(type, "IDAT", 4) == 0) {
            out.idat.insert(out.idat.end(), data, data + len);
        } else if (std::memcmp(type, "sRGB", 4) == 0) {
            out.srgb = true;
        } else if (std::memcmp(type, "gAMA", 4) == 0 && len >= 4) {
            out.gama = png_chunk_be32(data) / 100000.0;
        } else if (std::memcmp(type, "IEND", 4) == 0) {
            out.ended = true;
            break;
        }
        pos += 12 + std::size_t(len);
    }
    return true;
}

bool png_unfilter_rows(const PngChunks& c, std::size_t row_bytes, std::size_t bpp,
                       std::vector<std::uint8_t>& rows, std::string& error) {
    const std::size_t stride = row_bytes + 1, height = c.height;
    // Deflate expands at most 1032:1 (RFC 1951: a 258-byte match in as little as 2 bits), so
    // image data that cannot hold the rows is refused before their memory is taken.
    if (stride * height > c.idat.size() * 1032 + 64) {
        error = "corrupt or truncated image data";
        return false;
    }
    rows.assign(stride * height, 0);
    z_stream zs{};
    if (inflateInit(&zs) != Z_OK) {
        error = "zlib failure";
        return false;
    }
    zs.next_in = const_cast<Bytef*>(c.idat.data());
    zs.avail_in = uInt(c.idat.size());
    zs.next_out = rows.data();
    zs.avail_out = uInt(rows.size());
    const int rc = inflate(&zs, Z_FINISH);
    const std::size_t produced = rows.size() - zs.avail_out;
    inflateEnd(&zs);
    if ((rc != Z_STREAM_END && rc != Z_BUF_ERROR && rc != Z_OK) || produced != rows.size()) {
        error = "corrupt or truncated image data";
        return false;
    }
    // In place: a byte's left neighbour (a) is already unfiltered in this row, and the row
    // above (b, c) was unfiltered before it; the first row's row above is zeros.
    for (std::size_t y = 0; y < height; ++y) {
        std::uint8_t* cur = &rows[y * stride + 1];
        const std::uint8_t* prev = y > 0 ? &rows[(y - 1) * stride + 1] : nullptr;
        const int filter = cur[-1];
        for (std::size_t i = 0; i < row_bytes; ++i) {
            const int x = cur[i], a = i >= bpp ? cur[i - bpp] : 0, b = prev ? prev[i] : 0,
                      cc = (prev && i >= bpp) ? prev[i - bpp] : 0;
            int v;
            switch (filter) {
                case 0: v = x; break;
                case 1: v = x + a; break;
                case 2: v = x + b; break;
                case 3: v = x + (a + b) / 2; break;
                case 4: v = x + png_paeth_predictor(a, b, cc); break;
                default: error = "bad row filter"; return false;
            }
            cur[i] = std::uint8_t(v);
        }
    }
    return true;
}

}  // namespace pov::tex
