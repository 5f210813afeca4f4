#pragma once
// Image files for image_map, bump_map and image_pattern (docs/povray-images.md).
//
// Reading goes through OpenImageIO in the module libpovtrace_oiio.so, loaded (dlopen) on the
// first call only: the executable does not link OpenImageIO (about a second of start-up).
// PNG and GIF files are also read directly (tracer/texture/png_palette.cpp, gif_palette.cpp)
// for PNG's sRGB/gAMA chunks and both formats' palette indices, which OpenImageIO does not
// expose.
//
// POV-Ray 3.7's rules for the gamma and alpha of image files are applied by
// resolve_image_decoding() / decode_image().
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pov::tex {

struct ImageData {
    int width = 0, height = 0;
    int channels = 0;          // samples per pixel in the file (1 grey, 2 grey+alpha, 3, 4...)
    std::vector<float> pixels; // width*height*4 RGBA, top row first, values as stored in the
                               // file (integers scaled to [0,1]; no gamma decoding; grey
                               // copied to r,g,b; alpha 1 where the file has none)
    bool is_float = false;     // float/half samples (EXR, HDR, float TIFF)
    bool is_gray = false;
    bool has_alpha = false;
    int bits_per_sample = 8;
    // What the file says about its alpha and encoding, as OpenImageIO reports it.
    bool premultiplied_in_file = false;  // associated alpha (EXR; TIFF with associated alpha)
    bool srgb_in_file = false;           // PNG: an sRGB chunk
    double file_gamma = 0.0;             // PNG: 1 / its gAMA chunk (a decoding gamma), or 0
    std::string format;                  // OpenImageIO's name: png, jpeg, targa, gif, tiff...
    std::string colorspace;              // OpenImageIO's oiio:ColorSpace (information only)

    // Palette images: the indices (width*height, top row first) and the palette as RGBA as
    // stored (alpha from a PNG tRNS chunk or a GIF's transparent index, else 1). Filled for
    // non-interlaced indexed PNG (bit depths 1..8) and GIF (first image); for colour-mapped
    // TGA/BMP OpenImageIO gives colours only: palette_in_file is then true, `indexed` false.
    bool palette_in_file = false;
    bool indexed = false;
    std::vector<uint8_t> indices;
    std::vector<std::array<float, 4>> palette;

    // RGBA of pixel (x, y), (0,0) top left.
    const float* at(int x, int y) const { return &pixels[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
};

// Reads an image file of any format OpenImageIO reads. On failure (missing, unreadable,
// corrupt or truncated file, module missing) returns nullopt and a message in `error`; never
// throws for a bad file.
std::optional<ImageData> load_image(const std::string& path, std::string& error);
// The same, always through OpenImageIO (load_image reads plain PNG files itself, png_decode.hpp).
std::optional<ImageData> load_image_with_module(const std::string& path, std::string& error);

// POV-Ray's image file types (the keyword before the file name, or the extension).
enum class ImageFileType { Gif, Tga, Iff, Ppm, Pgm, Png, Jpeg, Tiff, Bmp, Exr, Hdr, Sys };
// POV-Ray's mapping from extension (case-insensitive: .tga .png .ppm .pgm .gif .iff .jpg
// .jpeg .tif .tiff .bmp .exr .hdr), nullopt for any other.
std::optional<ImageFileType> image_type_from_extension(const std::string& path);

// A transfer curve, as POV-Ray's gamma curves: neutral, sRGB, or power law. decode() maps a
// file value to linear light; encode() the reverse.
struct GammaCurve {
    enum class Kind { Neutral, Srgb, Power } kind = Kind::Neutral;
    double gamma = 1.0;  // Power: decode(x) = x^gamma
    static GammaCurve neutral() { return {}; }
    static GammaCurve srgb() { return {Kind::Srgb, 1.0}; }
    static GammaCurve power(double decoding_gamma) { return {Kind::Power, decoding_gamma}; }
    bool is_neutral() const { return kind == Kind::Neutral || (kind == Kind::Power && gamma == 1.0); }
    float decode(float x) const;
    float encode(float x) const;
};

// The scene side of POV-Ray 3.7's rules.
struct ImageGammaOptions {
    ImageFileType type = ImageFileType::Png;
    // Scene::working_gamma(): assumed_gamma, 1.0 for #version >= 3.7 without it, nullopt
    // for an older scene without assumed_gamma (no gamma handling at all).
    std::optional<double> working_gamma = 1.0;
    // assumed_gamma was given in a scene of #version < 3.7 (POV-Ray's "3.6 mode": files
    // without gamma information are taken as encoded with the working gamma).
    bool legacy_assumed_gamma = false;
    // false for bump_map, image_pattern and height_field: no gamma adjustment unless the
    // scene gives `gamma` for the file.
    bool colour_context = true;
    std::optional<GammaCurve> user_gamma;  // the image's `gamma` keyword (a number or srgb)
    std::optional<bool> user_premultiplied; // the image's `premultiplied` keyword
};

struct ImageDecoding {
    bool apply = false;       // false: the file values are used as they are
    GammaCurve file_curve;    // decodes the file values to linear
    std::optional<GammaCurve> working_curve;  // then re-encodes to the working gamma, if not linear
    bool premultiplied = false;  // the file's colours are premultiplied by alpha
};

// Which curve POV-Ray 3.7 applies to a file of this type (source/backend/parser/parstxtr.cpp
// Parse_Image, source/base/image/<format>.cpp Read): see docs/povray-images.md.
ImageDecoding resolve_image_decoding(const ImageData& image, const ImageGammaOptions& options);

// Applies `d` to the colour channels (and palette) in place; alpha is never gamma-decoded.
// Premultiplied colours are decoded as stored (POV-Ray does the same), and then divided by
// alpha where it is > 0 when `unpremultiply` is true, so that pixels hold straight colours.
void decode_image(ImageData& image, const ImageDecoding& d, bool unpremultiply = true);

}  // namespace pov::tex
