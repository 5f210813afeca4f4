// compare_images: compares a render with a reference image, for the image tests.
//
//   compare_images <ours> <reference> [--min-psnr DB] [--max-fraction F]
//                  [--tolerance N] [--out-dir DIR] [--list N]
//
// Both images are read as RGB on the 8-bit scale (0..255; alpha and further channels are
// ignored). It prints
//   PSNR over all RGB samples: 10 log10(255^2 / MSE) ("inf" when identical), and
//   the fraction of pixels where any channel differs by more than N/255 (default 2),
// and exits 0 when PSNR >= min-psnr (default 40) and fraction <= max-fraction (default
// 0.005), 1 when the images differ more than that (or differ in size), 2 on bad usage or
// an unreadable file. When the comparison fails and --out-dir is given, it writes
// ours.png, reference.png and difference.png (|ours - reference| amplified 8 times) there
// so that a failure can be looked at. --list N prints the first N off pixels (x y and
// both colours) for debugging.
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace {

struct Image {
    int width = 0, height = 0;
    std::vector<double> rgb;  // width*height*3 values on the 8-bit scale
};

// Reads any OIIO-readable file; grey images are expanded to RGB.
bool read_rgb(const std::string& path, Image& out, std::string& error) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        error = "cannot open " + path + ": " + OIIO::geterror();
        return false;
    }
    const OIIO::ImageSpec& spec = in->spec();
    const int channels = spec.nchannels;
    std::vector<float> pixels(static_cast<size_t>(spec.width) * spec.height * channels);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, pixels.data())) {
        error = "cannot read " + path + ": " + in->geterror();
        return false;
    }
    in->close();
    out.width = spec.width;
    out.height = spec.height;
    out.rgb.resize(static_cast<size_t>(out.width) * out.height * 3);
    for (size_t p = 0; p < static_cast<size_t>(out.width) * out.height; ++p) {
        for (int c = 0; c < 3; ++c) {
            const int src = channels >= 3 ? c : 0;
            // Files hold 8-bit codes (or floats): rounding the float back to the code
            // makes 8-bit inputs exact.
            double v = pixels[p * channels + src] * 255.0;
            out.rgb[p * 3 + c] = std::round(std::clamp(v, 0.0, 255.0));
        }
    }
    return true;
}

bool write_png(const std::string& path, int w, int h, const std::vector<unsigned char>& rgb) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) return false;
    OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::UINT8);
    if (!out->open(path, spec)) return false;
    bool ok = out->write_image(OIIO::TypeDesc::UINT8, rgb.data());
    return out->close() && ok;
}

std::vector<unsigned char> to_bytes(const std::vector<double>& v) {
    std::vector<unsigned char> b(v.size());
    for (size_t i = 0; i < v.size(); ++i)
        b[i] = static_cast<unsigned char>(std::clamp(v[i], 0.0, 255.0));
    return b;
}

void write_failure_images(const std::string& dir, const Image& ours, const Image& ref) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    bool ok = write_png(dir + "/ours.png", ours.width, ours.height, to_bytes(ours.rgb));
    ok = write_png(dir + "/reference.png", ref.width, ref.height, to_bytes(ref.rgb)) && ok;
    if (ours.width == ref.width && ours.height == ref.height) {
        std::vector<double> diff(ours.rgb.size());
        for (size_t i = 0; i < diff.size(); ++i) diff[i] = 8.0 * std::abs(ours.rgb[i] - ref.rgb[i]);
        ok = write_png(dir + "/difference.png", ours.width, ours.height, to_bytes(diff)) && ok;
    }
    std::printf("%s images in %s\n", ok ? "wrote" : "FAILED to write some", dir.c_str());
}

int usage() {
    std::fprintf(stderr,
                 "usage: compare_images <ours> <reference> [--min-psnr DB] [--max-fraction F]\n"
                 "                      [--tolerance N] [--out-dir DIR] [--list N]\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> files;
    double min_psnr = 40.0, max_fraction = 0.005, tolerance = 2.0, list = 0.0;
    std::string out_dir;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&](double& target) {
            if (i + 1 >= argc) return false;
            char* end = nullptr;
            target = std::strtod(argv[++i], &end);
            return end && *end == '\0';
        };
        if (a == "--min-psnr") {
            if (!value(min_psnr)) return usage();
        } else if (a == "--max-fraction") {
            if (!value(max_fraction)) return usage();
        } else if (a == "--tolerance") {
            if (!value(tolerance)) return usage();
        } else if (a == "--list") {
            if (!value(list)) return usage();
        } else if (a == "--out-dir") {
            if (i + 1 >= argc) return usage();
            out_dir = argv[++i];
        } else if (!a.empty() && a[0] == '-' && a.size() > 1) {
            return usage();
        } else {
            files.push_back(a);
        }
    }
    if (files.size() != 2) return usage();

    Image ours, ref;
    std::string error;
    if (!read_rgb(files[0], ours, error) || !read_rgb(files[1], ref, error)) {
        std::fprintf(stderr, "compare_images: %s\n", error.c_str());
        return 2;
    }
    if (ours.width != ref.width || ours.height != ref.height) {
        std::printf("size mismatch: ours %dx%d, reference %dx%d\nFAIL\n", ours.width, ours.height,
                    ref.width, ref.height);
        if (!out_dir.empty()) write_failure_images(out_dir, ours, ref);
        return 1;
    }

    const size_t pixels = static_cast<size_t>(ours.width) * ours.height;
    double sum_sq = 0.0, max_diff = 0.0;
    size_t off = 0;
    for (size_t p = 0; p < pixels; ++p) {
        bool pixel_off = false;
        for (int c = 0; c < 3; ++c) {
            const double d = std::abs(ours.rgb[p * 3 + c] - ref.rgb[p * 3 + c]);
            sum_sq += d * d;
            max_diff = std::max(max_diff, d);
            if (d > tolerance) pixel_off = true;
        }
        if (pixel_off) {
            if (off < static_cast<size_t>(list)) {
                const double* o = &ours.rgb[p * 3];
                const double* r = &ref.rgb[p * 3];
                std::printf("off pixel x %zu y %zu: ours %g %g %g, reference %g %g %g\n",
                            p % ours.width, p / ours.width, o[0], o[1], o[2], r[0], r[1], r[2]);
            }
            ++off;
        }
    }
    const double mse = pixels ? sum_sq / (3.0 * pixels) : 0.0;
    const double psnr = mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse)
                                  : std::numeric_limits<double>::infinity();
    const double fraction = pixels ? static_cast<double>(off) / pixels : 0.0;
    const bool pass = psnr >= min_psnr && fraction <= max_fraction;

    std::printf("PSNR %.2f dB (min %.2f), pixels off by > %g/255: %zu of %zu = %.4f%% (max %.4f%%), "
                "largest channel difference %g/255\n%s\n",
                psnr, min_psnr, tolerance, off, pixels, 100.0 * fraction, 100.0 * max_fraction,
                max_diff, pass ? "PASS" : "FAIL");
    if (!pass && !out_dir.empty()) write_failure_images(out_dir, ours, ref);
    return pass ? 0 : 1;
}
