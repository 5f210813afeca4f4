// Fog, sky_sphere and rainbow against values worked out by hand from the formulas in
// docs/atmosphere.md.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "tracer/render/atmosphere.hpp"
#include "tracer/render/constants.hpp"
#include "tracer/texture/noise.hpp"

using namespace pov;
using namespace pov::trace;

namespace {
Fog fog_of(int type, double distance) {
    Fog f;
    f.type = type;
    f.distance = distance;
    return f;
}
std::shared_ptr<const Pigment> solid(const RGBFT& c) {
    auto p = std::make_shared<Pigment>();
    p->color = c;
    return p;
}
}  // namespace

TEST_CASE("constant fog: transmittance exp(-d / distance)") {
    const Fog f = fog_of(1, 10.0);
    CHECK(constant_fog_transmittance(f, Vec3(0.0), Vec3(0, 0, 1), 5.0, 2) == Approx(std::exp(-0.5)));
    CHECK(constant_fog_transmittance(f, Vec3(3.0), Vec3(1, 0, 0), 0.0, 2) == Approx(1.0));
    CHECK(constant_fog_transmittance(f, Vec3(0.0), Vec3(0, 0, 1), kBoundHuge, 2) == 0.0);
}

TEST_CASE("ground fog: mean density 1 below the offset, 1/(1+y^2) above, through atan") {
    Fog f = fog_of(2, 4.0);
    f.offset = 1.0;
    f.alt = 2.0;  // y' = (height - 1) / 2
    // Horizontal segment at height 5: y' = 2, density 1/5.
    CHECK(ground_fog_transmittance(f, Vec3(0, 5, 0), Vec3(1, 0, 0), 8.0, 2) == Approx(std::exp(-8.0 * 0.2 / 4.0)));
    // Entirely below the offset: density 1.
    CHECK(ground_fog_transmittance(f, Vec3(0, -3, 0), Vec3(0, 0, 1), 8.0, 2) == Approx(std::exp(-2.0)));
    // Straight up from height 1 (y' = 0) to 3 (y' = 1): mean density (atan 1 - 0) / 1 = pi/4.
    CHECK(ground_fog_transmittance(f, Vec3(0, 1, 0), Vec3(0, 1, 0), 2.0, 2) ==
          Approx(std::exp(-2.0 * (std::numbers::pi / 4.0) / 4.0)));
    // From y' = -1 up to y' = 1 (heights -1 to 3): (atan(1) - (-1)) / 2.
    CHECK(ground_fog_transmittance(f, Vec3(0, -1, 0), Vec3(0, 1, 0), 4.0, 2) ==
          Approx(std::exp(-4.0 * ((std::atan(1.0) + 1.0) / 2.0) / 4.0)));
    // Downwards from y' = 3 to y' = 1 (heights 7 to 3): (atan 3 - atan 1) / 2.
    CHECK(ground_fog_transmittance(f, Vec3(0, 7, 0), Vec3(0, -1, 0), 4.0, 2) ==
          Approx(std::exp(-4.0 * ((std::atan(3.0) - std::atan(1.0)) / 2.0) / 4.0)));
    // A tilted up vector measures height along it.
    f.up = glm::normalize(Vec3(1, 1, 0));
    const double y = (glm::dot(Vec3(2, 2, 0), f.up) - 1.0) / 2.0;
    CHECK(ground_fog_transmittance(f, Vec3(2, 2, 0), Vec3(0, 0, 1), 3.0, 2) ==
          Approx(std::exp(-3.0 / (1.0 + y * y) / 4.0)));
}

TEST_CASE("fog turbulence thins the fog by exp(-d/distance) * min(1, turb * turb_depth)") {
    Fog f = fog_of(1, 10.0);
    f.turbulent = true;
    f.turbulence = Vec3(0.5, 0.7, 0.3);
    f.turb_depth = 0.8;
    f.octaves = 3;
    f.omega = 0.6;
    f.lambda = 2.5;
    const Vec3 o(1.0, 2.0, 3.0), d = glm::normalize(Vec3(1, 0.2, 1));
    const double w = 6.0;
    pov::tex::Turbulence t;
    t.octaves = 3;
    t.omega = 0.6;
    t.lambda = 2.5;
    const double turb = pov::tex::turbulence((o + 3.0 * d) * f.turbulence, t, 2);
    const double thinned = w * (1.0 - std::exp(-w / 10.0) * std::min(1.0, turb * 0.8));
    CHECK(constant_fog_transmittance(f, o, d, w, 2) == Approx(std::exp(-thinned / 10.0)));
    CHECK(constant_fog_transmittance(f, o, d, w, 2) != Approx(std::exp(-w / 10.0)));
}

