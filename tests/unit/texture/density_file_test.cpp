// df3 files (density_file): the reader's checks and POV-Ray 3.7's three interpolations
// (pattern/pattern.cpp, Read_Density_File and density_pattern), values derived by hand.
#include <catch2/catch.hpp>

#include "tracer/texture/density_file.hpp"

using namespace pov;
using namespace pov::tex;

namespace {
std::vector<unsigned char> df3(int nx, int ny, int nz, const std::vector<unsigned>& v, int bytes) {
    std::vector<unsigned char> b = {(unsigned char)(nx >> 8), (unsigned char)nx, (unsigned char)(ny >> 8),
                                    (unsigned char)ny, (unsigned char)(nz >> 8), (unsigned char)nz};
    for (unsigned x : v)
        for (int k = bytes - 1; k >= 0; --k) b.push_back((unsigned char)(x >> (8 * k)));
    return b;
}
}  // namespace

TEST_CASE("df3: header, voxel width from the size, big-endian values", "[texture][density_file]") {
    std::string err;
    auto d8 = parse_df3(df3(2, 1, 1, {0, 255}, 1), err);
    REQUIRE(d8);
    CHECK(d8->bytes == 1);
    CHECK(d8->at(1, 0, 0) == 1.0);
    auto d16 = parse_df3(df3(2, 1, 1, {0x0102, 65535}, 2), err);
    REQUIRE(d16);
    CHECK(d16->bytes == 2);
    CHECK(d16->at(0, 0, 0) == Approx(258.0 / 65535.0));
    auto d32 = parse_df3(df3(1, 1, 2, {0x80000000u, 0}, 4), err);
    REQUIRE(d32);
    CHECK(d32->bytes == 4);
    CHECK(d32->at(0, 0, 0) == Approx(2147483648.0 / 4294967295.0));
    // a short header, and a size that fits no voxel width
    CHECK_FALSE(parse_df3({0, 2, 0}, err));
    CHECK(err.find("too short") != std::string::npos);
    CHECK_FALSE(parse_df3(df3(2, 2, 2, {1, 2, 3}, 1), err));
    CHECK(err.find("invalid density file size") != std::string::npos);
    CHECK_FALSE(read_df3("no/such/file.df3", err));
}

TEST_CASE("df3 sampling: nearest, trilinear, tricubic, zero outside the unit cube", "[texture][density_file]") {
    std::string err;
    // 4 x 1 x 1 voxels 0, 1/3, 2/3, 1 (8 bits: 0, 85, 170, 255)
    auto d = parse_df3(df3(4, 1, 1, {0, 85, 170, 255}, 1), err);
    REQUIRE(d);
    CHECK(d->sample({0.30, 0.5, 0.5}, 0) == Approx(85.0 / 255.0));   // voxel 1
    CHECK(d->sample({-0.01, 0.5, 0.5}, 0) == 0.0);
    CHECK(d->sample({1.0, 0.5, 0.5}, 1) == 0.0);
    // trilinear: x * 4 = 1.5 -> halfway between voxels 1 and 2 (y, z wrap onto themselves)
    CHECK(d->sample({0.375, 0.2, 0.7}, 1) == Approx(127.5 / 255.0));
    // the last cell blends with the first (POV-Ray wraps x + 1)
    CHECK(d->sample({0.875, 0.5, 0.5}, 1) == Approx(0.5 * (255.0 + 0.0) / 255.0));
    // tricubic (interpolate 2): on a linear ramp the Catmull-Rom cubic between voxels 1 and 2
    // is the straight line (neighbours 0 and 3 lie on it too)
    CHECK(d->sample({0.375, 0.5, 0.5}, 2) == Approx(127.5 / 255.0).epsilon(1e-6));
    CHECK(d->sample({0.25, 0.5, 0.5}, 2) == Approx(85.0 / 255.0).epsilon(1e-6));
}
