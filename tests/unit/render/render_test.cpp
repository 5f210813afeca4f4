// End-to-end renders of hand-built scenes with values derived by hand (docs/povray-3.7.md §3-§5).
#include <catch2/catch.hpp>

#include "tests/unit/render/scene_helpers.hpp"
#include "tracer/geometry/render_scene.hpp"
#include "tracer/render/renderer.hpp"

using namespace pov;
using namespace pov::trace;
using namespace render_test;

namespace {

RenderSettings tiny(int w = 1, int h = 1) {
    RenderSettings s;
    s.width = w;
    s.height = h;
    s.progress = false;
    return s;
}

// One pixel looking at a layer pigment in front of a white background. The plane has the
// atmosphere's ior, so the transmitted ray passes straight on to the background.
RGB behind_layer(RGBFT pigment) {
    Scene s;
    s.camera = camera_z({0, 0, -5});
    s.background = RGBFT(RGB(1.0));
    s.objects.push_back(plane({0, 0, -1}, 0.0, texture(pigment, ambient_only(1.0))));
    RenderScene rs(s);
    return render(rs, tiny()).image.color[0];
}

}  // namespace

TEST_CASE("filter and transmit: the reference values of docs/povray-3.7.md §3") {
    const RGB f = behind_layer(RGBFT(RGB(1, 0, 0), 0.5, 0.0));
    CHECK(f.r == Approx(1.0));
    CHECK(f.g == Approx(0.0).margin(1e-12));
    const RGB t = behind_layer(RGBFT(RGB(1, 0, 0), 0.0, 0.5));
    CHECK(t.r == Approx(1.0));
    CHECK(t.g == Approx(0.5));
    CHECK(t.b == Approx(0.5));
    const RGB ft = behind_layer(RGBFT(RGB(0.5), 0.5, 0.25));
    CHECK(ft.r == Approx(0.625));
}

TEST_CASE("background: colour and alpha, misses are background, not black") {
    Scene s;
    s.background = RGBFT(RGB(0.2, 0.4, 0.6), 0.0, 0.25);
    RenderScene rs(s);
    RenderResult r = render(rs, tiny());
    CHECK(r.image.color[0].g == Approx(0.4));  // without +UA the transmit is ignored...
    CHECK(r.image.alpha[0] == Approx(0.75));   // ...but still reported as alpha
    RenderSettings ua = tiny();
    ua.alpha = true;
    r = render(rs, ua);
    CHECK(r.image.color[0].g == Approx(0.4 * 0.75));  // associated alpha, as POV-Ray
}

namespace {

// Camera at z = 0 between two mirrors at z = -1 and z = +1, looking straight at one.
// Each bounce adds ambient 0.1 (white pigment), scaled by reflection^k: a geometric series
// cut off by max_trace_level (level 1 = the camera ray) or by adc_bailout on the weight.
double mirrors(int max_level, double reflection, double adc) {
    Scene s;
    s.camera = camera_z({0, 0, 0});
    s.settings.max_trace_level = max_level;
    s.settings.adc_bailout = adc;
    Finish m = ambient_only(0.1);
    m.reflection.min = m.reflection.max = RGB(reflection);
    s.objects.push_back(plane({0, 0, 1}, 1.0, texture(RGBFT(RGB(1.0)), m)));
    s.objects.push_back(plane({0, 0, -1}, 1.0, texture(RGBFT(RGB(1.0)), m)));
    RenderScene rs(s);
    return render(rs, tiny()).image.color[0].r;
}

}  // namespace

TEST_CASE("max_trace_level between facing mirrors: geometric series, then black") {
    // levels 1..5 contribute 0.1 * (1 + 0.5 + ... + 0.5^4)
    CHECK(mirrors(5, 0.5, 1e-9) == Approx(0.1 * (1 - std::pow(0.5, 5)) / 0.5));
    CHECK(mirrors(1, 0.5, 1e-9) == Approx(0.1));
    // Perfect mirrors: exactly max_trace_level surfaces are seen.
    CHECK(mirrors(7, 1.0, 1e-9) == Approx(0.7));
    // adc_bailout 0.1: the ray of weight 0.0625 is cut (black), four terms remain.
    CHECK(mirrors(10, 0.5, 0.1) == Approx(0.1 * (1 + 0.5 + 0.25 + 0.125)));
}

