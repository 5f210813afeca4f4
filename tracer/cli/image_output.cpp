#include "tracer/cli/image_output.hpp"

#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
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

void write_image(const trace::Image& image, std::optional<double> working_gamma, const OutputSpec& spec) {
    const int channels = spec.alpha ? 4 : 3;
    const int w = image.width, h = image.height;
    const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
    if (image.color.size() != n) throw std::runtime_error("internal error: image size mismatch");

    const char* format = "png";
    switch (spec.type) {
        case FileType::PNG: format = "png"; break;
        case FileType::EXR: format = "openexr"; break;
        case FileType::TGA: format = "targa"; break;
        case FileType::PPM: format = "pnm"; break;
        case FileType::HDR: format = "hdr"; break;
    }
    const bool is_float = spec.type == FileType::EXR || spec.type == FileType::HDR;
    const int out_channels = spec.type == FileType::PPM || spec.type == FileType::HDR ? 3 : channels;

    OIIO::TypeDesc pixel_type = is_float ? OIIO::TypeDesc::FLOAT
                                : spec.bits == 16 ? OIIO::TypeDesc::UINT16
                                                  : OIIO::TypeDesc::UINT8;
    OIIO::ImageSpec ispec(w, h, out_channels, pixel_type);
    if (spec.type == FileType::EXR) ispec.set_format(OIIO::TypeDesc::HALF);
    if (!is_float) ispec.attribute("oiio:ColorSpace", "sRGB");
    // Our integer pixels are already unassociated: stop OpenImageIO from dividing by alpha again.
    if (out_channels == 4 && !is_float) ispec.attribute("oiio:UnassociatedAlpha", 1);

    std::vector<float> fpix;
    std::vector<uint16_t> ipix;
    const int max_code = spec.bits == 16 ? 65535 : 255;
    if (is_float) fpix.resize(n * static_cast<size_t>(out_channels));
    else ipix.resize(n * static_cast<size_t>(out_channels));
    for (size_t i = 0; i < n; ++i) {
        // With alpha the renderer's colours are associated (premultiplied). POV-Ray 3.7 stores
        // integer files unassociated, encode(colour / alpha) (measured in its PNG bytes:
        // rgbt <0.5,0,0,0.5> at ambient 1 over the default background -> 188, 0, 0, 128);
        // float files (EXR) stay associated, as that format expects.
        const double a = out_channels == 4 && i < image.alpha.size() ? std::clamp(image.alpha[i], 0.0, 1.0) : 1.0;
        for (int c = 0; c < 3; ++c) {
            double v = image.color[i][c];
            const size_t k = i * static_cast<size_t>(out_channels) + static_cast<size_t>(c);
            if (is_float) {
                fpix[k] = linear_channel(v, working_gamma);
            } else if (out_channels == 4) {
                const double e = a > 0.0 ? encode_value(v / a, working_gamma) : 0.0;
                ipix[k] = static_cast<uint16_t>(std::floor(e * max_code + 0.5));
            } else {
                ipix[k] = encode_channel(v, working_gamma, max_code);
            }
        }
        if (out_channels == 4) {
            const size_t k = i * 4 + 3;
            if (is_float) fpix[k] = static_cast<float>(a);
            else ipix[k] = static_cast<uint16_t>(std::floor(a * max_code + 0.5));
        }
    }

    // Temporary file in the same folder (same file system, so rename is atomic).
    const fs::path final_path(spec.path);
    const fs::path dir = final_path.parent_path().empty() ? fs::path(".") : final_path.parent_path();
    const fs::path tmp = dir / ("." + final_path.filename().string() + ".povtrace-" +
                                std::to_string(::getpid()) + ".tmp");
    auto fail = [&](const std::string& why) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw std::runtime_error("cannot write '" + spec.path + "': " + why);
    };

    auto out = OIIO::ImageOutput::create(format);
    if (!out) fail("no OpenImageIO writer for " + std::string(format));
    if (!out->open(tmp.string(), ispec)) fail(out->geterror());
    bool ok = false;
    if (is_float) {
        ok = out->write_image(OIIO::TypeDesc::FLOAT, fpix.data());
    } else if (spec.bits == 16) {
        ok = out->write_image(OIIO::TypeDesc::UINT16, ipix.data());
    } else {
        std::vector<uint8_t> bytes(ipix.begin(), ipix.end());
        ok = out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
    }
    if (!ok) {
        const std::string why = out->geterror();
        out->close();
        fail(why);
    }
    if (!out->close()) fail(out->geterror());
    std::error_code ec;
    fs::rename(tmp, final_path, ec);
    if (ec) fail(ec.message());
}

}  // namespace pov::cli
