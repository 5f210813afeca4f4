// The direct PNG reader (png_decode.hpp). PNG specification (ISO/IEC 15948): chunks, one zlib
// stream over the IDAT chunks, one filter byte per row (none, sub, up, average, Paeth, over
// whole bytes, with the left neighbour one pixel back).
#include "tracer/texture/png_decode.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "tracer/texture/png_palette.hpp"

namespace pov::tex {

namespace {

uint32_t png_be32(const uint8_t* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]; }

int png_paeth_pick(int a, int b, int c) {
    const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    if (pa <= pb && pa <= pc) return a;
    return pb <= pc ? b : c;
}

}  // namespace

std::optional<ImageData> decode_png_direct(const std::vector<uint8_t>& file) {
    static const uint8_t kSig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    if (file.size() < 8 || std::memcmp(file.data(), kSig, 8) != 0) return std::nullopt;
    uint32_t width = 0, height = 0;
    int depth = 0, ctype = -1, interlace = 0;
    bool header = false, trns = false, ended = false;
    std::vector<uint8_t> idat;
    for (size_t pos = 8; pos + 12 <= file.size();) {
        const uint32_t len = png_be32(&file[pos]);
        if (len > file.size() - pos - 12) return std::nullopt;
        const uint8_t* type = &file[pos + 4];
        const uint8_t* data = &file[pos + 8];
        if (std::memcmp(type, "IHDR", 4) == 0 && len >= 13) {
            width = png_be32(data);
            height = png_be32(data + 4);
            depth = data[8];
            ctype = data[9];
            interlace = data[12];
            header = true;
        } else if (std::memcmp(type, "tRNS", 4) == 0) {
            trns = true;
        } else if (std::memcmp(type, "IDAT", 4) == 0) {
            idat.insert(idat.end(), data, data + len);
        } else if (std::memcmp(type, "IEND", 4) == 0) {
            ended = true;
            break;
        }
        pos += 12 + size_t(len);
    }
    if (!header || !ended || interlace != 0 || width == 0 || height == 0 || width > (1u << 20) ||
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
    if (trns && ctype != 3) return std::nullopt;  // a colour key: OpenImageIO adds an alpha channel
    // the sRGB and gAMA chunks; for a palette image its palette (with tRNS alpha) and indices
    std::string err;
    auto parsed = parse_png_info(file, err);
    if (!parsed || (ctype == 3 && !parsed->indexed)) return std::nullopt;
    PngInfo info = std::move(*parsed);
    const size_t bpp = size_t(std::max(1, samples * depth / 8));  // filter distance in bytes
    const size_t row_bytes = (size_t(width) * size_t(samples) * size_t(depth) + 7) / 8;
    if ((row_bytes + 1) * height > idat.size() * 1032 + 64) return std::nullopt;
    std::vector<uint8_t> raw((row_bytes + 1) * height);
    z_stream zs{};
    if (inflateInit(&zs) != Z_OK) return std::nullopt;
    zs.next_in = idat.data();
    zs.avail_in = uInt(idat.size());
    zs.next_out = raw.data();
    zs.avail_out = uInt(raw.size());
    const int rc = inflate(&zs, Z_FINISH);
    const size_t produced = raw.size() - zs.avail_out;
    inflateEnd(&zs);
    if ((rc != Z_STREAM_END && rc != Z_BUF_ERROR && rc != Z_OK) || produced != raw.size()) return std::nullopt;

    ImageData img;
    img.width = int(width);
    img.height = int(height);
    img.format = "png";
    img.bits_per_sample = ctype == 3 ? 8 : depth;  // a palette is expanded to 8-bit colours
    img.palette_in_file = ctype == 3;
    img.srgb_in_file = info.srgb_chunk;
    img.file_gamma = info.gama > 0.0 ? 1.0 / info.gama : 0.0;
    const bool alpha = ctype == 4 || ctype == 6 || (ctype == 3 && trns);
    const int colours = (ctype == 0 || ctype == 4) ? 1 : 3;
    img.channels = colours + (alpha ? 1 : 0);
    img.has_alpha = alpha;
    img.is_gray = colours == 1;
    img.pixels.assign(size_t(width) * height * 4, 1.0f);

    std::vector<uint8_t> prev(row_bytes, 0), cur(row_bytes);
    // OpenImageIO's integer-to-float conversion: a multiplication by the reciprocal
    const float scale = depth == 16 ? 1.0f / 65535.0f : 1.0f / 255.0f;
    for (uint32_t y = 0; y < height; ++y) {
        const uint8_t* line = &raw[size_t(y) * (row_bytes + 1)];
        const int filter = line[0];
        for (size_t i = 0; i < row_bytes; ++i) {
            const int x = line[1 + i], a = i >= bpp ? cur[i - bpp] : 0, b = prev[i], c = i >= bpp ? prev[i - bpp] : 0;
            int v;
            switch (filter) {
                case 0: v = x; break;
                case 1: v = x + a; break;
                case 2: v = x + b; break;
                case 3: v = x + (a + b) / 2; break;
                case 4: v = x + png_paeth_pick(a, b, c); break;
                default: return std::nullopt;
            }
            cur[i] = uint8_t(v);
        }
        float* out = &img.pixels[size_t(y) * width * 4];
        for (uint32_t px = 0; px < width; ++px, out += 4) {
            if (ctype == 3) {
                const auto& e = info.palette[info.indices[size_t(y) * width + px]];  // bytes / 255
                for (int k = 0; k < 3; ++k) out[k] = float(int(e[size_t(k)] * 255.0f + 0.5f)) * scale;
                if (alpha) out[3] = float(int(e[3] * 255.0f + 0.5f)) * scale;
                continue;
            }
            float s[4];
            for (int k = 0; k < samples; ++k) {
                const size_t at = size_t(px) * size_t(samples) + size_t(k);
                s[k] = depth == 16 ? float(int(cur[at * 2]) << 8 | cur[at * 2 + 1]) * scale : float(cur[at]) * scale;
            }
            if (colours == 1) out[0] = out[1] = out[2] = s[0];
            else for (int k = 0; k < 3; ++k) out[k] = s[k];
            if (alpha) out[3] = s[samples - 1];
        }
        std::swap(prev, cur);
    }
    if (ctype == 3) {
        img.indexed = true;
        img.indices = std::move(info.indices);
        img.palette = std::move(info.palette);
    }
    return img;
}

}  // namespace pov::tex