TEST_CASE("point light: diffuse N.L and a hard shadow from an opaque blocker") {
    Scene s;
    Camera c;
    c.kind = Camera::Kind::Orthographic;
    c.location = {0, 5, 0};
    c.direction = {0, -1, 0};
    c.up = {0, 0, 4};
    c.right = {4, 0, 0};
    s.camera = c;
    Light l;
    l.location = {0, 10, 0};
    s.lights.push_back(l);
    Finish f;
    f.ambient = RGB(0.0);
    f.diffuse = 1.0;
    s.objects.push_back(plane({0, 1, 0}, 0.0, texture(RGBFT(RGB(0.5)), f)));
    // On the segment from (1.5, 0, 1.5) to the light, 3 units up: (1.05, 3, 1.05).
    s.objects.push_back(sphere({1.05, 3, 1.05}, 0.3, texture(RGBFT(RGB(1.0)), f)));
    RenderScene rs(s);
    RenderResult r = render(rs, tiny(4, 4));
    // Pixel (1, 2): x0 = -0.125, y0 = -0.125 -> floor point (-0.5, 0, -0.5).
    const Vec3 p(-0.5, 0, -0.5);
    const double cosang = glm::normalize(l.location - p).y;
    CHECK(r.image.color[2 * 4 + 1].r == Approx(0.5 * cosang));
    // Pixel (3, 0) -> (1.5, 0, 1.5), straight below the sphere: shadowed.
    CHECK(r.image.color[0 * 4 + 3].r == 0.0);
    CHECK(r.rays.shadow > 0);
    CHECK(r.rays.camera == 16);
}

namespace {

Scene busy_scene() {
    Scene s;
    s.camera = camera_z({0, 1, -4});
    Light l;
    l.location = {-3, 5, -4};
    l.area = true;
    l.area_light.axis1 = {2, 0, 0};
    l.area_light.axis2 = {0, 0, 2};
    l.area_light.size1 = l.area_light.size2 = 4;
    l.area_light.jitter = true;
    l.area_light.adaptive = 1;
    s.lights.push_back(l);
    Finish sf;
    sf.phong = 0.8;
    Finish mirror;
    mirror.reflection.min = mirror.reflection.max = RGB(0.5);
    auto glass = std::make_shared<Interior>();
    glass->ior = 1.5;
    s.objects.push_back(sphere({-1, 1, 1}, 1, texture(RGBFT(RGB(1, 0.2, 0.2)), sf)));
    s.objects.push_back(sphere({1.2, 0.8, 0.5}, 0.8, texture(RGBFT(RGB(1), 0, 0.9), mirror), glass));
    auto chk = std::make_shared<Texture>();
    TextureLayer layer;
    auto pig = std::make_shared<Pigment>();
    pig->pattern.type = PatternType::checker;
    pig->pattern.frequency = 0.0;
    pig->map_kind = Pigment::MapKind::Color;
    pig->map.entries = {{0.0, RGBFT(RGB(1))}, {1.0, RGBFT(RGB(0.1, 0.3, 0.1))}};
    layer.pigment = pig;
    layer.finish = std::make_shared<Finish>();
    chk->layers.push_back(layer);
    s.objects.push_back(plane({0, 1, 0}, 0.0, chk));
    s.background = RGBFT(RGB(0.3, 0.5, 0.7));
    return s;
}

void require_same(const Image& a, const Image& b) {
    REQUIRE(a.color.size() == b.color.size());
    size_t diff = 0;
    for (size_t i = 0; i < a.color.size(); ++i)
        if (a.color[i] != b.color[i] || a.alpha[i] != b.alpha[i]) ++diff;
    CHECK(diff == 0);
}

}  // namespace

