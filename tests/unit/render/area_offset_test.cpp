// area_offset: the grid positions of POV-Ray's area-light samples (centre + axis1 *
// (u / (n1 - 1) - 1/2) + axis2 * (v / (n2 - 1) - 1/2)), by hand for a 3 x 3 light.
#include <catch2/catch.hpp>

#include "tracer/render/integrator.hpp"

using namespace pov;
using namespace pov::trace;

TEST_CASE("area_offset: a 3 x 3 square light of side 1.5", "[render][lights]") {
    AreaLight al;
    al.axis1 = Vec3(1.5, 0, 0);
    al.axis2 = Vec3(0, 0, 1.5);
    al.size1 = al.size2 = 3;
    CHECK(area_offset(al, 3, 3, al.axis1, al.axis2, 0, 0, nullptr) == Vec3(-0.75, 0, -0.75));
    CHECK(area_offset(al, 3, 3, al.axis1, al.axis2, 1, 1, nullptr) == Vec3(0, 0, 0));
    CHECK(area_offset(al, 3, 3, al.axis1, al.axis2, 2, 1, nullptr) == Vec3(0.75, 0, 0));
    CHECK(area_offset(al, 3, 3, al.axis1, al.axis2, 0, 2, nullptr) == Vec3(-0.75, 0, 0.75));
}

TEST_CASE("area_offset: a 1 x 2 light only spreads along axis2", "[render][lights]") {
    AreaLight al;
    al.axis1 = Vec3(4, 0, 0);
    al.axis2 = Vec3(0, 2, 0);
    CHECK(area_offset(al, 1, 2, al.axis1, al.axis2, 0, 0, nullptr) == Vec3(0, -1, 0));
    CHECK(area_offset(al, 1, 2, al.axis1, al.axis2, 0, 1, nullptr) == Vec3(0, 1, 0));
}
