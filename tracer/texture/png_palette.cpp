// Indexed PNG reading (PNG specification, ISO/IEC 15948: chunks, zlib stream, row filters).
#include "tracer/texture/png_palette.hpp"

#include "tracer/texture/file_bytes.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

namespace pov::tex {

namespace {

uint32_t be32(const uint8_t* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]; }

int paeth(int a, int b, int c) {
    const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    if (pa <= pb && pa <= pc) return a;
    return pb <= pc ? b : c;
}

}  // namespace

std::optional<PngInfo> read_png_info(const std::string& path, std::string& error) {
    std::vector<uint8_t> file;
    if (!read_file_bytes(path, file, error)) return std::nullopt;
    return parse_png_info(file, error);
}

std::optional<PngInfo> parse_png_info(const std::vector<uint8_t>& file, std::string& error) {
    static const uint8_t kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    if (file.size() < 8 || std::memcmp(file.data(), kSignature, 8) != 0) {
        error = "not a PNG file";
        return std::nullopt;
    }
    PngInfo out;
    uint32_t width = 0, height = 0;
    int depth = 0, colour_type = -1, interlace = 0;
    bool have_header = false;
    std::vector<std::array<float, 4>> palette;
    std::vector<uint8_t> alpha, idat;
    size_t pos = 8;
    while (pos + 12 <= file.size()) {
        const uint32_t len = be32(&file[pos]);
        if (len > file.size() - pos - 12) {
            error = "truncated chunk";
            return std::nullopt;
        }
        const uint8_t* type = &file[pos + 4];
        const uint8_t* data = &file[pos + 8];
        if (std::memcmp(type, "IHDR", 4) == 0 && len >= 13) {
            width = be32(data);
            height = be32(data + 4);
            depth = data[8];
            colour_type = data[9];
            interlace = data[12];
            have_header = true;
        } else if (std::memcmp(type, "PLTE", 4) == 0) {
            for (uint32_t i = 0; i + 3 <= len && palette.size() < 256; i += 3)
                palette.push_back({data[i] / 255.0f, data[i + 1] / 255.0f, data[i + 2] / 255.0f, 1.0f});
        } else if (std::memcmp(type, "tRNS", 4) == 0) {
            alpha.assign(data, data + len);
        } else if (std::memcmp(type, "IDAT", 4) == 0) {
            idat.insert(idat.end(), data, data + len);
        } else if (std::memcmp(type, "sRGB", 4) == 0) {
            out.srgb_chunk = true;
        } else if (std::memcmp(type, "gAMA", 4) == 0 && len >= 4) {
            out.gama = be32(data) / 100000.0;
        } else if (std::memcmp(type, "IEND", 4) == 0) {
            break;
        }
        pos += 12 + size_t(len);
    }
    if (!have_header) {
        error = "PNG without a header";
        return std::nullopt;
    }
    out.width = int(width);
    out.height = int(height);
    out.colour_type = colour_type;
    if (colour_type != 3 || interlace != 0) return out;  // no indices to read (Adam7 not handled)
    if (!(depth == 1 || depth == 2 || depth == 4 || depth == 8) || width == 0 || height == 0 ||
        width > (1u << 20) || height > (1u << 20) || uint64_t(width) * height > (uint64_t(1) << 28) ||
        palette.empty()) {
        error = "bad indexed PNG header";
        return std::nullopt;
    }
    for (size_t i = 0; i < alpha.size() && i < palette.size(); ++i) palette[i][3] = alpha[i] / 255.0f;

    const size_t row_bytes = (size_t(width) * size_t(depth) + 7) / 8;
    // Deflate expands at most 1032:1 (RFC 1951: a 258-byte match in as little as 2 bits), so
    // image data that cannot hold the rows is refused before their memory is taken.
    if ((row_bytes + 1) * height > idat.size() * 1032 + 64) {
        error = "corrupt or truncated image data";
        return std::nullopt;
    }
    std::vector<uint8_t> raw((row_bytes + 1) * height);
    z_stream zs{};
    if (inflateInit(&zs) != Z_OK) {
        error = "zlib failure";
        return std::nullopt;
    }
    zs.next_in = idat.data();
    zs.avail_in = uInt(idat.size());
    zs.next_out = raw.data();
    zs.avail_out = uInt(raw.size());
    const int rc = inflate(&zs, Z_FINISH);
    const size_t produced = raw.size() - zs.avail_out;
    inflateEnd(&zs);
    if ((rc != Z_STREAM_END && rc != Z_BUF_ERROR && rc != Z_OK) || produced != raw.size()) {
        error = "corrupt or truncated image data";
        return std::nullopt;
    }

    out.indices.resize(size_t(width) * height);
    std::vector<uint8_t> prev(row_bytes, 0), cur(row_bytes);
    int max_index = 0;
    for (uint32_t y = 0; y < height; ++y) {
        const uint8_t* line = &raw[y * (row_bytes + 1)];
        const int filter = line[0];
        for (size_t i = 0; i < row_bytes; ++i) {
            const int x = line[1 + i], a = i > 0 ? cur[i - 1] : 0, b = prev[i], c = i > 0 ? prev[i - 1] : 0;
            int v;
            switch (filter) {
                case 0: v = x; break;
                case 1: v = x + a; break;
                case 2: v = x + b; break;
                case 3: v = x + (a + b) / 2; break;
                case 4: v = x + paeth(a, b, c); break;
                default: error = "bad row filter"; return std::nullopt;
            }
            cur[i] = uint8_t(v);
        }
        for (uint32_t x = 0; x < width; ++x) {
            const size_t bit = size_t(x) * size_t(depth);
            const int shift = 8 - depth - int(bit % 8);
            const int idx = (cur[bit / 8] >> shift) & ((1 << depth) - 1);
            out.indices[size_t(y) * width + x] = uint8_t(idx);
            max_index = std::max(max_index, idx);
        }
        std::swap(prev, cur);
    }
    while (int(palette.size()) <= max_index) palette.push_back({0.0f, 0.0f, 0.0f, 1.0f});
    out.palette = std::move(palette);
    out.indexed = true;
    return out;
}

}  // namespace pov::tex
