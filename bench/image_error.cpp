// image_error: error of a test image against a reference, for the benchmark.
//
//   image_error <test> <reference> [--ppd P] [--flip-out FILE]
//
// Prints one line:  rmse=<R> psnr=<dB> flip=<mean FLIP>
// Images are read with OpenImageIO as display-encoded values in [0,1] (a 16-bit PNG's codes
// / 65535; the first three channels; grey is expanded). RMSE is over all RGB samples on that
// [0,1] scale; PSNR = 20 log10(1 / RMSE) ("inf" when identical).
//
// FLIP is LDR-FLIP as described in Andersson, Nilsson, Akenine-Moeller, Oskarsson, Astroem,
// Fairchild, "FLIP: A Difference Evaluator for Alternating Images", HPG 2020 (implemented
// here from the paper's equations, not from its reference code):
//   colour pipeline: sRGB -> linear RGB -> XYZ -> YyCxCz (opponent space); each channel is
//   filtered with the spatial contrast-sensitivity filter of the paper (sums of Gaussians,
//   parameters a1,b1,a2,b2 per channel, x in degrees of visual angle); back to linear RGB,
//   clamped to [0,1]; CIELAB; Hunt adjustment (a,b scaled by 0.01 L); HyAB distance
//   |dL| + ||(da,db)||; raised to qc = 0.7 and remapped with pc = 0.4, pt = 0.95 against
//   the distance between Hunt-adjusted green and blue.
//   feature pipeline: normalised achromatic channel (L*/100 of the unfiltered images);
//   edges = |first derivative of Gaussian|, points = |second derivative of Gaussian|,
//   sigma = 0.5 * 0.082 degrees; df = (max(|de|, |dp|) / sqrt 2)^qf, qf = 0.5.
//   per pixel error = ec^(1 - df); the score is the mean over the image.
// Viewing conditions default to the paper's: 0.7 m from a 0.7 m wide 3840-pixel monitor
// (67 pixels per degree); --ppd changes it. Both Gaussian filters are separable and are
// applied as two 1-D passes (edges clamp to the border pixel).
// --flip-out writes the per-pixel FLIP map as a grey PNG (for looking at where the error is).
// Exit code 0 on success, 1 when the sizes differ, 2 on bad usage or unreadable files.
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Image {
    int w = 0, h = 0;
    std::vector<double> rgb;  // w*h*3 display-encoded values in [0,1]
};

bool read_rgb(const std::string& path, Image& out) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        std::fprintf(stderr, "image_error: cannot open %s: %s\n", path.c_str(), OIIO::geterror().c_str());
        return false;
    }
    const OIIO::ImageSpec& spec = in->spec();
    const int nc = spec.nchannels;
    std::vector<float> px(static_cast<size_t>(spec.width) * spec.height * nc);
    if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, px.data())) {
        std::fprintf(stderr, "image_error: cannot read %s: %s\n", path.c_str(), in->geterror().c_str());
        return false;
    }
    in->close();
    out.w = spec.width;
    out.h = spec.height;
    const size_t n = static_cast<size_t>(out.w) * out.h;
    out.rgb.resize(n * 3);
    for (size_t p = 0; p < n; ++p)
        for (int c = 0; c < 3; ++c)
            out.rgb[p * 3 + c] = std::clamp<double>(px[p * nc + (nc >= 3 ? c : 0)], 0.0, 1.0);
    return true;
}

using Vec3 = std::array<double, 3>;

