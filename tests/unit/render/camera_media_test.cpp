// The media around the camera: POV-Ray lists infinite objects' interiors before finite
// ones (its bounding tree keeps them in the root's first node), so the finite glass the
// camera sits in is the innermost medium whatever the order of the scene file.
#include <catch2/catch.hpp>

#include "tests/unit/render/scene_helpers.hpp"
#include "tracer/geometry/render_scene.hpp"
#include "tracer/render/renderer.hpp"

using namespace pov;
using namespace pov::trace;
using namespace render_test;

namespace {

// Camera at (0.9, 0, 0) inside a clear glass sphere (radius 1, ior 1.5) looking along +z.
// The ray meets the sphere at 64.2 degrees from the normal (cos = sqrt(1 - 0.81) = 0.436),
// beyond the critical angle asin(1/1.5) = 41.8 degrees: total internal reflection. On a
// sphere every chord meets the surface at the same angle, so it reflects for ever and
// runs out of trace levels: black. If the glass were not the innermost medium the crossing
// would read as leaving an overlap (eta 1) and show the white background instead.
double through_glass(bool plane_first) {
    Scene s;
    s.camera = camera_z({0.9, 0, 0});
    s.background = RGBFT(RGB(1.0));
    auto glass = std::make_shared<Interior>();
    glass->ior = 1.5;
    Object ball = sphere({0, 0, 0}, 1.0, texture(RGBFT(RGB(1.0), 1.0, 0.0), ambient_only(0.0)), glass);
    // A wall far behind the camera side: its inside (z < 100) contains the camera.
    Object wall = plane({0, 0, 1}, 100.0, texture(RGBFT(RGB(1.0), 0.0, 1.0), ambient_only(0.0)));
    if (plane_first) s.objects.push_back(wall);
    s.objects.push_back(ball);
    if (!plane_first) s.objects.push_back(wall);
    return one_pixel_green(s);
}

}  // namespace

TEST_CASE("camera inside finite glass and inside a plane: the glass is innermost") {
    CHECK(through_glass(true) == Approx(0.0).margin(1e-12));
    CHECK(through_glass(false) == Approx(0.0).margin(1e-12));
}