TEST_CASE("fog colour: filter tints, transmit sets the least let through, several fogs combine") {
    Scene s;
    Fog a = fog_of(1, 10.0);
    a.color = RGBFT(RGB(0.5, 0.6, 0.7), 0.4, 0.0);
    s.atmosphere.fogs.push_back(a);
    const AtmosphereEval one(s);
    Ray r;
    r.origin = Vec3(0.0);
    r.dir = Vec3(0, 0, 1);
    RGB c(1.0, 0.2, 0.0);
    double tr = 1.0;
    one.fog(r, 5.0, c, tr);
    const double T = std::exp(-0.5);
    const RGB in(1.0, 0.2, 0.0), fc(0.5, 0.6, 0.7);
    const RGB expect = (1.0 - T) * fc + T * (RGB(0.6) + 0.4 * fc) * in;
    CHECK(c.r == Approx(expect.r));
    CHECK(c.g == Approx(expect.g));
    CHECK(c.b == Approx(expect.b));
    const RGB att = T * (RGB(0.6) + 0.4 * fc);
    CHECK(tr == Approx(0.297 * att.r + 0.589 * att.g + 0.114 * att.b));

    // A second fog with transmit 0.8 over an infinite distance lets 0.8 through.
    Fog b = fog_of(1, 3.0);
    b.color = RGBFT(RGB(0.1, 0.2, 0.3), 0.0, 0.8);
    s.atmosphere.fogs.push_back(b);
    const AtmosphereEval two(s);
    c = in;
    tr = 1.0;
    two.fog(r, kBoundHuge, c, tr);
    const RGB att2 = RGB(1.0) * 0.8;  // fog a: T = 0 (infinitely far), fog b: T = 0.8
    const RGB expect2 = fc + 0.2 * RGB(0.1, 0.2, 0.3) + att2 * 0.0 * in;
    CHECK(c.r == Approx(expect2.r));
    CHECK(c.g == Approx(expect2.g));
    CHECK(c.b == Approx(expect2.b));
    // A shadow ray is only attenuated: T * ((1 - f) + f c) of the light, no fog colour added.
    c = in;
    tr = 1.0;
    one.fog(r, 5.0, c, tr, true);
    CHECK(c.r == Approx(att.r * in.r));
    CHECK(c.g == Approx(att.g * in.g));
    CHECK(c.b == Approx(0.0));
    // A fog of distance 0 does nothing.
    Scene z;
    z.atmosphere.fogs.push_back(fog_of(1, 0.0));
    CHECK_FALSE(AtmosphereEval(z).has_fog());
}

TEST_CASE("sky_sphere: last pigment on top, emission, background as the last layer") {
    Scene s;
    auto sky = std::make_shared<SkySphere>();
    sky->pigments.push_back(solid(RGBFT(RGB(0, 0, 1), 0.0, 0.25)));  // bottom: lets a quarter through
    sky->pigments.push_back(solid(RGBFT(RGB(1, 0, 0), 0.0, 0.5)));   // top: half transparent
    sky->emission = RGB(2.0, 1.0, 1.0);
    s.atmosphere.sky_sphere = sky;
    s.background = RGBFT(RGB(0, 1, 0), 0.0, 0.0);
    const AtmosphereEval a(s);
    REQUIRE(a.has_sky_sphere());
    RGB c;
    double t = 0.0;
    a.sky(Vec3(0, 0, 1), false, c, t);
    // top: 0.5 * red * emission; under it 0.5 of the light: 0.75 * blue * 0.5; then 0.125 green
    CHECK(c.r == Approx(0.5 * 1.0 * 2.0));
    CHECK(c.g == Approx(0.5 * 0.25 * 1.0));
    CHECK(c.b == Approx(0.75 * 0.5));
    CHECK(t == Approx(0.0));
    // With an alpha channel a transparent background passes its transmit on.
    s.background = RGBFT(RGB(0, 1, 0), 0.0, 1.0);
    const AtmosphereEval b(s);
    b.sky(Vec3(0, 0, 1), true, c, t);
    CHECK(c.g == Approx(0.0));
    CHECK(t == Approx(0.125));
}

