#include "tracer/cli/image_output.hpp"
#include "tracer/cli/png_writer.hpp"

#include "tracer/render/huge_pages.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <unistd.h>

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace pov::cli {

namespace fs = std::filesystem;

double srgb_encode(double x) {
    if (x <= 0.0031308) return 12.92 * x;
    return 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

namespace {
double decode_working(double v, std::optional<double> working_gamma) {
    if (!working_gamma || *working_gamma == 1.0) return v;
    return v <= 0.0 ? 0.0 : std::pow(v, *working_gamma);
}
}  // namespace

double encode_value(double v, std::optional<double> working_gamma) {
    if (!std::isfinite(v)) v = 0.0;  // the renderer must not produce these; never write garbage
    const double e = working_gamma ? srgb_encode(std::max(0.0, decode_working(v, working_gamma))) : v;
    return std::clamp(e, 0.0, 1.0);
}

uint16_t encode_channel(double v, std::optional<double> working_gamma, int max_code) {
    return static_cast<uint16_t>(std::floor(encode_value(v, working_gamma) * max_code + 0.5));
}

float linear_channel(double v, std::optional<double> working_gamma) {
    if (!std::isfinite(v)) v = 0.0;
    return static_cast<float>(decode_working(v, working_gamma));
}

void check_output_writable(const std::string& path) {
    fs::path p(path);
    fs::path dir = p.parent_path();
    if (dir.empty()) dir = ".";
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw std::runtime_error("output folder '" + dir.string() + "' does not exist");
    if (::access(dir.c_str(), W_OK) != 0)
        throw std::runtime_error("output folder '" + dir.string() + "' is not writable");
    if (fs::is_directory(p, ec)) throw std::runtime_error("output '" + path + "' is a folder");
}

namespace {

// Pixels ready for a file: interleaved, `channels` per pixel, row 0 at the top.
struct EncodedPixels {
    int width = 0, height = 0, channels = 3;
    // 2 MiB pages and no zero fill (every element is written): at 1280x960 the 7 MB of codes
    // in 4 KiB pages cost ~1800 page faults.
    std::vector<uint16_t, trace::HugePageAllocator<uint16_t>> ints;  // integer formats (8- or 16-bit codes)
    std::vector<float, trace::HugePageAllocator<float>> floats;      // float formats (linear)
};

using FilePtr = std::unique_ptr<FILE, int (*)(FILE*)>;

void write_all(FILE* f, const void* data, size_t n) {
    if (n && std::fwrite(data, 1, n, f) != n) throw std::runtime_error(std::strerror(errno));
}

// PNG: Sub-filtered rows, deflated in parallel (png_writer.hpp).
void write_png(const std::string& path, const EncodedPixels& px, int bits) {
    FilePtr f(std::fopen(path.c_str(), "wb"), &std::fclose);
    if (!f) throw std::runtime_error(std::strerror(errno));
    const std::vector<unsigned char> bytes = png_file(px.width, px.height, px.channels, bits, px.ints.data());
    write_all(f.get(), bytes.data(), bytes.size());
    if (std::fflush(f.get()) != 0) throw std::runtime_error(std::strerror(errno));
}

// Binary PPM (P6), 8 or 16 bits (big-endian), as the Netpbm format defines it.
void write_ppm(const std::string& path, const EncodedPixels& px, int bits) {
    FilePtr f(std::fopen(path.c_str(), "wb"), &std::fclose);
    if (!f) throw std::runtime_error(std::strerror(errno));
    const std::string header = "P6\n" + std::to_string(px.width) + " " + std::to_string(px.height) + "\n" +
                               (bits == 16 ? "65535" : "255") + "\n";
    write_all(f.get(), header.data(), header.size());
    std::vector<unsigned char> bytes;
    bytes.reserve(px.ints.size() * (bits == 16 ? 2 : 1));
    for (uint16_t v : px.ints) {
        if (bits == 16) bytes.push_back(static_cast<unsigned char>(v >> 8));
        bytes.push_back(static_cast<unsigned char>(v & 0xff));
    }
    write_all(f.get(), bytes.data(), bytes.size());
    if (std::fflush(f.get()) != 0) throw std::runtime_error(std::strerror(errno));
}

// Uncompressed true-colour Targa (type 2), 24 or 32 bits, top-left origin, BGR(A) order.
void write_tga(const std::string& path, const EncodedPixels& px) {
    FilePtr f(std::fopen(path.c_str(), "wb"), &std::fclose);
    if (!f) throw std::runtime_error(std::strerror(errno));
    unsigned char h[18] = {};
    h[2] = 2;
    h[12] = static_cast<unsigned char>(px.width & 0xff);
    h[13] = static_cast<unsigned char>(px.width >> 8);
    h[14] = static_cast<unsigned char>(px.height & 0xff);
    h[15] = static_cast<unsigned char>(px.height >> 8);
    h[16] = static_cast<unsigned char>(px.channels * 8);
    h[17] = static_cast<unsigned char>(0x20 | (px.channels == 4 ? 8 : 0));  // top-left, alpha bits
    write_all(f.get(), h, sizeof h);
    std::vector<unsigned char> bytes(px.ints.size());
    for (size_t i = 0; i < px.ints.size(); i += size_t(px.channels)) {
        bytes[i] = static_cast<unsigned char>(px.ints[i + 2]);
        bytes[i + 1] = static_cast<unsigned char>(px.ints[i + 1]);
        bytes[i + 2] = static_cast<unsigned char>(px.ints[i]);
        if (px.channels == 4) bytes[i + 3] = static_cast<unsigned char>(px.ints[i + 3]);
    }
    write_all(f.get(), bytes.data(), bytes.size());
    if (std::fflush(f.get()) != 0) throw std::runtime_error(std::strerror(errno));
}

// Radiance RGBE (Ward, Graphics Gems II), flat scanlines.
void write_hdr(const std::string& path, const EncodedPixels& px) {
    FilePtr f(std::fopen(path.c_str(), "wb"), &std::fclose);
    if (!f) throw std::runtime_error(std::strerror(errno));
    const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y " + std::to_string(px.height) + " +X " +
                               std::to_string(px.width) + "\n";
    write_all(f.get(), header.data(), header.size());
    std::vector<unsigned char> bytes(size_t(px.width) * size_t(px.height) * 4);
    for (size_t i = 0, n = size_t(px.width) * size_t(px.height); i < n; ++i) {
        const float* c = px.floats.data() + i * size_t(px.channels);
        const float m = std::max({c[0], c[1], c[2]});
        unsigned char* o = bytes.data() + 4 * i;
        if (!(m > 1e-32f)) {
            o[0] = o[1] = o[2] = o[3] = 0;
            continue;
        }
        int e = 0;
        const float scale = std::frexp(m, &e) * 256.0f / m;
        for (int k = 0; k < 3; ++k) o[k] = static_cast<unsigned char>(std::max(0.0f, c[k]) * scale);
        o[3] = static_cast<unsigned char>(e + 128);
    }
    write_all(f.get(), bytes.data(), bytes.size());
    if (std::fflush(f.get()) != 0) throw std::runtime_error(std::strerror(errno));
}

// OpenEXR through OpenImageIO, loaded only when an EXR is written: linking OpenImageIO into
// the executable costs about a second of dynamic loading on every run (260 shared libraries).
void write_exr(const std::string& path, const EncodedPixels& px) {
    // Next to the executable first, then the build folder it was built in.
    std::vector<std::string> candidates;
    char exe[4096];
    const ssize_t len = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (len > 0)
        candidates.push_back((fs::path(std::string(exe, size_t(len))).parent_path() / "libpovtrace_oiio.so").string());
#ifdef POVTRACE_PLUGIN_DIR
    candidates.push_back(std::string(POVTRACE_PLUGIN_DIR) + "/libpovtrace_oiio.so");
#endif
    void* lib = nullptr;
    std::string why;
    for (const std::string& c : candidates) {
        if ((lib = ::dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL))) break;
        why = ::dlerror();
    }
    if (!lib) throw std::runtime_error("EXR output needs the OpenImageIO module libpovtrace_oiio.so: " + why);
    const std::string plugin = "libpovtrace_oiio.so";
    using WriteFn = int (*)(const char*, int, int, int, const float*, char*, int);
    auto fn = reinterpret_cast<WriteFn>(::dlsym(lib, "povtrace_oiio_write_exr"));
    if (!fn) throw std::runtime_error("EXR plugin " + plugin + " lacks povtrace_oiio_write_exr");
    char err[512] = {};
    const int ok = fn(path.c_str(), px.width, px.height, px.channels, px.floats.data(), err, int(sizeof err));
    if (!ok) throw std::runtime_error(err[0] ? err : "OpenImageIO failed to write EXR");
}

// 8-bit codes without a pow() per channel: code(v) = encode_channel(v, gamma, 255) is
// non-decreasing in v, so it is the number of thresholds T_k <= v, where T_k is the smallest
// double whose code exceeds k, found by bisection on encode_channel itself. Codes are thus
// exactly those of encode_channel (at 1280x960 the pow() calls cost ~0.1 s).
class Code8Table {
public:
    explicit Code8Table(std::optional<double> working_gamma) : gamma_(working_gamma) {
        // Above 1 in linear terms every code is 255; below 0 every code is 0.
        double lo_bound = 0.0;
        for (int k = 0; k < 255; ++k) {
            double lo = lo_bound, hi = 1.0;  // code(lo) <= k < code(hi)
            if (code(lo) > k) {
                threshold_[k] = lo;
                continue;
            }
            while (true) {
                const double mid = lo + (hi - lo) / 2.0;
                if (mid <= lo || mid >= hi) break;
                (code(mid) > k ? hi : lo) = mid;
            }
            threshold_[k] = hi;
            lo_bound = lo;
        }
        // start_[i]: the code of i / kSteps (the number of thresholds <= it).
        for (int i = 0; i <= kSteps; ++i) start_[i] = search(double(i) / kSteps);
    }
    uint16_t operator()(double v) const {
        if (v >= 0.0 && v < 1.0) {
            // i / kSteps <= v exactly (scaling by a power of two is exact), and codes do not
            // decrease, so the code is start_[i] plus the few thresholds in between.
            const int i = int(v * kSteps);
            int k = start_[i];
            while (k < 255 && threshold_[k] <= v) ++k;
            return uint16_t(k);
        }
        return search(v);
    }

private:
    static constexpr int kSteps = 1024;
    uint16_t search(double v) const {
        if (!std::isfinite(v)) return code(v);
        // binary search: the number of thresholds <= v
        int lo = 0, hi = 255;
        while (lo < hi) {
            const int mid = (lo + hi) / 2;
            if (threshold_[mid] <= v) lo = mid + 1;
            else hi = mid;
        }
        return uint16_t(lo);
    }
    int code(double v) const { return encode_channel(v, gamma_, 255); }
    std::optional<double> gamma_;
    double threshold_[255] = {};
    uint16_t start_[kSteps + 1] = {};
};

EncodedPixels encode(const trace::Image& image, std::optional<double> working_gamma, const OutputSpec& spec) {
    const bool is_float = spec.type == FileType::EXR || spec.type == FileType::HDR;
    const bool alpha = spec.alpha && (spec.type == FileType::PNG || spec.type == FileType::TGA ||
                                      spec.type == FileType::EXR);
    EncodedPixels px;
    px.width = image.width;
    px.height = image.height;
    px.channels = alpha ? 4 : 3;
    const size_t n = size_t(image.width) * size_t(image.height);
    const int max_code = spec.bits == 16 && spec.type != FileType::TGA ? 65535 : 255;
    if (is_float) px.floats.resize(n * size_t(px.channels));
    else px.ints.resize(n * size_t(px.channels));
    std::optional<Code8Table> code8;
    if (!is_float && max_code == 255) code8.emplace(working_gamma);
    auto int_code = [&](double v) {
        return code8 ? (*code8)(v) : encode_channel(v, working_gamma, max_code);
    };
    // Pixels in parallel ranges: each is independent (~35 ms on one core at 1280x960).
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 16384), [&](const tbb::blocked_range<size_t>& range) {
        for (size_t i = range.begin(); i < range.end(); ++i) {
            // With alpha the renderer's colours are associated (premultiplied). POV-Ray 3.7 stores
            // integer files unassociated, encode(colour / alpha) (measured in its PNG bytes:
            // rgbt <0.5,0,0,0.5> at ambient 1 over the default background -> 188, 0, 0, 128);
            // float files (EXR) stay associated, as that format expects.
            const double a = alpha && i < image.alpha.size() ? std::clamp(image.alpha[i], 0.0, 1.0) : 1.0;
            const size_t base = i * size_t(px.channels);
            for (int c = 0; c < 3; ++c) {
                const double v = image.color[i][c];
                if (is_float) px.floats[base + size_t(c)] = linear_channel(v, working_gamma);
                else if (alpha) {
                    px.ints[base + size_t(c)] = a > 0.0 ? int_code(v / a) : 0;
                } else {
                    px.ints[base + size_t(c)] = int_code(v);
                }
            }
            if (alpha) {
                if (is_float) px.floats[base + 3] = static_cast<float>(a);
                else px.ints[base + 3] = static_cast<uint16_t>(std::floor(a * max_code + 0.5));
            }
        }
    });
    return px;
}

}  // namespace

