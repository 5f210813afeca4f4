// light_group isolation: a group's lights light only its objects, global lights light the
// others (and the group's with global_lights on), an inner group's objects see only the
// inner lights; the flags reach CSG children through the scene builder's push-down
// (docs/media.md, "Light groups").
#include <catch2/catch.hpp>

#include "scene_helpers.hpp"

using namespace pov;
using namespace render_test;

namespace {
Light light(RGB colour, int group) {
    Light l;
    l.location = Vec3(0.0, 0.0, -10.0);
    l.color = colour;
    l.group = group;
    return l;
}
Finish diffuse_only() {
    Finish f;
    f.ambient = RGB(0.0);
    f.diffuse = 1.0;
    return f;
}
// What the one camera ray sees of a white diffuse sphere straight ahead, lit head-on by a
// green global light, a red light of group 0 and a blue light of group 1.
RGB seen(const Object& o) {
    Scene s;
    s.camera = camera_z(Vec3(0.0, 0.0, -5.0));
    s.lights = {light(RGB(0.0, 1.0, 0.0), -1), light(RGB(1.0, 0.0, 0.0), 0), light(RGB(0.0, 0.0, 1.0), 1)};
    s.objects.push_back(o);
    const trace::RenderScene rs(s);
    trace::RenderSettings st;
    st.width = st.height = 1;
    st.progress = false;
    const auto c = trace::render(rs, st).image.color[0];
    return RGB(c.r, c.g, c.b);
}
Object white_sphere() { return sphere(Vec3(0.0), 1.0, texture(RGBFT(RGB(1.0)), diffuse_only())); }
}  // namespace

TEST_CASE("light_group: an object outside every group sees the global lights only") {
    const RGB c = seen(white_sphere());
    CHECK(c.g > 0.5);
    CHECK(c.r == 0.0);
    CHECK(c.b == 0.0);
}

TEST_CASE("light_group: the group's objects see its lights, and the global ones only with global_lights") {
    Object o = white_sphere();
    o.flags.light_group = 0;
    o.flags.global_lights = 0;
    RGB c = seen(o);
    CHECK(c.r > 0.5);
    CHECK(c.g == 0.0);
    CHECK(c.b == 0.0);
    o.flags.global_lights = 1;
    c = seen(o);
    CHECK(c.r > 0.5);
    CHECK(c.g > 0.5);
    CHECK(c.b == 0.0);
}

TEST_CASE("light_group: nested groups - the inner group's lights, the outer group's global_lights") {
    // union (outer group 0, global_lights on) { union (inner group 1, global_lights off) { sphere } }
    Object inner;
    inner.geometry = Csg{CsgOp::Union, {white_sphere()}};
    inner.flags.light_group = 1;
    inner.flags.global_lights = 0;
    Object outer;
    outer.geometry = Csg{CsgOp::Union, {inner}};
    outer.flags.light_group = 0;
    outer.flags.global_lights = 1;
    const RGB c = seen(outer);
    CHECK(c.b > 0.5);   // inner group's light
    CHECK(c.r == 0.0);  // not the outer group's
    CHECK(c.g > 0.5);   // the outermost group lets the global lights in
}

TEST_CASE("light_group: a group without objects lights nothing, and no lights means no light") {
    Object o = white_sphere();
    o.flags.global_lights = 0;  // in a group whose lights are elsewhere (light_group -1)
    const RGB c = seen(o);
    CHECK(c.r == 0.0);
    CHECK(c.g == 0.0);
    CHECK(c.b == 0.0);
}
