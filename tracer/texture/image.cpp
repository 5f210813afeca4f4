// Image files through the OpenImageIO module, and POV-Ray 3.7's gamma rules; see image.hpp.
#include "tracer/texture/image.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <new>

#include "tracer/texture/image_module_abi.h"
#include "tracer/texture/file_bytes.hpp"
#include "tracer/texture/gif_palette.hpp"
#include "tracer/texture/png_decode.hpp"
#include "tracer/texture/png_palette.hpp"

namespace pov::tex {

namespace {

constexpr const char* kModule = "libpovtrace_oiio.so";

// The module's reader, looked up once (next to the executable first, then the build folder).
struct Reader {
    PovtraceReadImageFn fn = nullptr;
    std::string error;
};

const Reader& reader() {
    static const Reader r = [] {
        Reader out;
        std::vector<std::string> candidates;
        char exe[4096];
        const ssize_t len = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
        if (len > 0)
            candidates.push_back(
                (std::filesystem::path(std::string(exe, size_t(len))).parent_path() / kModule).string());
#ifdef POVTRACE_PLUGIN_DIR
        candidates.push_back(std::string(POVTRACE_PLUGIN_DIR) + "/" + kModule);
#endif
        void* lib = nullptr;
        std::string why = "not found";
        for (const std::string& c : candidates) {
            if ((lib = ::dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL))) break;
            if (const char* e = ::dlerror()) why = e;
        }
        if (!lib) {
            out.error = std::string("reading images needs the OpenImageIO module ") + kModule + ": " + why;
            return out;
        }
        out.fn = reinterpret_cast<PovtraceReadImageFn>(::dlsym(lib, "povtrace_oiio_read_image"));
        if (!out.fn) out.error = std::string(kModule) + " lacks povtrace_oiio_read_image";
        return out;
    }();
    return r;
}

float* allocate(void* ctx, unsigned long long count) {
    try {
        auto* v = static_cast<std::vector<float>*>(ctx);
        v->assign(size_t(count), 0.0f);
        return v->data();
    } catch (const std::bad_alloc&) {
        return nullptr;
    }
}

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

std::optional<ImageData> load_image(const std::string& path, std::string& error) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        error = "cannot open image file '" + path + "'";
        return std::nullopt;
    }
    // Plain PNG files are read here, without loading the OpenImageIO module (png_decode.hpp).
    if (std::vector<uint8_t> bytes; read_file_bytes(path, bytes, error)) {
        if (auto png = decode_png_direct(bytes)) return png;
    }
    error.clear();
    return load_image_with_module(path, error);
}