void write_image(const trace::Image& image, std::optional<double> working_gamma, const OutputSpec& spec) {
    const size_t n = static_cast<size_t>(image.width) * static_cast<size_t>(image.height);
    if (image.color.size() != n) throw std::runtime_error("internal error: image size mismatch");
    const EncodedPixels px = encode(image, working_gamma, spec);

    // Temporary file in the same folder (same file system, so rename is atomic).
    const fs::path final_path(spec.path);
    const fs::path dir = final_path.parent_path().empty() ? fs::path(".") : final_path.parent_path();
    const fs::path tmp = dir / ("." + final_path.filename().string() + ".povtrace-" +
                                std::to_string(::getpid()) + ".tmp");
    try {
        switch (spec.type) {
            case FileType::PNG: write_png(tmp.string(), px, spec.bits == 16 ? 16 : 8); break;
            case FileType::PPM: write_ppm(tmp.string(), px, spec.bits == 16 ? 16 : 8); break;
            case FileType::TGA: write_tga(tmp.string(), px); break;
            case FileType::HDR: write_hdr(tmp.string(), px); break;
            case FileType::EXR: write_exr(tmp.string(), px); break;
        }
        fs::rename(tmp, final_path);
    } catch (const std::exception& e) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw std::runtime_error("cannot write '" + spec.path + "': " + e.what());
    }
}

}  // namespace pov::cli
