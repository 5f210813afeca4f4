#pragma once
// POV-Ray's df3 voxel files (density_file df3 "name"), read once per scene: a header of three
// big-endian 16-bit sizes nx, ny, nz, then nx*ny*nz voxels, x fastest, each 1, 2 or 4 bytes
// big-endian (the width follows from the file's length). POV-Ray 3.7 pattern.cpp,
// Read_Density_File and density_pattern; docs/textures.md, "density_file".
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scene/math.hpp"

namespace pov::tex {

struct DensityFile {
    std::size_t sx = 0, sy = 0, sz = 0;
    int bytes = 1;               // voxel width
    std::vector<double> values;  // voxel / (2^(8 bytes) - 1), x fastest then y then z

    double at(std::size_t x, std::size_t y, std::size_t z) const { return values[(z * sy + y) * sx + x]; }
    // The pattern value at p: 0 outside [0, 1)^3; interpolation 0 nearest voxel, 1
    // trilinear, anything else tricubic (POV-Ray uses the last digit).
    double sample(const Vec3& p, int interpolation) const;
};

// Reads `path`; on failure returns nothing and says why in `err` (short file, a size that
// fits no voxel width, an unreadable file).
std::optional<DensityFile> read_df3(const std::string& path, std::string& err);
// The same on bytes already in memory (tests).
std::optional<DensityFile> parse_df3(const std::vector<unsigned char>& bytes, std::string& err);

}  // namespace pov::tex
