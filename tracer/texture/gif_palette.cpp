// GIF reading for palette indices (GIF87a/89a: screen descriptor, colour tables, graphic
// control extension, image descriptor, variable-width LZW codes, interlaced row order).
#include "tracer/texture/gif_palette.hpp"

#include "tracer/texture/file_bytes.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>

namespace pov::tex {

namespace {

struct GifReader {
    const std::vector<uint8_t>& b;
    size_t pos = 0;
    bool ok = true;
    int byte() {
        if (pos >= b.size()) {
            ok = false;
            return 0;
        }
        return b[pos++];
    }
    int le16() {
        const int lo = byte();
        return lo | (byte() << 8);
    }
};

std::vector<std::array<float, 4>> colour_table(GifReader& r, int size) {
    std::vector<std::array<float, 4>> t(static_cast<size_t>(size));
    for (auto& e : t) {
        const int red = r.byte(), green = r.byte(), blue = r.byte();
        e = {red / 255.0f, green / 255.0f, blue / 255.0f, 1.0f};
    }
    return t;
}

// Variable-width LZW (GIF's flavour: codes LSB first, width grows up to 12 bits, clear and
// end codes). Fills `out` with up to out.size() indices; false on a malformed stream.
bool lzw_decode(const std::vector<uint8_t>& data, int min_size, std::vector<uint8_t>& out) {
    if (min_size < 2 || min_size > 8) return false;
    const int clear = 1 << min_size, end = clear + 1;
    std::vector<uint16_t> prefix(4096);
    std::vector<uint8_t> suffix(4096), stack(4097);
    int width = min_size + 1, next = end + 1, prev = -1;
    uint8_t first = 0;
    size_t produced = 0, bitpos = 0;
    const size_t bits = data.size() * 8;
    for (int k = 0; k < clear; ++k) suffix[size_t(k)] = uint8_t(k);
    while (produced < out.size()) {
        if (bitpos + size_t(width) > bits) break;  // data ends early: keep what was decoded
        int code = 0;
        for (int i = 0; i < width; ++i, ++bitpos) code |= ((data[bitpos / 8] >> (bitpos % 8)) & 1) << i;
        if (code == clear) {
            width = min_size + 1;
            next = end + 1;
            prev = -1;
            continue;
        }
        if (code == end) break;
        int cur = code, sp = 0;
        if (prev < 0) {
            if (code >= clear) return false;
            first = uint8_t(code);
            out[produced++] = first;
            prev = code;
            continue;
        }
        if (code > next || code >= 4096) return false;
        if (code == next) {  // the KwKwK case
            stack[size_t(sp++)] = first;
            cur = prev;
        }
        while (cur >= clear) {
            if (sp >= 4096 || cur >= next) return false;
            stack[size_t(sp++)] = suffix[size_t(cur)];
            cur = prefix[size_t(cur)];
        }
        first = uint8_t(cur);
        stack[size_t(sp++)] = first;
        while (sp > 0 && produced < out.size()) out[produced++] = stack[size_t(--sp)];
        if (next < 4096) {
            prefix[size_t(next)] = uint16_t(prev);
            suffix[size_t(next)] = first;
            ++next;
            if (next == (1 << width) && width < 12) ++width;
        }
        prev = code;
    }
    return produced > 0;
}

}  // namespace

std::optional<GifIndexed> read_gif_indices(const std::string& path, std::string& error) {
    std::vector<uint8_t> file;
    if (!read_file_bytes(path, file, error)) return std::nullopt;
    return parse_gif_indices(file, error);
}

std::optional<GifIndexed> parse_gif_indices(const std::vector<uint8_t>& file, std::string& error) {
    if (file.size() < 13 || std::memcmp(file.data(), "GIF8", 4) != 0) {
        error = "not a GIF file";
        return std::nullopt;
    }
    GifReader r{file, 6};
    r.le16();  // screen width and height
    r.le16();
    const int flags = r.byte();
    r.byte();  // background colour
    r.byte();  // aspect ratio
    std::vector<std::array<float, 4>> global;
    if (flags & 0x80) global = colour_table(r, 1 << ((flags & 7) + 1));
    int transparent = -1;
    while (r.ok) {
        const int block = r.byte();
        if (!r.ok || block == 0x3B) break;
        if (block == 0x21) {  // extension: label, then sub-blocks
            const int label = r.byte();
            for (int len; r.ok && (len = r.byte()) > 0;) {
                const size_t start = r.pos;
                if (label == 0xF9 && len >= 4) {
                    const int packed = r.byte();
                    r.le16();
                    const int idx = r.byte();
                    transparent = (packed & 1) ? idx : -1;
                }
                r.pos = start + size_t(len);
            }
            continue;
        }
        if (block != 0x2C) break;
        r.le16();  // left, top
        r.le16();
        const int w = r.le16(), h = r.le16(), iflags = r.byte();
        std::vector<std::array<float, 4>> palette = global;
        if (iflags & 0x80) palette = colour_table(r, 1 << ((iflags & 7) + 1));
        const int min_size = r.byte();
        std::vector<uint8_t> data;
        for (int len; r.ok && (len = r.byte()) > 0;) {
            if (r.pos + size_t(len) > file.size()) {
                r.ok = false;
                break;
            }
            data.insert(data.end(), file.begin() + long(r.pos), file.begin() + long(r.pos) + len);
            r.pos += size_t(len);
        }
        if (!r.ok || w <= 0 || h <= 0 || palette.empty() || min_size < 2 || min_size > 8) break;
        // Each LZW code takes at least min_size + 1 bits and gives at most 4096 indices: a
        // frame larger than its data could ever fill is refused before its memory is taken
        // (a 56-byte file claiming 26728 x 24933 pixels held the fuzzer for minutes).
        if (size_t(w) * size_t(h) > data.size() * 8 / size_t(min_size + 1) * 4096) break;
        std::vector<uint8_t> seq(size_t(w) * size_t(h), 0);
        if (!lzw_decode(data, min_size, seq)) break;
        GifIndexed out;
        out.width = w;
        out.height = h;
        out.indices.resize(seq.size());
        // Interlaced images store rows 0, 8, 16..., then 4, 12..., then 2, 6..., then 1, 3...
        std::vector<int> rows;
        if (iflags & 0x40) {
            const int starts[4] = {0, 4, 2, 1}, steps[4] = {8, 8, 4, 2};
            for (int pass = 0; pass < 4; ++pass)
                for (int y = starts[pass]; y < h; y += steps[pass]) rows.push_back(y);
        } else {
            for (int y = 0; y < h; ++y) rows.push_back(y);
        }
        for (int i = 0; i < h; ++i)
            std::memcpy(&out.indices[size_t(rows[size_t(i)]) * size_t(w)], &seq[size_t(i) * size_t(w)], size_t(w));
        if (transparent >= 0 && transparent < int(palette.size())) palette[size_t(transparent)][3] = 0.0f;
        const int max_index = *std::max_element(out.indices.begin(), out.indices.end());
        while (int(palette.size()) <= max_index) palette.push_back({0.0f, 0.0f, 0.0f, 1.0f});
        out.palette = std::move(palette);
        return out;
    }
    error = "corrupt or truncated GIF";
    return std::nullopt;
}

}  // namespace pov::tex
