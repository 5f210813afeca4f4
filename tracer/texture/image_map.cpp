// POV-Ray 3.7 image lookups; see image_map.hpp. Colours are single precision where POV-Ray's
// are (its Colour is float), interpolation sums in double as there.
#include "tracer/texture/image_map.hpp"
#include "tracer/texture/constants.hpp"

#include <cmath>

namespace pov::tex {

namespace {

constexpr double kEpsilon = 1e-10;

using Colour5 = std::array<float, 5>;  // r, g, b, filter, transmit

// fmod into [0, limit) (POV-Ray's wrap(), source/base/types.h).
double wrap(double v, double limit) {
    double t = std::fmod(v, limit);
    if (t < 0.0) t += limit;
    if (t >= limit) t = 0.0;
    return t;
}

// The angle of (x, z) from +x towards +z, as a fraction of a turn, POV-Ray's way (acos).
double turn_angle(double x, double z, double len) {
    double theta;
    if (z == 0.0) theta = x > 0 ? 0.0 : kPi;
    else {
        theta = std::acos(x / len);
        if (z < 0.0) theta = kTwoPi - theta;
    }
    return theta;
}

bool planar(const ImageMap& m, const Vec3& p, double& u, double& v) {
    for (int a = 0; a < 3; ++a) {
        const double g = m.gradient[a], c = p[a];
        if (g == 0.0) continue;
        if (m.once && (c < 0.0 || c > 1.0)) return false;
        if (g > 0) u = std::fmod(c * m.fwidth, m.fwidth);
        else v = std::fmod(c * m.fheight, m.fheight);
    }
    return true;
}

bool spherical(const ImageMap& m, const Vec3& p, double& u, double& v) {
    double x = p.x, y = p.y, z = p.z;
    double len = std::sqrt(x * x + y * y + z * z);
    if (len == 0.0) return false;
    x /= len;
    y /= len;
    z /= len;
    const double phi = 0.5 + std::asin(y) / kPi;
    len = std::sqrt(x * x + z * z);
    const double theta = len == 0.0 ? 0.0 : turn_angle(x, z, len) / kTwoPi;
    u = theta * m.fwidth;
    v = phi * m.fheight;
    return true;
}

bool cylindrical(const ImageMap& m, const Vec3& p, double& u, double& v) {
    double x = p.x, y = p.y, z = p.z;
    if (m.once && (y < 0.0 || y > 1.0)) return false;
    v = std::fmod(y * m.fheight, m.fheight);
    double len = std::sqrt(x * x + y * y + z * z);
    if (len == 0.0) return false;
    x /= len;
    z /= len;
    len = std::sqrt(x * x + z * z);
    if (len == 0.0) return false;
    u = turn_angle(x, z, len) / kTwoPi * m.fwidth;
    return true;
}

bool torus(const ImageMap& m, const Vec3& p, double& u, double& v) {
    const double r0 = m.gradient.x;
    double x = p.x, y = p.y, z = p.z;
    double len = std::sqrt(x * x + z * z);
    if (len == 0.0) return false;
    const double theta = 0.0 - turn_angle(x, z, len);
    x = len - r0;
    len = std::sqrt(x * x + y * y);
    double phi = std::acos(-x / len);
    if (y > 0.0) phi = kTwoPi - phi;
    u = -(theta / kTwoPi) * m.fwidth;
    v = (phi / kTwoPi) * m.fheight;
    return true;
}

// One pixel (no_interpolation): coordinates clamped to the edge with `once`, wrapped
// otherwise; the colour in the form asked (premultiplied or straight).
Colour5 pixel(const ImageMap& m, double x, double y, bool premul, int& index) {
    int ix, iy;
    if (m.once) {
        ix = x < 0.0 ? 0 : x >= double(m.width) ? m.width - 1 : int(x);
        iy = y < 0.0 ? 0 : y >= double(m.height) ? m.height - 1 : int(y);
    } else {
        ix = int(wrap(x, double(m.width)));
        iy = int(wrap(y, double(m.height)));
    }
    const size_t k = size_t(iy) * size_t(m.width) + size_t(ix);
    Colour5 c;
    if (m.indexed) {
        index = m.indices[k];
        c = m.colour_map[size_t(index)];
    } else {
        index = -1;
        for (int i = 0; i < 5; ++i) c[size_t(i)] = m.rgbft[k * 5 + size_t(i)];
    }
    // Image::GetRGBFTValue: convert between the stored and the asked alpha form.
    if (m.has_transparency) {
        const float alpha = 1.0f - c[4];
        if (premul && !m.premultiplied) {
            for (int i = 0; i < 3; ++i) c[size_t(i)] *= alpha;
        } else if (!premul && m.premultiplied && alpha != 0.0f) {
            for (int i = 0; i < 3; ++i) c[size_t(i)] /= alpha;
        }
    }
    if (!m.indexed) {
        c[4] += float(m.all_transmit);  // transmit all supplements the alpha channel
        c[3] += float(m.all_filter);
    }
    return c;
}

void cubic(double* f, double x) {
    const double p = x - int(x), q = 1 - p;
    f[0] = -0.5 * p * q * q;
    f[1] = 0.5 * q * (q * (3 * p + 1) + 1);
    f[2] = 0.5 * p * (p * (3 * q + 1) + 1);
    f[3] = -0.5 * q * p * p;
}

}  // namespace

ImageMap make_image_map(const ImageData& image, bool premultiplied) {
    ImageMap m;
    m.width = image.width;
    m.height = image.height;
    m.fwidth = double(float(image.width));
    m.fheight = double(float(image.height));
    m.premultiplied = premultiplied && image.has_alpha;
    if (image.indexed) {
        m.indexed = true;
        m.indices = image.indices;
        for (const auto& e : image.palette) {
            m.colour_map.push_back({e[0], e[1], e[2], 0.0f, 1.0f - e[3]});
            if (e[3] < 1.0f) m.has_transparency = true;
        }
        m.premultiplied = false;
    } else {
        m.has_transparency = image.has_alpha;
        const size_t n = size_t(image.width) * size_t(image.height);
        m.rgbft.resize(n * 5);
        for (size_t i = 0; i < n; ++i) {
            const float* s = &image.pixels[i * 4];
            float* d = &m.rgbft[i * 5];
            d[0] = s[0];
            d[1] = s[1];
            d[2] = s[2];
            d[3] = 0.0f;
            d[4] = 1.0f - s[3];
        }
    }
    return m;
}

std::optional<ImageMap> load_image_map(const std::string& path, const ImageGammaOptions& options, std::string& error) {
    auto img = load_image(path, error);
    if (!img) return std::nullopt;
    const ImageDecoding d = resolve_image_decoding(*img, options);
    decode_image(*img, d, false);
    return make_image_map(*img, d.premultiplied);
}

bool set_index_filter(ImageMap& m, int index, double v) {
    if (!m.indexed || index < 0 || index >= int(m.colour_map.size())) return false;
    m.colour_map[size_t(index)][3] = float(v);
    return true;
}

bool set_index_transmit(ImageMap& m, int index, double v) {
    if (!m.indexed || index < 0 || index >= int(m.colour_map.size())) return false;
    m.colour_map[size_t(index)][4] = float(v);
    if (v > 0.0) m.has_transparency = true;
    return true;
}

void set_all_filter(ImageMap& m, double v) {
    m.all_filter = v;
    for (auto& e : m.colour_map) e[3] = float(v);
}

void set_all_transmit(ImageMap& m, double v) {
    m.all_transmit = v;
    for (auto& e : m.colour_map) e[4] = float(v);
    if (m.indexed && v > 0.0) m.has_transparency = true;
}

void set_repeat(ImageMap& m, double u, double v) {
    m.fwidth = double(float(double(m.width) * u));
    m.fheight = double(float(double(m.height) * v));
}

void set_offset(ImageMap& m, double u, double v) {
    m.offset_u = u * -double(m.width);
    m.offset_v = v * -double(m.height);
}

std::optional<ImageCoords> image_map_coords(const ImageMap& m, const Vec3& p) {
    double x = 0.0, y = 0.0;
    bool ok;
    switch (m.map_type) {
        case 1: ok = spherical(m, p, x, y); break;
        case 2: ok = cylindrical(m, p, x, y); break;
        case 5: ok = torus(m, p, x, y); break;
        default: ok = planar(m, p, x, y); break;
    }
    if (!ok) return std::nullopt;
    x += m.offset_u + kEpsilon;
    y += m.offset_v + kEpsilon;
    if (m.once && (x >= m.width || y >= m.height || x < 0.0 || y < 0.0)) return std::nullopt;
    // The image's rows run downwards: v counts from the bottom.
    return ImageCoords{wrap(x, double(m.width)), wrap(-y, double(m.height))};
}

ImageSample image_colour_at(const ImageMap& m, double x, double y, bool premultiplied_result) {
    // Interpolation works on premultiplied colours when the image or the caller uses them.
    const bool get_premul = premultiplied_result || m.premultiplied;
    ImageSample out;
    Colour5 c{};
    if (m.interpolate == 0) {
        c = pixel(m, x, y, get_premul, out.index);
    } else {
        x += 0.5;
        y += 0.5;
        const int ix = int(x), iy = int(y);
        double sum[5] = {}, sum_index = 0.0;
        auto add = [&](double px, double py, double w) {
            int idx;
            const Colour5 s = pixel(m, px, py, get_premul, idx);
            for (int i = 0; i < 5; ++i) sum[i] += double(s[size_t(i)]) * w;
            sum_index += idx * w;
        };
        if (m.interpolate == 3) {
            double fx[4], fy[4];
            cubic(fx, x);
            cubic(fy, y);
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) add(double(ix + i - 2), double(iy + j - 2), fx[i] * fy[j]);
        } else {
            const double p = x - int(x), q = y - int(y);
            double f[4];
            if (m.interpolate == 4) {
                // Normalised distance: weights 1/d^2 to the four pixel centres. (POV-Ray divides
                // by zero when the point is exactly on a centre; that pixel alone is taken here.)
                const double d2[4] = {(1 - p) * (1 - p) + (1 - q) * (1 - q), p * p + (1 - q) * (1 - q),
                                      (1 - p) * (1 - p) + q * q, p * p + q * q};
                double w[4], total = 0.0;
                int zero = -1;
                for (int i = 0; i < 4; ++i) {
                    if (d2[i] == 0.0) zero = i;
                    w[i] = 1.0 / d2[i];
                    total += w[i];
                }
                for (int i = 0; i < 4; ++i) f[i] = zero >= 0 ? (i == zero ? 1.0 : 0.0) : w[i] / total;
            } else {
                f[0] = p * q;
                f[1] = (1 - p) * q;
                f[2] = p * (1 - q);
                f[3] = (1 - p) * (1 - q);
            }
            add(double(ix), double(iy), f[0]);
            add(double(ix) - 1, double(iy), f[1]);
            add(double(ix), double(iy) - 1, f[2]);
            add(double(ix) - 1, double(iy) - 1, f[3]);
        }
        for (int i = 0; i < 5; ++i) c[size_t(i)] = float(sum[i]);
        out.index = int(sum_index);
    }
    if (!premultiplied_result && get_premul) {
        const float alpha = 1.0f - c[4];
        if (alpha > float(kEpsilon))
            for (int i = 0; i < 3; ++i) c[size_t(i)] /= alpha;
    }
    out.colour = RGBFT(RGB(c[0], c[1], c[2]), c[3], c[4]);
    return out;
}

