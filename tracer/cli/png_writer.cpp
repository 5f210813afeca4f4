#include "tracer/cli/png_writer.hpp"

#include <tbb/parallel_for.h>
#include <zlib.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace pov::cli {

namespace {

constexpr int kDeflateLevel = 4;                   // see deflate_piece
constexpr std::size_t kWindow = 32768;           // deflate's history: the dictionary of a piece
constexpr std::size_t kMinPiece = 256 * 1024;    // smaller pieces would cost more than they save
constexpr std::size_t kMaxIdat = 1u << 20;       // IDAT chunk size (any is valid)
constexpr std::size_t kMaxPieces = 16;            // enough for the cores of one machine

void put32(std::vector<unsigned char>& out, uint32_t v) {
    out.push_back(static_cast<unsigned char>(v >> 24));
    out.push_back(static_cast<unsigned char>(v >> 16));
    out.push_back(static_cast<unsigned char>(v >> 8));
    out.push_back(static_cast<unsigned char>(v));
}

// A chunk: length, type, data, CRC-32 of type and data.
void put_chunk(std::vector<unsigned char>& out, const char* type, const unsigned char* data, std::size_t n) {
    put32(out, static_cast<uint32_t>(n));
    out.insert(out.end(), type, type + 4);
    if (n) out.insert(out.end(), data, data + n);
    uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(type), 4);
    if (n) crc = crc32_z(crc, data, n);
    put32(out, static_cast<uint32_t>(crc));
}

// Raw deflate of in[begin, end) primed with the window before `begin`; the last piece ends
// the stream (Z_FINISH), the others end on a byte boundary (Z_SYNC_FLUSH) so that pieces
// can be joined as they are.
std::vector<unsigned char> deflate_piece(const std::vector<unsigned char>& in, std::size_t begin, std::size_t end,
                                         bool last) {
    z_stream z{};
    // Level 4 (zlib's "fast" group): about 3x faster than the default 6 on rendered images, for
    // files about 9% larger (a 1280x960 16-bit render: 0.09 s instead of 0.28 s of one core,
    // 30% of a fog and sky scene's whole CPU time at level 6).
    if (deflateInit2(&z, kDeflateLevel, Z_DEFLATED, -15, 8, Z_FILTERED) != Z_OK) throw std::runtime_error("zlib: deflateInit2 failed");
    if (begin > 0) {
        const std::size_t d = std::min(begin, kWindow);
        deflateSetDictionary(&z, in.data() + begin - d, static_cast<uInt>(d));
    }
    std::vector<unsigned char> out(deflateBound(&z, static_cast<uLong>(end - begin)) + 64);
    z.next_in = const_cast<Bytef*>(in.data() + begin);
    z.avail_in = static_cast<uInt>(end - begin);
    z.next_out = out.data();
    z.avail_out = static_cast<uInt>(out.size());
    const int rc = deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH);
    const bool ok = last ? rc == Z_STREAM_END : (rc == Z_OK && z.avail_in == 0);
    out.resize(out.size() - z.avail_out);
    deflateEnd(&z);
    if (!ok) throw std::runtime_error("zlib: deflate failed");
    return out;
}

}  // namespace

std::vector<unsigned char> png_file(int width, int height, int channels, int bits, const uint16_t* codes) {
    const std::size_t bps = bits == 16 ? 2 : 1, bpp = std::size_t(channels) * bps;
    const std::size_t samples = std::size_t(width) * std::size_t(channels), row_bytes = std::size_t(width) * bpp;
    const std::size_t stride = row_bytes + 1;  // filter type byte + row
    // Sub filter (type 1): each byte minus the byte one pixel to its left.
    std::vector<unsigned char> filtered(std::size_t(height) * stride);
    tbb::parallel_for(0, height, [&](int y) {
        const uint16_t* src = codes + std::size_t(y) * samples;
        unsigned char* row = filtered.data() + std::size_t(y) * stride;
        row[0] = 1;
        unsigned char* raw = row + 1;
        for (std::size_t i = 0; i < samples; ++i) {
            if (bps == 2) {  // PNG is big-endian
                raw[2 * i] = static_cast<unsigned char>(src[i] >> 8);
                raw[2 * i + 1] = static_cast<unsigned char>(src[i] & 0xff);
            } else {
                raw[i] = static_cast<unsigned char>(src[i]);
            }
        }
        for (std::size_t i = row_bytes; i-- > bpp;) raw[i] = static_cast<unsigned char>(raw[i] - raw[i - bpp]);
    });

    // Pieces of whole rows: one per kMinPiece bytes, at most kMaxPieces, never a function of the
    // core count, so that the file's bytes are the same on every machine and in every process
    // (an MPI rank bound to one core, a merge of --tile parts: docs/animation.md).
    const std::size_t total = filtered.size();
    const std::size_t pieces = std::clamp<std::size_t>(total / kMinPiece, 1, kMaxPieces);
    std::vector<std::size_t> cut(pieces + 1);
    for (std::size_t k = 0; k <= pieces; ++k) cut[k] = (std::size_t(height) * k / pieces) * stride;
    std::vector<std::vector<unsigned char>> deflated(pieces);
    std::vector<uLong> adler(pieces);
    tbb::parallel_for(std::size_t(0), pieces, [&](std::size_t k) {
        deflated[k] = deflate_piece(filtered, cut[k], cut[k + 1], k + 1 == pieces);
        adler[k] = adler32_z(1L, filtered.data() + cut[k], cut[k + 1] - cut[k]);
    });
    uLong sum = adler[0];
    for (std::size_t k = 1; k < pieces; ++k) sum = adler32_combine(sum, adler[k], z_off_t(cut[k + 1] - cut[k]));

    // The zlib stream: header (deflate, 32 KiB window, level group 1 = "fast" for levels 2-5,
    // with its check bits), pieces, Adler-32.
    std::vector<unsigned char> stream{0x78, 0x5e};
    for (const auto& d : deflated) stream.insert(stream.end(), d.begin(), d.end());
    put32(stream, static_cast<uint32_t>(sum));

    std::vector<unsigned char> out{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    out.reserve(stream.size() + 12 * (stream.size() / kMaxIdat + 1) + 64);
    std::vector<unsigned char> ihdr;
    put32(ihdr, static_cast<uint32_t>(width));
    put32(ihdr, static_cast<uint32_t>(height));
    ihdr.push_back(static_cast<unsigned char>(bits));
    ihdr.push_back(channels == 4 ? 6 : 2);  // colour type: RGBA or RGB
    ihdr.push_back(0);                      // compression: deflate
    ihdr.push_back(0);                      // filter method 0
    ihdr.push_back(0);                      // no interlace
    put_chunk(out, "IHDR", ihdr.data(), ihdr.size());
    const unsigned char intent = 0;  // sRGB, perceptual rendering intent
    put_chunk(out, "sRGB", &intent, 1);
    for (std::size_t at = 0; at < stream.size(); at += kMaxIdat)
        put_chunk(out, "IDAT", stream.data() + at, std::min(kMaxIdat, stream.size() - at));
    put_chunk(out, "IEND", nullptr, 0);
    return out;
}

}  // namespace pov::cli
