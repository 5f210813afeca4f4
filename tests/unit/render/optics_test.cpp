// Shading formulas against closed-form values.
#include <catch2/catch.hpp>

#include <cmath>

#include "tracer/render/interior_stack.hpp"
#include "tracer/render/optics.hpp"

using namespace pov;
using namespace pov::trace;

TEST_CASE("fresnel reflectivity: normal incidence ((n-1)/(n+1))^2, grazing 1") {
    Reflection r;
    r.fresnel = true;
    r.max = RGB(1.0);
    double w = 1.0;
    CHECK(reflectivity(r, 1.0, 1.5, w).r == Approx(0.04));
    CHECK(w == Approx(0.04));
    w = 1.0;
    CHECK(reflectivity(r, 1e-9, 1.5, w).r == Approx(1.0).margin(1e-6));
    // Unpolarised Fresnel at 45 degrees into n = 1.5: (Rs + Rp) / 2 from Snell.
    const double ti = std::acos(std::sqrt(0.5));
    const double tt = std::asin(std::sin(ti) / 1.5);
    const double rs = std::pow(std::sin(ti - tt) / std::sin(ti + tt), 2);
    const double rp = std::pow(std::tan(ti - tt) / std::tan(ti + tt), 2);
    w = 1.0;
    CHECK(reflectivity(r, std::cos(ti), 1.5, w).r == Approx(0.5 * (rs + rp)).epsilon(1e-9));
    // Beyond the critical angle (n < 1): total reflection, reflectivity = max.
    w = 1.0;
    r.min = RGB(0.2);
    CHECK(reflectivity(r, 0.1, 1.0 / 1.5, w).r == 1.0);
}

TEST_CASE("standard reflectivity: falloff blend between min and max") {
    Reflection r;
    r.min = RGB(0.1);
    r.max = RGB(0.9);
    r.falloff = 2.0;
    double w = 1.0;
    // phi = (1 - c)^falloff = 0.25 at c = 0.5 -> 0.25*0.9 + 0.75*0.1
    CHECK(reflectivity(r, 0.5, 1.0, w).g == Approx(0.3));
    CHECK(w == Approx(0.9));  // weight uses the larger of max and min
    w = 1.0;
    CHECK(reflectivity(r, 1.0, 1.0, w).g == Approx(0.1));
}

TEST_CASE("Snell refraction and the critical angle of glass") {
    const Vec3 n(0.0, 1.0, 0.0);  // facing the incoming ray
    const double a = glm::radians(30.0);
    const Vec3 d(std::sin(a), -std::cos(a), 0.0);
    Vec3 t;
    REQUIRE(refract_direction(d, n, 1.0 / 1.5, t));
    CHECK(glm::length(t) == Approx(1.0));
    CHECK(t.x == Approx(std::sin(a) / 1.5));  // n1 sin(i) = n2 sin(t)
    CHECK(t.y < 0.0);
    // Leaving glass: critical angle asin(1/1.5) = 41.81 degrees.
    const double crit = std::asin(1.0 / 1.5);
    const Vec3 below(std::sin(crit - 1e-6), -std::cos(crit - 1e-6), 0.0);
    const Vec3 above(std::sin(crit + 1e-6), -std::cos(crit + 1e-6), 0.0);
    CHECK(refract_direction(below, n, 1.5, t));
    CHECK_FALSE(refract_direction(above, n, 1.5, t));
}

TEST_CASE("spotlight falloff: full inside radius, smoothstep to zero at falloff") {
    const double cr = std::cos(glm::radians(10.0)), cf = std::cos(glm::radians(20.0));
    CHECK(spotlight_factor(std::cos(glm::radians(5.0)), 0.0, cr, cf) == 1.0);
    CHECK(spotlight_factor(std::cos(glm::radians(25.0)), 0.0, cr, cf) == 0.0);
    const double mid = 0.5 * (cr + cf);  // s = 1/2 -> 3/4 - 2/8 = 1/2
    CHECK(spotlight_factor(mid, 0.0, cr, cf) == Approx(0.5));
    // tightness: cos^t inside the cone
    CHECK(spotlight_factor(0.99, 10.0, cr, cf) == Approx(std::pow(0.99, 10.0)));
    CHECK(spotlight_factor(-0.5, 0.0, cr, cf) == 0.0);  // behind the light
}

