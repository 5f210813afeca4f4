// df3 reading and sampling (see density_file.hpp).
#include "tracer/texture/density_file.hpp"

#include <cmath>

#include "tracer/texture/file_bytes.hpp"

namespace pov::tex {

std::optional<DensityFile> parse_df3(const std::vector<unsigned char>& b, std::string& err) {
    if (b.size() < 6) {
        err = "the file is too short for a df3 header (" + std::to_string(b.size()) + " bytes, 6 needed)";
        return std::nullopt;
    }
    DensityFile d;
    d.sx = std::size_t(b[0]) << 8 | b[1];
    d.sy = std::size_t(b[2]) << 8 | b[3];
    d.sz = std::size_t(b[4]) << 8 | b[5];
    const std::size_t n = d.sx * d.sy * d.sz, len = b.size() - 6;
    if (n != 0 && len == 4 * n) d.bytes = 4;
    else if (n != 0 && len == 2 * n) d.bytes = 2;
    else if (len == n) d.bytes = 1;
    else {
        err = "invalid density file size: " + std::to_string(len) + " bytes of data for " + std::to_string(d.sx) +
              "x" + std::to_string(d.sy) + "x" + std::to_string(d.sz) + " voxels (1, 2 or 4 bytes each)";
        return std::nullopt;
    }
    const double scale = d.bytes == 4 ? 4294967295.0 : d.bytes == 2 ? 65535.0 : 255.0;
    d.values.resize(n);
    const unsigned char* p = b.data() + 6;
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t v = 0;
        for (int k = 0; k < d.bytes; ++k) v = v << 8 | *p++;
        d.values[i] = double(v) / scale;
    }
    return d;
}

std::optional<DensityFile> read_df3(const std::string& path, std::string& err) {
    std::vector<std::uint8_t> bytes;
    std::string why;
    if (!read_file_bytes(path, bytes, why)) {
        err = "cannot read density file '" + path + "' (" + why + ")";
        return std::nullopt;
    }
    std::optional<DensityFile> d = parse_df3(bytes, err);
    if (!d) err = "density file '" + path + "': " + err;
    return d;
}

namespace {
// POV-Ray's intp3: the Catmull-Rom cubic through fb (t = 0) and fc (t = 1), in float.
float cubic(float t, float fa, float fb, float fc, float fd) {
    const float b = (fc - fa) * 0.5f;
    const float d = (fd - fb) * 0.5f;
    const float e = 2.0f * (fb - fc) + b + d;
    const float f = -3.0f * (fb - fc) - 2.0f * b - d;
    return ((e * t + f) * t + b) * t + fb;
}
// POV-Ray's zmax on its unsigned indices: one below 0 wraps around 2^64 first, so it is
// (2^64 - 1) mod n (the last voxel when n is a power of two), as POV-Ray computes it.
std::size_t wrap(std::size_t i, std::size_t n) { return i % n; }
}  // namespace

double DensityFile::sample(const Vec3& p, int interpolation) const {
    if (sx == 0 || sy == 0 || sz == 0) return 0.0;
    if (!(p.x >= 0.0 && p.x < 1.0 && p.y >= 0.0 && p.y < 1.0 && p.z >= 0.0 && p.z < 1.0)) return 0.0;
    double v;
    switch (interpolation % 10) {
        case 0: {
            const std::size_t x = std::size_t(p.x * double(sx)), y = std::size_t(p.y * double(sy)),
                              z = std::size_t(p.z * double(sz));
            v = (x < sx && y < sy && z < sz) ? at(x, y, z) : 0.0;
            break;
        }
        case 1: {
            double xx = p.x * double(sx), yy = p.y * double(sy), zz = p.z * double(sz);
            const std::size_t x1 = std::size_t(xx), y1 = std::size_t(yy), z1 = std::size_t(zz);
            const std::size_t x2 = (x1 + 1) % sx, y2 = (y1 + 1) % sy, z2 = (z1 + 1) % sz;
            xx -= std::floor(xx);
            yy -= std::floor(yy);
            zz -= std::floor(zz);
            const double xi = 1.0 - xx, yi = 1.0 - yy;
            v = ((at(x1, y1, z1) * xi + at(x2, y1, z1) * xx) * yi + (at(x1, y2, z1) * xi + at(x2, y2, z1) * xx) * yy) *
                    (1.0 - zz) +
                ((at(x1, y1, z2) * xi + at(x2, y1, z2) * xx) * yi + (at(x1, y2, z2) * xi + at(x2, y2, z2) * xx) * yy) *
                    zz;
            break;
        }
        default: {
            double xx = p.x * double(sx), yy = p.y * double(sy), zz = p.z * double(sz);
            const std::size_t x1 = std::size_t(xx), y1 = std::size_t(yy), z1 = std::size_t(zz);
            xx -= std::floor(xx);
            yy -= std::floor(yy);
            zz -= std::floor(zz);
            const std::size_t k[4] = {wrap(z1 - 1, sz), wrap(z1, sz), wrap(z1 + 1, sz), wrap(z1 + 2, sz)};
            float m[4][4];
            for (std::size_t i = 0; i < 4; ++i) {
                const std::size_t ii = wrap(i + x1 - 1, sx);
                for (std::size_t j = 0; j < 4; ++j) {
                    const std::size_t jj = wrap(j + y1 - 1, sy);
                    m[i][j] = cubic(float(zz), float(at(ii, jj, k[0])), float(at(ii, jj, k[1])), float(at(ii, jj, k[2])),
                                    float(at(ii, jj, k[3])));
                }
            }
            float row[4];
            for (int i = 0; i < 4; ++i) row[i] = cubic(float(yy), m[i][0], m[i][1], m[i][2], m[i][3]);
            v = cubic(float(xx), row[0], row[1], row[2], row[3]);
            break;
        }
    }
    return v < 0.0 ? 0.0 : v;
}

}  // namespace pov::tex
