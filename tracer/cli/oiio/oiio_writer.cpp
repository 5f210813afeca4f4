// The OpenImageIO side of povtrace's image output, built as a module that the executable
// loads with dlopen only when it writes an EXR (see tracer/cli/image_output.cpp: linking
// OpenImageIO directly costs about a second of dynamic loading on every run).
#include <OpenImageIO/imageio.h>

#include <cstring>
#include <string>

extern "C" __attribute__((visibility("default"))) int povtrace_oiio_write_exr(
    const char* path, int width, int height, int channels, const float* pixels, char* error, int error_size) {
    auto fail = [&](const std::string& why) {
        if (error && error_size > 0) {
            std::strncpy(error, why.c_str(), static_cast<size_t>(error_size) - 1);
            error[error_size - 1] = '\0';
        }
        return 0;
    };
    auto out = OIIO::ImageOutput::create("openexr");
    if (!out) return fail("no OpenImageIO writer for OpenEXR");
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::HALF);
    if (!out->open(path, spec)) return fail(out->geterror());
    if (!out->write_image(OIIO::TypeDesc::FLOAT, pixels)) {
        const std::string why = out->geterror();
        out->close();
        return fail(why);
    }
    if (!out->close()) return fail(out->geterror());
    return 1;
}