TEST_CASE("sky_sphere: pigments are evaluated at the direction through the inverse transform") {
    Scene s;
    auto sky = std::make_shared<SkySphere>();
    auto p = std::make_shared<Pigment>();
    p->pattern.type = PatternType::gradient;
    p->pattern.gradient = Vec3(0, 1, 0);
    p->map_kind = Pigment::MapKind::Color;
    p->map.entries = {{0.0, RGBFT(RGB(0.0))}, {1.0, RGBFT(RGB(1.0))}};
    sky->pigments.push_back(p);
    sky->transform = Transform::rotate(Vec3(0, 0, 90));  // turns +y to -x
    s.atmosphere.sky_sphere = sky;
    const AtmosphereEval a(s);
    RGB c;
    double t;
    // The direction -x seen through the inverse rotation is +y: the gradient at 1 wraps to 0;
    // a direction half way up the turned axis reads 0.5.
    a.sky(glm::normalize(Vec3(-1, 0, 0)) * 0.5, false, c, t);
    CHECK(c.r == Approx(0.5).margin(1e-6));
}

TEST_CASE("rainbow: index (angle from antisolar - (angle - width/2)) / width into the colour map") {
    Scene s;
    Rainbow rb;
    rb.angle = (42.0 - 2.0) * std::numbers::pi / 180.0;  // written angle 42, width 4
    rb.width = 4.0 * std::numbers::pi / 180.0;
    rb.antisolar = Vec3(0, 0, 1);
    rb.up = Vec3(0, 1, 0);
    rb.right = Vec3(1, 0, 0);
    rb.has_color_map = true;
    rb.color_map.entries = {{0.0, RGBFT(RGB(0.0))}, {1.0, RGBFT(RGB(1.0, 0.5, 0.0))}};
    s.atmosphere.rainbows.push_back(rb);
    const AtmosphereEval a(s);
    const double th = 41.0 * std::numbers::pi / 180.0;  // index (41 - 40) / 4 = 0.25
    const Vec3 dir(0.0, std::sin(th), std::cos(th));
    RGB c(0.2, 0.2, 0.2);
    double t = 1.0;
    a.rainbow(dir, kBoundHuge, nullptr, c, t);  // infinitely far: k = 0, the bow's colour
    CHECK(c.r == Approx(0.25));
    CHECK(c.g == Approx(0.125));
    CHECK(t == Approx(0.0));
    // Near: k = exp(-depth / distance) of the colour behind shows through.
    c = RGB(0.2);
    t = 1.0;
    const double depth = std::log(2.0) * rb.distance;  // k = 0.5
    a.rainbow(dir, depth, nullptr, c, t);
    CHECK(c.r == Approx(0.5 * 0.2 + 0.5 * 0.25));
    // Outside the band, or looking away from the antisolar point, nothing changes.
    c = RGB(0.2);
    a.rainbow(Vec3(0, 0, 1), kBoundHuge, nullptr, c, t);
    CHECK(c.r == Approx(0.2));
    a.rainbow(Vec3(0, 0, -1), kBoundHuge, nullptr, c, t);
    CHECK(c.r == Approx(0.2));
}

TEST_CASE("rainbow arc: directions beyond arc_angle/2 from up are untouched, falloff fades") {
    Scene s;
    Rainbow rb;
    rb.angle = 40.0 * std::numbers::pi / 180.0;
    rb.width = 4.0 * std::numbers::pi / 180.0;
    rb.antisolar = Vec3(0, 0, 1);
    rb.has_color_map = true;
    rb.color_map.entries = {{0.0, RGBFT(RGB(1.0))}, {1.0, RGBFT(RGB(1.0))}};
    rb.arc_angle = 90.0 * std::numbers::pi / 360.0;      // written arc_angle 90
    rb.falloff_angle = 30.0 * std::numbers::pi / 360.0;  // written falloff_angle 30
    rb.falloff_width = rb.arc_angle - rb.falloff_angle;
    s.atmosphere.rainbows.push_back(rb);
    const AtmosphereEval a(s);
    auto at = [&](double around_deg) {  // 41 degrees from antisolar, turned around it from up
        const double th = 41.0 * std::numbers::pi / 180.0, ph = around_deg * std::numbers::pi / 180.0;
        const Vec3 dir(std::sin(th) * std::sin(ph), std::sin(th) * std::cos(ph), std::cos(th));
        RGB c(0.0);
        double t = 1.0;
        a.rainbow(dir, kBoundHuge, nullptr, c, t);
        return c.r;
    };
    CHECK(at(0.0) == Approx(1.0));  // inside falloff: full colour
    CHECK(at(10.0) == Approx(1.0));
    CHECK(at(50.0) == Approx(0.0));  // beyond 45: no rainbow
    // 30 degrees around: fade = smoothstep((30 - 15) / 30) = 0.5, k = 0.5
    CHECK(at(30.0) == Approx(0.5));
}