std::optional<ImageData> load_image_with_module(const std::string& path, std::string& error) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        error = "cannot open image file '" + path + "'";
        return std::nullopt;
    }
    const Reader& r = reader();
    if (!r.fn) {
        error = r.error;
        return std::nullopt;
    }
    PovtraceImageHeader h{};
    std::vector<float> raw;
    char why[1024] = {};
    if (!r.fn(path.c_str(), &h, &allocate, &raw, why, int(sizeof why))) {
        // OpenImageIO's messages may span lines: one line here, for file:line:column errors.
        std::string msg = why[0] ? why : "unknown error";
        while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
        for (size_t k; (k = msg.find('\n')) != std::string::npos;) msg.replace(k, 1, "; ");
        error = "cannot read image file '" + path + "': " + msg;
        return std::nullopt;
    }
    const size_t n = size_t(h.width) * size_t(h.height);
    if (h.width <= 0 || h.height <= 0 || h.channels <= 0 || raw.size() != n * size_t(h.channels)) {
        error = "cannot read image file '" + path + "': inconsistent image size";
        return std::nullopt;
    }

    ImageData img;
    img.width = h.width;
    img.height = h.height;
    img.channels = h.channels;
    img.is_float = h.is_float != 0;
    img.bits_per_sample = h.bits_per_sample;
    img.format = h.format;
    img.colorspace = h.colorspace;
    img.palette_in_file = h.palette_in_file != 0;
    const int ch = h.channels;
    int alpha = h.alpha_channel;
    if (alpha < 0 && (ch == 2 || ch == 4)) alpha = ch - 1;  // grey+alpha, RGBA without a name
    if (alpha >= ch) alpha = -1;
    img.has_alpha = alpha >= 0;
    img.premultiplied_in_file = img.has_alpha && h.associated_alpha != 0;
    const int colours = alpha >= 0 ? std::min(alpha, 3) : std::min(ch, 3);
    img.is_gray = colours == 1;

    img.pixels.assign(n * 4, 1.0f);
    for (size_t i = 0; i < n; ++i) {
        const float* s = &raw[i * size_t(ch)];
        float* d = &img.pixels[i * 4];
        if (colours == 1) {
            d[0] = d[1] = d[2] = s[0];
        } else {
            for (int c = 0; c < 3; ++c) d[c] = c < colours ? s[c] : 0.0f;
        }
        if (alpha >= 0) d[3] = s[alpha];
    }

    // Radiance RGBE: POV-Ray (hdr.cpp SetRGBE) takes each 8-bit mantissa c as c + 0.5, i.e.
    // (c + 0.5) * 2^(e-136), where OpenImageIO gives c * 2^(e-136). The shared exponent e is
    // recovered from the largest channel, whose mantissa a normalised file keeps in 128..255.
    if (img.format == "hdr") {
        for (size_t i = 0; i < n; ++i) {
            float* d = &img.pixels[i * 4];
            const float m = std::max({d[0], d[1], d[2]});
            if (!(m > 0.0f) || !std::isfinite(m)) continue;
            int k;
            std::frexp(m, &k);  // m = f * 2^k, f in [0.5, 1): 2^(e-136) = 2^(k-8)
            const float half_step = std::ldexp(0.5f, k - 8);
            for (int c = 0; c < 3; ++c) d[c] += half_step;
        }
    }

    // A PNG's sRGB and gAMA chunks and palette indices, from the file itself.
    if (img.format == "png") {
        std::string perr;
        if (auto png = read_png_info(path, perr); png && png->width == img.width && png->height == img.height) {
            img.srgb_in_file = png->srgb_chunk;
            img.file_gamma = png->gama > 0.0 ? 1.0 / png->gama : 0.0;
            img.palette_in_file = png->colour_type == 3;
            if (png->indexed) {
                img.indexed = true;
                img.indices = std::move(png->indices);
                img.palette = std::move(png->palette);
            }
        }
    }
    // A GIF's palette indices, from the file itself (first image, when it covers the screen
    // as OpenImageIO gives it).
    if (img.format == "gif") {
        std::string gerr;
        if (auto gif = read_gif_indices(path, gerr); gif && gif->width == img.width && gif->height == img.height) {
            img.indexed = true;
            img.indices = std::move(gif->indices);
            img.palette = std::move(gif->palette);
            // The pixels as POV-Ray sees them: palette colours (OpenImageIO blackens the
            // transparent index), alpha only if the palette has a transparent entry.
            img.has_alpha = false;
            for (const auto& e : img.palette) img.has_alpha = img.has_alpha || e[3] < 1.0f;
            for (size_t i = 0; i < n; ++i)
                for (int c = 0; c < 4; ++c) img.pixels[i * 4 + size_t(c)] = img.palette[img.indices[i]][size_t(c)];
        }
    }
    return img;
}

std::optional<ImageFileType> image_type_from_extension(const std::string& path) {
    const std::string ext = lower(std::filesystem::path(path).extension().string());
    if (ext == ".tga") return ImageFileType::Tga;
    if (ext == ".png") return ImageFileType::Png;
    if (ext == ".ppm") return ImageFileType::Ppm;
    if (ext == ".pgm") return ImageFileType::Pgm;
    if (ext == ".gif") return ImageFileType::Gif;
    if (ext == ".iff") return ImageFileType::Iff;
    if (ext == ".jpg" || ext == ".jpeg") return ImageFileType::Jpeg;
    if (ext == ".tif" || ext == ".tiff") return ImageFileType::Tiff;
    if (ext == ".bmp") return ImageFileType::Bmp;
    if (ext == ".exr") return ImageFileType::Exr;
    if (ext == ".hdr") return ImageFileType::Hdr;
    return std::nullopt;
}

// POV-Ray 3.7 source/base/image/colourspace.cpp (SRGBGammaCurve, PowerLawGammaCurve), in
// single precision as there.
float GammaCurve::decode(float x) const {
    switch (kind) {
        case Kind::Neutral: return x;
        case Kind::Srgb: return x < 0.04045f ? x / 12.92f : std::pow((x + 0.055f) / 1.055f, 2.4f);
        case Kind::Power: return std::pow(std::max(x, 0.0f), float(gamma));
    }
    return x;
}

float GammaCurve::encode(float x) const {
    switch (kind) {
        case Kind::Neutral: return x;
        case Kind::Srgb: return x <= 0.0031308f ? x * 12.92f : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
        case Kind::Power: return std::pow(std::max(x, 0.0f), 1.0f / float(gamma));
    }
    return x;
}

namespace {
bool same_curve(const GammaCurve& a, const GammaCurve& b) {
    if (a.is_neutral() && b.is_neutral()) return true;
    return a.kind == b.kind && (a.kind != GammaCurve::Kind::Power || a.gamma == b.gamma);
}
}  // namespace

