#pragma once
// POV-Ray 3.7's image lookups for image_map, image_pattern and bump_map (source/backend/
// support/imageutil.cpp: map_pos, the planar/spherical/cylindrical/torus mappings,
// image_colour_at with no interpolation, bilinear (2), bicubic (3) and normalised distance
// (4), image_pattern, bump_map), on an image read by load_image() (image.hpp). Pure functions
// of an immutable ImageMap: thread-safe.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scene/color.hpp"
#include "scene/math.hpp"
#include "tracer/texture/image.hpp"

namespace pov::tex {

enum class ImageUse { None = 0, Colour = 1, Index = 2, Alpha = 3 };  // POV-Ray's USE_* values

struct ImageMap {
    int width = 0, height = 0;   // pixels
    double fwidth = 0, fheight = 0;  // size used by the mappings (pixels times `repeat`, single precision)
    // Pixel colours as RGBFT (transmit = 1 - alpha, filter 0), top row first, in the image's
    // own alpha form (premultiplied when `premultiplied`).
    std::vector<float> rgbft;     // width*height*5 (not indexed)
    bool premultiplied = false;
    bool has_transparency = false;  // the image has an alpha channel or a palette with alpha
    // Colour-mapped images: indices and the colour map (RGBFT per entry).
    bool indexed = false;
    std::vector<uint8_t> indices;
    std::vector<std::array<float, 5>> colour_map;

    // Parameters (defaults as POV-Ray's Create_Image and Parse_Image_Map).
    int map_type = 0;               // 0 planar, 1 spherical, 2 cylindrical, 5 torus
    Vec3 gradient{1.0, -1.0, 0.0};  // planar: the axes of u (> 0) and v (< 0); torus: x = major radius
    int interpolate = 0;            // 0 none, 2 bilinear, 3 bicubic, 4 normalised distance
    bool once = false;
    double offset_u = 0.0, offset_v = 0.0;  // in pixels (POV-Ray's offset <u,v> times -size)
    ImageUse use = ImageUse::Colour;  // image_map, bump_map: Colour; use_index: None
    double all_filter = 0.0, all_transmit = 0.0;
};

// Prepares `image` (already gamma-decoded by decode_image(..., unpremultiply = false)):
// `premultiplied` is ImageDecoding::premultiplied.
ImageMap make_image_map(const ImageData& image, bool premultiplied);

// load_image + resolve_image_decoding + decode_image + make_image_map in one call: the image
// file as POV-Ray 3.7 would hold it for an image_map (options.colour_context = true) or a
// bump_map / image_pattern (false). nullopt and a one-line message if the file cannot be read.
std::optional<ImageMap> load_image_map(const std::string& path, const ImageGammaOptions& options, std::string& error);

// `filter N v`, `transmit N v` (colour-mapped images only: false if not indexed or N out of
// range, which POV-Ray reports as errors) and `filter all v`, `transmit all v`.
bool set_index_filter(ImageMap& m, int index, double v);
bool set_index_transmit(ImageMap& m, int index, double v);
void set_all_filter(ImageMap& m, double v);
void set_all_transmit(ImageMap& m, double v);
// True if every colour the image_map pigment can return has filter = transmit = 0.
bool image_map_opaque(const ImageMap& m);
// `repeat <u,v>` (both > 0) and `offset <u,v>`.
void set_repeat(ImageMap& m, double u, double v);
void set_offset(ImageMap& m, double u, double v);

// map_pos: the image coordinates (pixels, y down from the top) of a pattern-space point, or
// nullopt where `once` leaves the point off the image (or the mapping has no value there).
struct ImageCoords {
    double x, y;
};
std::optional<ImageCoords> image_map_coords(const ImageMap& m, const Vec3& p);

// image_colour_at: the interpolated colour at image coordinates, and the interpolated palette
// index (-1 for images without a palette). `premultiplied_result` asks for premultiplied
// colours; otherwise they are straight.
struct ImageSample {
    RGBFT colour;
    int index = -1;
};
ImageSample image_colour_at(const ImageMap& m, double x, double y, bool premultiplied_result);

// The image_map pigment at a pattern-space point: off the image, clear (1,1,1, filter 0,
// transmit 1).
RGBFT image_map_colour(const ImageMap& m, const Vec3& p);

// The image_pattern value in [0,1]: off the image 0; use_alpha gives the transmit of an image
// with transparency (its red otherwise); otherwise the grey value (0.297, 0.589, 0.114).
double image_pattern_value(const ImageMap& m, const Vec3& p);

// bump_map: the perturbed normal (not normalised, as POV-Ray leaves it) for bump_size
// `amount`; off the image the normal is returned unchanged.
Vec3 image_bump_normal(const ImageMap& m, const Vec3& p, const Vec3& normal, double amount);

}  // namespace pov::tex
