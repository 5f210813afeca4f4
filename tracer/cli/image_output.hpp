#pragma once
// Turning the renderer's working-space pixels into a file: gamma encoding as POV-Ray 3.7
// does it (docs/povray-3.7.md §6), then OpenImageIO, written to a temporary file and renamed.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tracer/cli/options.hpp"
#include "tracer/render/renderer.hpp"

namespace pov::cli {

// sRGB transfer curve (IEC 61966-2-1), linear -> encoded.
double srgb_encode(double linear);

// The encoded value in [0,1] of one working-space value: decode with the working gamma
// (none: taken as is), encode with sRGB, clip.
double encode_value(double working_value, std::optional<double> working_gamma);

// Encodes one working-space value for an integer file: decode with the working gamma
// (none: value taken as is), encode with sRGB, clip to [0,1], round to `max_code`.
uint16_t encode_channel(double working_value, std::optional<double> working_gamma, int max_code);

// Linear value for float files (EXR, HDR): the working value decoded by the working gamma.
float linear_channel(double working_value, std::optional<double> working_gamma);

struct OutputSpec {
    std::string path;
    FileType type = FileType::PNG;
    int bits = 8;   // 8 or 16, PNG only
    bool alpha = false;
};

// Writes the image atomically: a temporary file beside `spec.path`, then rename.
// Throws std::runtime_error with a clear message; never leaves a partial file behind.
void write_image(const trace::Image& image, std::optional<double> working_gamma, const OutputSpec& spec);

// Fails early (before a long render) if the output folder does not exist or is not writable.
void check_output_writable(const std::string& path);

}  // namespace pov::cli