RGBFT image_map_colour(const ImageMap& m, const Vec3& p) {
    const auto uv = image_map_coords(m, p);
    if (!uv) return RGBFT(RGB(1.0), 0.0, 1.0);
    return image_colour_at(m, uv->x, uv->y, false).colour;
}

namespace {
float greyscale(const RGB& c) { return 0.297f * float(c.r) + 0.589f * float(c.g) + 0.114f * float(c.b); }
}  // namespace

double image_pattern_value(const ImageMap& m, const Vec3& p) {
    const auto uv = image_map_coords(m, p);
    if (!uv) return 0.0;
    const ImageSample s = image_colour_at(m, uv->x, uv->y, m.premultiplied);
    double v;
    if (s.index == -1 || m.use != ImageUse::None) {
        if (m.use == ImageUse::Alpha) v = m.has_transparency ? s.colour.transmit : s.colour.rgb.r;
        else v = greyscale(s.colour.rgb);
    } else {
        v = s.index / 255.0;
    }
    return v < 0 ? 0.0 : v > 1.0 ? 1.0 : v;
}

Vec3 image_bump_normal(const ImageMap& m, const Vec3& p, const Vec3& normal, double amount) {
    const auto uv = image_map_coords(m, p);
    if (!uv) return normal;
    double x = uv->x, y = uv->y;
    const ImageSample s1 = image_colour_at(m, x, y, m.premultiplied);
    x -= 1;
    y += 1;
    if (x < 0.0) x += m.width;
    else if (x >= m.width) x -= m.width;
    if (y < 0.0) y += m.height;
    else if (y >= m.height) y -= m.height;
    const ImageSample s2 = image_colour_at(m, x, y, m.premultiplied);
    x += 2.0;
    if (x < 0.0) x += m.width;
    else if (x >= m.width) x -= m.width;
    const ImageSample s3 = image_colour_at(m, x, y, m.premultiplied);

    Vec3 p1, p2, p3;
    if (m.use != ImageUse::None || s1.index == -1 || s2.index == -1 || s3.index == -1) {
        p1 = Vec3(0, amount * greyscale(s1.colour.rgb), 0);
        p2 = Vec3(-1, amount * greyscale(s2.colour.rgb), 1);
        p3 = Vec3(1, amount * greyscale(s3.colour.rgb), 1);
    } else {
        p1 = Vec3(0, amount * s1.index, 0);
        p2 = Vec3(-1, amount * s2.index, 1);
        p3 = Vec3(1, amount * s3.index, 1);
    }
    // The normal of the triangle p1 p2 p3, expressed in a frame around the surface normal.
    const Vec3 bump = glm::normalize(glm::cross(p3 - p2, p1 - p2));
    Vec3 yp = normal;
    Vec3 xp = glm::cross(yp, Vec3(0, 1, 0));
    double len = glm::length(xp);
    if (len < kEpsilon) {
        yp = std::fabs(normal.y - 1.0) < kEpsilon ? Vec3(0, 1, 0) : Vec3(0, -1, 0);
        xp = Vec3(1, 0, 0);
        len = 1.0;
    }
    xp *= 1.0 / len;
    Vec3 zp = glm::normalize(glm::cross(xp, yp));
    return xp * bump.x + yp * bump.y - zp * bump.z;
}

}  // namespace pov::tex
