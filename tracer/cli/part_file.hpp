#pragma once
// Part files: one rectangle of a render's working-space pixels, written by --tile K/N (and sent
// between MPI ranks in the same layout), and assembled by --merge into the image a full render
// writes, byte for byte (docs/animation.md).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tracer/cli/region.hpp"
#include "tracer/render/renderer.hpp"

namespace pov::cli {

struct PartHeader {
    int width = 0, height = 0;   // the whole image
    PixelRect area;              // the render area the parts share (+SR +ER +SC +EC)
    PixelRect rect;              // this part's pixels
    std::optional<double> working_gamma;
    std::string key;             // what was rendered (scene, size, options, frame): parts must agree
};

// The rectangle's pixels from `image` (full size): per pixel r, g, b, alpha as doubles.
std::vector<unsigned char> pack_pixels(const trace::Image& image, const PixelRect& rect);
// Puts packed pixels back into `image` (full size). Throws std::runtime_error on a size mismatch.
void unpack_pixels(trace::Image& image, const PixelRect& rect, const unsigned char* data, size_t size);
inline size_t packed_size(const PixelRect& rect) { return size_t(rect.area()) * 4 * sizeof(double); }

// Writes a part file atomically (temporary file, then rename).
void write_part(const std::string& path, const PartHeader& header, const trace::Image& image);

struct Part {
    PartHeader header;
    std::vector<unsigned char> pixels;  // pack_pixels layout
};
// Reads and checks one part file; throws std::runtime_error naming the file.
Part read_part(const std::string& path);

// Assembles parts into a full image: every part must have the same image size, area, gamma and
// key, lie inside the area, and no two may overlap; the area must be covered exactly.
// Pixels outside the area are black and opaque, as in a partial render.
trace::Image merge_parts(const std::vector<Part>& parts, const std::vector<std::string>& names);

// The part files of `output` found in its folder ("<output>.tile<K>of<N>.part"), sorted.
std::vector<std::string> find_part_files(const std::string& output);

}  // namespace pov::cli
