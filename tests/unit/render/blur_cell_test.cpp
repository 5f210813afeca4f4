// Focal blur's sub-pixel cells (blur_cell_offset): POV-Ray's 16 x 16 grid, cell (i, j) centred
// at ((2i + 1) / 32 - 1/2, (2j + 1) / 32 - 1/2) and moved by (jitter - 1/2) / 16 with a
// Jitter2d value in [-1/2, 1/2], i.e. by between one cell and nothing towards negative x, y.
#include <catch2/catch.hpp>

#include "tracer/render/integrator.hpp"

using namespace pov::trace;

TEST_CASE("focal blur cells: each offset lies within one cell below its cell centre") {
    REQUIRE(kBlurSubGrid == 16);
    for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i) {
            const pov::Vec2 o = blur_cell_offset(i, j);
            const double cx = (2.0 * i + 1.0) / 32.0 - 0.5, cy = (2.0 * j + 1.0) / 32.0 - 0.5;
            CHECK(o.x <= cx + 1e-12);
            CHECK(o.x >= cx - 1.0 / 16.0 - 1e-12);
            CHECK(o.y <= cy + 1e-12);
            CHECK(o.y >= cy - 1.0 / 16.0 - 1e-12);
        }
    // A pure function of the cell: the same cell gives the same offset.
    CHECK(blur_cell_offset(3, 11) == blur_cell_offset(3, 11));
    // Corner cells: (0, 0) is centred at -15/32, (15, 15) at +15/32.
    CHECK(blur_cell_offset(0, 0).x < -15.0 / 32.0 + 1e-12);
    CHECK(blur_cell_offset(15, 15).x > 15.0 / 32.0 - 1.0 / 16.0 - 1e-12);
}