TEST_CASE("interior fade: fade_color + (1 - fade_color)/(1 + (d/fd)^p), exponential at 1000") {
    Interior in;
    in.fade_distance = 2.0;
    in.fade_power = 2.0;
    in.fade_color = RGB(0.2, 0.4, 0.6);
    CHECK(interior_fade(in, 2.0).r == Approx(0.2 + 0.8 / 2.0));
    CHECK(interior_fade(in, 4.0).b == Approx(0.6 + 0.4 / 5.0));
    in.fade_power = 1000.0;
    CHECK(interior_fade(in, 1.0).g == Approx(std::exp(-0.6 * 0.5)));
    in.fade_distance = 0.0;
    CHECK(interior_fade(in, 5.0) == RGB(1.0));
}

TEST_CASE("light fade: 2 / (1 + (d/fd)^p)") {
    Light l;
    l.fade_distance = 5.0;
    l.fade_power = 2.0;
    CHECK(light_fade(l, 5.0) == Approx(1.0));
    CHECK(light_fade(l, 10.0) == Approx(2.0 / 5.0));
    l.fade_power = 0.0;
    CHECK(light_fade(l, 10.0) == 1.0);
}

TEST_CASE("metallic tint: pigment colour at normal incidence, white at grazing") {
    const RGB c(0.8, 0.5, 0.2);
    // x = 0: Fr = 0.014567225/1.2544 - 0.011612903 = 0 (to 1e-9) -> full tint
    const RGB normal = metallic_tint(1.0, 1.0, c);
    CHECK(normal.g == Approx(0.5).margin(1e-6));
    // x = 1 (grazing): Fr = 0.014567225/0.0144 - 0.011612903 > 1 -> clamped 1, no tint
    CHECK(metallic_tint(1.0, 0.0, c).b == Approx(1.0));
}

TEST_CASE("interior stack: eta from the media before and after each crossing") {
    Interior glass, water;
    glass.ior = 1.5;
    water.ior = 1.33;
    const uint64_t w = medium_key(1, &water), g = medium_key(2, &glass);
    InteriorStack s;
    CHECK(s.cross(w, &water) == Approx(1.0 / 1.33));  // air -> water
    CHECK(s.cross(g, &glass) == Approx(1.33 / 1.5));  // water -> nested glass
    CHECK(s.cross(g, &glass) == Approx(1.5 / 1.33));  // glass -> water
    CHECK(s.cross(w, &water) == Approx(1.33));        // water -> air
    CHECK(s.empty());
    // Overlap (A (B A) B): leaving A while B is innermost changes nothing.
    s.cross(w, &water);
    s.cross(g, &glass);
    CHECK(s.cross(w, &water) == 1.0);
    CHECK(s.size() == 1);
    CHECK(s.cross(g, &glass) == Approx(1.5));
}

TEST_CASE("interior stack: media are identified by interior, defaults by solid") {
    Interior glass;
    glass.ior = 1.5;
    // Two union children sharing the parent's interior are one medium (POV-Ray): meeting
    // the second child's surface inside the first reads as leaving the glass.
    CHECK(medium_key(3, &glass) == medium_key(4, &glass));
    InteriorStack s;
    s.cross(medium_key(3, &glass), &glass);
    CHECK(s.cross(medium_key(4, &glass), &glass) == Approx(1.5));
    CHECK(s.empty());
    // Default interiors (shared by the render scene) still belong to their own solids.
    const Interior def;
    CHECK(medium_key(3, &def) != medium_key(4, &def));
    // ior 0 means the atmosphere's.
    Interior zero;
    zero.ior = 0.0;
    CHECK(s.cross(medium_key(5, &zero), &zero) == 1.0);
}

TEST_CASE("interior stack: POV-Ray's Fresnel ratio") {
    Interior glass, water;
    glass.ior = 1.5;
    water.ior = 1.33;
    const uint64_t w = medium_key(1, &water), g = medium_key(2, &glass);
    InteriorStack s;
    CHECK(s.fresnel_ratio(g, &glass) == Approx(1.5));  // air -> glass
    s.cross(w, &water);
    CHECK(s.fresnel_ratio(g, &glass) == Approx(1.5 / 1.33));
    CHECK(s.fresnel_ratio(w, &water) == Approx(1.0 / 1.33));  // water -> air
    s.cross(g, &glass);
    CHECK(s.fresnel_ratio(g, &glass) == 1.0);  // glass -> water: POV-Ray's ratio is 1
}