ImageDecoding resolve_image_decoding(const ImageData& image, const ImageGammaOptions& o) {
    // Parse_Image: whether to correct, the default (assumed) file curve and the working curve.
    bool correct = false;
    std::optional<GammaCurve> assumed;  // POV-Ray's defaultGamma
    std::optional<GammaCurve> working;  // POV-Ray's workingGamma (nullopt = none)
    const std::optional<GammaCurve> scene_working =
        o.working_gamma ? std::optional<GammaCurve>(GammaCurve::power(*o.working_gamma)) : std::nullopt;
    if (o.user_gamma) {
        correct = true;
        assumed = o.user_gamma;
        if (o.colour_context) working = scene_working;
    } else if (o.working_gamma && o.colour_context) {
        correct = true;
        working = scene_working;
        if (o.legacy_assumed_gamma) assumed = scene_working;
    }

    ImageDecoding d;
    switch (o.type) {
        case ImageFileType::Exr: d.premultiplied = true; break;
        case ImageFileType::Tiff: d.premultiplied = image.premultiplied_in_file; break;
        default: d.premultiplied = false; break;
    }
    if (o.user_premultiplied) d.premultiplied = *o.user_premultiplied;
    if (!image.has_alpha) d.premultiplied = false;
    if (!correct) return d;

    // The file curve per format (source/base/image/<format>.cpp Read).
    std::optional<GammaCurve> file;
    switch (o.type) {
        case ImageFileType::Png:
        case ImageFileType::Sys:  // the system format is PNG on Unix
            if (o.user_gamma) file = o.user_gamma;
            else if (image.srgb_in_file) file = GammaCurve::srgb();
            else if (image.file_gamma > 0.0) file = GammaCurve::power(image.file_gamma);
            else file = assumed ? *assumed : GammaCurve::srgb();
            break;
        case ImageFileType::Jpeg:
        case ImageFileType::Gif:
        case ImageFileType::Tga:
        case ImageFileType::Bmp:
            file = assumed ? *assumed : GammaCurve::srgb();
            break;
        case ImageFileType::Ppm:
        case ImageFileType::Pgm:
        case ImageFileType::Tiff:
            if (assumed) file = *assumed;  // otherwise no gamma handling at all
            break;
        case ImageFileType::Exr:
        case ImageFileType::Hdr:
            file = o.user_gamma ? *o.user_gamma : GammaCurve::neutral();
            break;
        case ImageFileType::Iff:
            break;  // POV-Ray never gamma-corrects IFF files
    }
    if (!file) return d;

    // TranscodingGammaCurve: decode with the file curve, encode with the working one.
    if (!working || working->is_neutral()) {
        d.file_curve = *file;
    } else if (same_curve(*working, *file)) {
        d.file_curve = GammaCurve::neutral();
    } else {
        d.file_curve = *file;
        d.working_curve = working;
    }
    d.apply = !d.file_curve.is_neutral() || d.working_curve.has_value();
    return d;
}

void decode_image(ImageData& image, const ImageDecoding& d, bool unpremultiply) {
    auto curve = [&](float v) {
        float x = d.file_curve.decode(v);
        if (d.working_curve) x = d.working_curve->encode(x);
        return x;
    };
    if (d.apply) {
        // 8- and 16-bit files: one table entry per code, as POV-Ray decodes them.
        const bool table = !image.is_float && image.bits_per_sample <= 16;
        const int levels = table ? (1 << image.bits_per_sample) - 1 : 0;
        std::vector<float> lut;
        if (table) {
            lut.resize(size_t(levels) + 1);
            for (int k = 0; k <= levels; ++k) lut[size_t(k)] = curve(float(k) / float(levels));
        }
        auto map = [&](float v) {
            if (table) {
                const long k = std::lround(double(v) * levels);
                if (k >= 0 && k <= levels) return lut[size_t(k)];
            }
            return curve(v);
        };
        for (size_t i = 0; i < image.pixels.size(); i += 4)
            for (int c = 0; c < 3; ++c) image.pixels[i + size_t(c)] = map(image.pixels[i + size_t(c)]);
        for (auto& e : image.palette)
            for (int c = 0; c < 3; ++c) e[size_t(c)] = curve(e[size_t(c)]);
    }
    if (d.premultiplied && unpremultiply) {
        for (size_t i = 0; i < image.pixels.size(); i += 4) {
            const float a = image.pixels[i + 3];
            if (a > 0.0f && a != 1.0f)
                for (int c = 0; c < 3; ++c) image.pixels[i + size_t(c)] /= a;
        }
    }
}

}  // namespace pov::tex