TEST_CASE("image is bit-identical for any thread count and tile size, with AA and jitter") {
    const Scene s = busy_scene();
    RenderScene rs(s);
    for (AaMethod method : {AaMethod::Grid, AaMethod::Recursive, AaMethod::ErrorDriven}) {
        RenderSettings a = tiny(48, 36);
        a.antialias = true;
        a.aa_method = method;
        a.aa_threshold = 0.1;
        a.threads = 1;
        a.tile_size = 32;
        RenderSettings b = a;
        b.threads = 2;
        b.tile_size = 5;
        RenderSettings c = a;
        c.threads = 2;
        c.tile_size = 1;
        const RenderResult ra = render(rs, a);
        const RenderResult rb = render(rs, b);
        const RenderResult rc = render(rs, c);
        require_same(ra.image, rb.image);
        require_same(ra.image, rc.image);
        CHECK(ra.rays.camera == rb.rays.camera);
        CHECK(ra.rays.camera > uint64_t(48 * 36));  // some pixels were supersampled
    }
}

TEST_CASE("area light: soft shadow brightness rises monotonically across the penumbra") {
    Scene s;
    Camera c;
    c.kind = Camera::Kind::Orthographic;
    c.location = {0, 0.5, 0};  // below the wall: the camera sees only the floor
    c.direction = {0, -1, 0};
    c.up = {0, 0, 0.2};
    c.right = {6, 0, 0};
    s.camera = c;
    Light l;
    l.location = {0, 4, 0};
    l.area = true;
    l.area_light.axis1 = {2, 0, 0};
    l.area_light.axis2 = {0, 0, 2};
    l.area_light.size1 = l.area_light.size2 = 9;
    l.area_light.adaptive = 3;
    s.lights.push_back(l);
    Finish f;
    f.ambient = RGB(0.0);
    f.diffuse = 1.0;
    s.objects.push_back(plane({0, 1, 0}, 0.0, texture(RGBFT(RGB(1.0)), f)));
    // A wall edge at x = 0 above the floor: full shadow for x << 0, full light for x >> 0.
    s.objects.push_back(box({-10, 1, -10}, {0, 1.1, 10}, texture(RGBFT(RGB(1.0)), f)));
    RenderScene rs(s);
    const int w = 60;
    RenderResult r = render(rs, tiny(w, 1));
    // Diffuse N.L falls off away from x = 0; divide it out to compare the shadow alone.
    double prev = -1.0;
    int rising = 0;
    for (int x = 0; x < w; ++x) {
        const double px = ((x + 0.5) / w - 0.5) * 6.0;
        const Vec3 p(px, 0, 0);
        const double ndotl = glm::normalize(l.location - p).y;
        const double visible = r.image.color[x].r / ndotl;
        CHECK(visible >= prev - 1e-9);
        if (visible > prev + 1e-6) ++rising;
        prev = visible;
    }
    CHECK(r.image.color[0].r == 0.0);
    CHECK(prev == Approx(1.0));
    CHECK(rising > 5);  // a real penumbra, not a hard edge
}

namespace {

// Camera inside a wide glass slab (ior 1.5, fully transmitting, no reflection finish),
// looking up at the top face at `degrees` from the normal, white background.
double slab_view(double degrees) {
    Scene s;
    const double a = glm::radians(degrees);
    Camera c;
    c.location = {0, 0, 0};
    c.direction = {std::sin(a), std::cos(a), 0};
    c.up = {-std::cos(a), std::sin(a), 0};
    c.right = {0, 0, 1.33};
    s.camera = c;
    s.background = RGBFT(RGB(1.0));
    auto glass = std::make_shared<Interior>();
    glass->ior = 1.5;
    Object b = box({-100, -1, -100}, {100, 1, 100}, texture(RGBFT(RGB(1), 0, 1), ambient_only(0.0)));
    b.interior = glass;
    s.objects.push_back(b);
    RenderScene rs(s);
    return render(rs, tiny()).image.color[0].g;
}

}  // namespace

TEST_CASE("total internal reflection: beyond asin(1/1.5) the ray stays in the slab") {
    // 30 degrees: 1 + 1.5^2 (cos^2 - 1) > 0, the ray leaves and sees the background.
    CHECK(slab_view(30.0) == Approx(1.0));
    // 60 degrees: TIR at every face; after max_trace_level bounces the ray returns black.
    CHECK(slab_view(60.0) == 0.0);
    // Just either side of the critical angle (41.81 degrees).
    CHECK(slab_view(41.0) == Approx(1.0));
    CHECK(slab_view(42.5) == 0.0);
}
