// Image reading through OpenImageIO, in the module povtrace loads only when a scene uses an
// image file (tracer/texture/image.cpp). Interface: tracer/texture/image_module_abi.h.
#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <cstring>
#include <exception>
#include <string>

#include "tracer/texture/image_module_abi.h"

namespace {

void copy_text(char* dst, int size, const std::string& s) {
    if (!dst || size <= 0) return;
    std::strncpy(dst, s.c_str(), static_cast<size_t>(size) - 1);
    dst[size - 1] = '\0';
}

int read_image(const char* path, PovtraceImageHeader* h, PovtraceImageAlloc alloc, void* ctx, char* error,
               int error_size) {
    auto fail = [&](const std::string& why) {
        copy_text(error, error_size, why.empty() ? std::string("cannot read image") : why);
        return 0;
    };
    // Keep the file's colours as stored: OpenImageIO would otherwise premultiply the
    // unassociated alpha of PNG, TGA and TIFF files while reading.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) {
        std::string why = OIIO::geterror();
        return fail(why.empty() ? "cannot open image" : why);
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) return fail("image has no pixels");
    if (spec.depth > 1) return fail("volume images are not supported");
    // At most 2^28 samples (1 GiB of floats): a corrupt header must not make us allocate more.
    const uint64_t count = uint64_t(spec.width) * uint64_t(spec.height) * uint64_t(spec.nchannels);
    if (spec.width > (1 << 20) || spec.height > (1 << 20) || spec.nchannels > 64 || count > (uint64_t(1) << 28))
        return fail("image too large (" + std::to_string(spec.width) + "x" + std::to_string(spec.height) + ", " +
                    std::to_string(spec.nchannels) + " channels)");

    std::memset(h, 0, sizeof *h);
    h->width = spec.width;
    h->height = spec.height;
    h->channels = spec.nchannels;
    h->alpha_channel = spec.alpha_channel;
    h->is_float = spec.format.is_floating_point() ? 1 : 0;
    h->bits_per_sample = spec.get_int_attribute("oiio:BitsPerSample", int(spec.format.size() * 8));
    h->associated_alpha = (spec.alpha_channel >= 0 && !spec.get_int_attribute("oiio:UnassociatedAlpha", 0)) ? 1 : 0;
    const std::string cs = spec.get_string_attribute("oiio:ColorSpace");
    copy_text(h->colorspace, sizeof h->colorspace, cs);
    h->palette_in_file = (spec.get_int_attribute("png:ColorType", -1) == 3 ||
                          std::string(in->format_name()) == "gif" || spec.get_int_attribute("tga:ColorMap", 0))
                             ? 1
                             : 0;
    copy_text(h->format, sizeof h->format, in->format_name());

    float* pixels = alloc(ctx, count);
    if (!pixels) return fail("out of memory for the image");
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels)) {
        std::string why = in->geterror();
        in->close();
        return fail(why.empty() ? "cannot read the image's pixels" : why);
    }
    in->close();
    return 1;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int povtrace_oiio_read_image(const char* path,
                                                                               PovtraceImageHeader* header,
                                                                               PovtraceImageAlloc alloc, void* context,
                                                                               char* error, int error_size) {
    try {
        return read_image(path, header, alloc, context, error, error_size);
    } catch (const std::exception& e) {
        copy_text(error, error_size, std::string("cannot read image: ") + e.what());
    } catch (...) {
        copy_text(error, error_size, "cannot read image");
    }
    return 0;
}
