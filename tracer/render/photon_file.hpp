#pragma once
// Photon map files (global_settings { photons { save_file / load_file } }) in POV-Ray 3.7's
// layout (docs/photons.md, "Photon files"): a 32-bit count, then one 20-byte record per surface
// photon (position as three floats, colour as POV-Ray's photon RGBE, the kd-tree byte, the two
// direction bytes, one byte of padding), then the count of media photons and theirs.
#include <string>
#include <vector>

#include "tracer/render/photons.hpp"

namespace pov::trace {

// Writes the surface photons (and no media photons). False (with `error`) when it cannot.
bool save_photon_file(const std::string& path, const std::vector<Photon>& photons, std::string& error);
// Reads the surface photons of a file saved by POV-Ray 3.7 or by povtrace; media photons in the
// file are counted in `media_count` and not used. False (with `error`) on a missing or short file.
bool load_photon_file(const std::string& path, std::vector<Photon>& photons, size_t& media_count, std::string& error);

// POV-Ray's photon colour encoding (shared exponent, offset 250) and its inverse.
void photon_rgbe(const float colour[3], unsigned char rgbe[4]);
void photon_colour(const unsigned char rgbe[4], float colour[3]);

}  // namespace pov::trace