double srgb_to_linear(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

// linear sRGB (D65) <-> XYZ, IEC 61966-2-1 matrices
Vec3 linear_to_xyz(const Vec3& c) {
    return {0.4124564 * c[0] + 0.3575761 * c[1] + 0.1804375 * c[2],
            0.2126729 * c[0] + 0.7151522 * c[1] + 0.0721750 * c[2],
            0.0193339 * c[0] + 0.1191920 * c[1] + 0.9503041 * c[2]};
}
Vec3 xyz_to_linear(const Vec3& x) {
    return {3.2404542 * x[0] - 1.5371385 * x[1] - 0.4985314 * x[2],
            -0.9692660 * x[0] + 1.8760108 * x[1] + 0.0415560 * x[2],
            0.0556434 * x[0] - 0.2040259 * x[1] + 1.0572252 * x[2]};
}
const Vec3 kWhite = linear_to_xyz({1.0, 1.0, 1.0});

// opponent space of the paper: Yy = 116 Y/Yn - 16, Cx = 500 (X/Xn - Y/Yn), Cz = 200 (Y/Yn - Z/Zn)
Vec3 xyz_to_ycxcz(const Vec3& x) {
    const double xr = x[0] / kWhite[0], yr = x[1] / kWhite[1], zr = x[2] / kWhite[2];
    return {116.0 * yr - 16.0, 500.0 * (xr - yr), 200.0 * (yr - zr)};
}
Vec3 ycxcz_to_xyz(const Vec3& o) {
    const double yr = (o[0] + 16.0) / 116.0;
    const double xr = o[1] / 500.0 + yr;
    const double zr = yr - o[2] / 200.0;
    return {xr * kWhite[0], yr * kWhite[1], zr * kWhite[2]};
}

double lab_f(double t) {
    constexpr double d = 6.0 / 29.0;
    return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
}
Vec3 xyz_to_lab(const Vec3& x) {
    const double fx = lab_f(x[0] / kWhite[0]), fy = lab_f(x[1] / kWhite[1]), fz = lab_f(x[2] / kWhite[2]);
    return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}
Vec3 hunt(const Vec3& lab) { return {lab[0], 0.01 * lab[0] * lab[1], 0.01 * lab[0] * lab[2]}; }
double hyab(const Vec3& a, const Vec3& b) {
    return std::abs(a[0] - b[0]) + std::hypot(a[1] - b[1], a[2] - b[2]);
}

// One channel plane, filtered separably: out = sum_i weight_i * (kx_i (x) ky_i) * in.
struct Plane {
    int w, h;
    std::vector<double> v;
};

std::vector<double> convolve_rows(const Plane& p, const std::vector<double>& k) {
    const int r = static_cast<int>(k.size() / 2);
    std::vector<double> out(p.v.size());
    for (int y = 0; y < p.h; ++y)
        for (int x = 0; x < p.w; ++x) {
            double s = 0;
            for (int i = -r; i <= r; ++i) s += k[i + r] * p.v[y * p.w + std::clamp(x + i, 0, p.w - 1)];
            out[y * p.w + x] = s;
        }
    return out;
}
std::vector<double> convolve_cols(int w, int h, const std::vector<double>& in, const std::vector<double>& k) {
    const int r = static_cast<int>(k.size() / 2);
    std::vector<double> out(in.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double s = 0;
            for (int i = -r; i <= r; ++i) s += k[i + r] * in[std::clamp(y + i, 0, h - 1) * w + x];
            out[y * w + x] = s;
        }
    return out;
}
std::vector<double> separable(const Plane& p, const std::vector<double>& kx, const std::vector<double>& ky) {
    return convolve_cols(p.w, p.h, convolve_rows(p, kx), ky);
}

// CSF filter of one opponent channel: a1 sqrt(pi/b1) exp(-pi^2 d^2 / b1) + (same for a2, b2),
// d in degrees; the 2-D kernel is normalised to sum 1.
Plane csf_filter(const Plane& p, double a1, double b1, double a2, double b2, double ppd) {
    constexpr double b_max = 0.04;  // the widest Gaussian of the three channels sets the radius
    const int r = static_cast<int>(std::ceil(3.0 * std::sqrt(b_max / (2.0 * kPi * kPi)) * ppd));
    const double dx = 1.0 / ppd;
    auto gauss = [&](double b) {
        std::vector<double> g(2 * r + 1);
        for (int i = -r; i <= r; ++i) g[i + r] = std::exp(-kPi * kPi * (i * dx) * (i * dx) / b);
        return g;
    };
    const auto g1 = gauss(b1), g2 = gauss(b2);
    double s1 = 0, s2 = 0;
    for (double v : g1) s1 += v;
    for (double v : g2) s2 += v;
    const double w1 = a1 * std::sqrt(kPi / b1), w2 = a2 * std::sqrt(kPi / b2);
    const double total = w1 * s1 * s1 + w2 * s2 * s2;  // sum of the separable 2-D kernel
    Plane out{p.w, p.h, std::vector<double>(p.v.size(), 0.0)};
    if (w1 != 0) {
        const auto f = separable(p, g1, g1);
        for (size_t i = 0; i < f.size(); ++i) out.v[i] += w1 * f[i] / total;
    }
    if (w2 != 0) {
        const auto f = separable(p, g2, g2);
        for (size_t i = 0; i < f.size(); ++i) out.v[i] += w2 * f[i] / total;
    }
    return out;
}

// Colour-pipeline result per pixel: Hunt-adjusted Lab of the filtered image.
std::vector<Vec3> filtered_hunt_lab(const Image& im, double ppd) {
    const size_t n = static_cast<size_t>(im.w) * im.h;
    Plane ch[3] = {{im.w, im.h, std::vector<double>(n)}, {im.w, im.h, std::vector<double>(n)},
                   {im.w, im.h, std::vector<double>(n)}};
    for (size_t p = 0; p < n; ++p) {
        const Vec3 lin = {srgb_to_linear(im.rgb[3 * p]), srgb_to_linear(im.rgb[3 * p + 1]),
                          srgb_to_linear(im.rgb[3 * p + 2])};
        const Vec3 o = xyz_to_ycxcz(linear_to_xyz(lin));
        for (int c = 0; c < 3; ++c) ch[c].v[p] = o[c];
    }
    // paper's CSF parameters: achromatic, red-green, blue-yellow
    const Plane fa = csf_filter(ch[0], 1.0, 0.0047, 0.0, 1e-5, ppd);
    const Plane frg = csf_filter(ch[1], 1.0, 0.0053, 0.0, 1e-5, ppd);
    const Plane fby = csf_filter(ch[2], 34.1, 0.04, 13.5, 0.025, ppd);
    std::vector<Vec3> out(n);
    for (size_t p = 0; p < n; ++p) {
        Vec3 lin = xyz_to_linear(ycxcz_to_xyz({fa.v[p], frg.v[p], fby.v[p]}));
        for (double& c : lin) c = std::clamp(c, 0.0, 1.0);
        out[p] = hunt(xyz_to_lab(linear_to_xyz(lin)));
    }
    return out;
}

struct Features {
    std::vector<double> edge, point;
};

// Edge and point magnitudes of the normalised achromatic channel (L*/100).
Features features(const Image& im, double ppd) {
    const size_t n = static_cast<size_t>(im.w) * im.h;
    Plane lum{im.w, im.h, std::vector<double>(n)};
    for (size_t p = 0; p < n; ++p) {
        const Vec3 lin = {srgb_to_linear(im.rgb[3 * p]), srgb_to_linear(im.rgb[3 * p + 1]),
                          srgb_to_linear(im.rgb[3 * p + 2])};
        lum.v[p] = xyz_to_lab(linear_to_xyz(lin))[0] / 100.0;
    }
    const double sd = 0.5 * 0.082 * ppd;
    const int r = static_cast<int>(std::ceil(3.0 * sd));
    std::vector<double> g(2 * r + 1), d1(2 * r + 1), d2(2 * r + 1);
    for (int i = -r; i <= r; ++i) {
        const double e = std::exp(-(i * i) / (2.0 * sd * sd));
        g[i + r] = e;
        d1[i + r] = -i * e;
        d2[i + r] = (i * i / (sd * sd) - 1.0) * e;
    }
    // The 2-D kernels are d(x) g(y): normalise so that positive weights sum to 1 and negative
    // weights to -1. The sign depends on x only, so normalise d over x and g to sum 1 over y.
    double gs = 0;
    for (double v : g) gs += v;
    for (double& v : g) v /= gs;
    for (auto* d : {&d1, &d2}) {
        double pos = 0, neg = 0;
        for (double v : *d) (v > 0 ? pos : neg) += v;
        for (double& v : *d) v = v > 0 ? v / pos : v / -neg;
    }
    const auto ex = separable(lum, d1, g), ey = separable(lum, g, d1);
    const auto px = separable(lum, d2, g), py = separable(lum, g, d2);
    Features f{std::vector<double>(n), std::vector<double>(n)};
    for (size_t p = 0; p < n; ++p) {
        f.edge[p] = std::hypot(ex[p], ey[p]);
        f.point[p] = std::hypot(px[p], py[p]);
    }
    return f;
}

std::vector<double> flip_map(const Image& test, const Image& ref, double ppd) {
    constexpr double qc = 0.7, pc = 0.4, pt = 0.95, qf = 0.5;
    const auto lt = filtered_hunt_lab(test, ppd), lr = filtered_hunt_lab(ref, ppd);
    const auto ft = features(test, ppd), fr = features(ref, ppd);
    const Vec3 green = hunt(xyz_to_lab(linear_to_xyz({0, 1, 0})));
    const Vec3 blue = hunt(xyz_to_lab(linear_to_xyz({0, 0, 1})));
    const double cmax = std::pow(hyab(green, blue), qc);
    std::vector<double> out(lt.size());
    for (size_t p = 0; p < lt.size(); ++p) {
        const double dc = std::pow(hyab(lt[p], lr[p]), qc);
        const double ec = dc < pc * cmax ? pt / (pc * cmax) * dc
                                         : pt + (dc - pc * cmax) / (cmax - pc * cmax) * (1.0 - pt);
        const double df = std::pow(std::max(std::abs(ft.edge[p] - fr.edge[p]),
                                            std::abs(ft.point[p] - fr.point[p])) / std::sqrt(2.0),
                                   qf);
        out[p] = std::pow(ec, 1.0 - df);
    }
    return out;
}

bool write_grey(const std::string& path, int w, int h, const std::vector<double>& v) {
    std::vector<unsigned char> px(v.size());
    for (size_t i = 0; i < v.size(); ++i)
        px[i] = static_cast<unsigned char>(std::lround(std::clamp(v[i], 0.0, 1.0) * 255.0));
    auto out = OIIO::ImageOutput::create(path);
    if (!out) return false;
    OIIO::ImageSpec spec(w, h, 1, OIIO::TypeDesc::UINT8);
    if (!out->open(path, spec)) return false;
    const bool ok = out->write_image(OIIO::TypeDesc::UINT8, px.data());
    out->close();
    return ok;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> files;
    double ppd = 0.7 * 3840.0 / 0.7 * kPi / 180.0;
    std::string flip_out;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--ppd" && i + 1 < argc) ppd = std::atof(argv[++i]);
        else if (a == "--flip-out" && i + 1 < argc) flip_out = argv[++i];
        else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "image_error: unknown option %s\n", a.c_str());
            return 2;
        } else files.push_back(a);
    }
    if (files.size() != 2 || !(ppd > 0)) {
        std::fprintf(stderr, "usage: image_error <test> <reference> [--ppd P] [--flip-out FILE]\n");
        return 2;
    }
    Image test, ref;
    if (!read_rgb(files[0], test) || !read_rgb(files[1], ref)) return 2;
    if (test.w != ref.w || test.h != ref.h) {
        std::fprintf(stderr, "image_error: sizes differ (%dx%d vs %dx%d)\n", test.w, test.h, ref.w, ref.h);
        return 1;
    }
    double se = 0;
    for (size_t i = 0; i < test.rgb.size(); ++i) se += (test.rgb[i] - ref.rgb[i]) * (test.rgb[i] - ref.rgb[i]);
    const double rmse = std::sqrt(se / static_cast<double>(test.rgb.size()));
    const auto flip = flip_map(test, ref, ppd);
    double mean = 0;
    for (double v : flip) mean += v;
    mean /= static_cast<double>(flip.size());
    if (rmse > 0) std::printf("rmse=%.7f psnr=%.3f flip=%.6f\n", rmse, 20.0 * std::log10(1.0 / rmse), mean);
    else std::printf("rmse=0 psnr=inf flip=%.6f\n", mean);
    if (!flip_out.empty() && !write_grey(flip_out, test.w, test.h, flip)) {
        std::fprintf(stderr, "image_error: cannot write %s\n", flip_out.c_str());
        return 2;
    }
    return 0;
}
