#pragma once
// The C interface between povtrace and its OpenImageIO module (libpovtrace_oiio.so) for
// reading images: povtrace_oiio_read_image() fills a header and the samples, which it asks
// the caller to allocate (so no C++ object crosses the module boundary). See image.hpp.

#ifdef __cplusplus
extern "C" {
#endif

struct PovtraceImageHeader {
    int width;
    int height;
    int channels;          // samples per pixel as stored in the file (as many as are returned)
    int alpha_channel;     // index of the alpha channel, or -1
    int is_float;          // samples are half/float/double in the file
    int bits_per_sample;   // 8, 16, 32...
    int associated_alpha;  // the file's colours are premultiplied by alpha (OIIO's reading)
    int palette_in_file;   // the file holds palette indices (OIIO has expanded them to colours)
    char format[32];       // OIIO's format name: "png", "jpeg", "targa", "openexr"...
    char colorspace[64];   // OIIO's "oiio:ColorSpace" (its guess or its own metadata), possibly empty
};

// Returns storage for `count` floats, or a null pointer (then reading fails).
typedef float* (*PovtraceImageAlloc)(void* context, unsigned long long count);

// Reads subimage 0 of `path`, converting every sample to float (integers to [0,1]), rows top
// first, channels interleaved, colours as stored in the file (never premultiplied or
// un-premultiplied on the way). Returns 1, or 0 with a message in `error`. Never throws.
typedef int (*PovtraceReadImageFn)(const char* path, struct PovtraceImageHeader* header, PovtraceImageAlloc alloc,
                                   void* context, char* error, int error_size);

#ifdef __cplusplus
}
#endif
