// Participating media (docs/media.md): a constant absorbing medium integrated along a camera
// ray through nested, touching, overlapping and subtracted solids must give the closed-form
// transmittance exp(-sum sigma_i L_i) over exactly the lengths where the ray is inside each
// medium; the hollow rule; the phase functions' normalisation; the chi-square thresholds.
#include <catch2/catch.hpp>

#include <cmath>

#include "tests/unit/render/scene_helpers.hpp"
#include "tracer/geometry/render_scene.hpp"
#include "tracer/render/media.hpp"
#include "tracer/render/renderer.hpp"

using namespace pov;
using namespace pov::trace;
using namespace render_test;

namespace {

// A clear surface (transmit 1, no light of its own) with an absorbing medium of sigma.
std::shared_ptr<Interior> absorbing(double sigma) {
    auto in = std::make_shared<Interior>();
    Media m;
    m.absorption = RGB(sigma);
    in->media.push_back(m);
    return in;
}
std::shared_ptr<Texture> clear() { return texture(RGBFT(RGB(1.0), 0.0, 1.0), ambient_only(0.0)); }

Object solid(Geometry g, std::shared_ptr<Interior> in, bool hollow = true) {
    Object o;
    o.geometry = std::move(g);
    o.texture = clear();
    o.interior = std::move(in);
    o.flags.hollow = hollow;
    return o;
}
Object csg(CsgOp op, std::vector<Object> children, std::shared_ptr<Interior> in) {
    Object o;
    Csg c;
    c.op = op;
    c.children = std::move(children);
    o.geometry = std::move(c);
    o.texture = clear();
    o.interior = std::move(in);
    o.flags.hollow = true;
    return o;
}

// The one camera ray of a 1x1 image, from (0, 0, -5) along +z, into a white background.
double seen(Scene s, Vec3 camera = {0, 0, -5}) {
    s.camera = camera_z(camera);
    s.background = RGBFT(RGB(1.0));
    return one_pixel_green(s);
}

}  // namespace

TEST_CASE("media: a constant absorbing medium gives exp(-sigma L)") {
    Scene s;
    s.objects.push_back(solid(Box{{-1, -1, 0}, {1, 1, 2.5}}, absorbing(0.4)));
    CHECK(seen(s) == Approx(std::exp(-0.4 * 2.5)).epsilon(1e-9));
}

TEST_CASE("media: nested solids - the outer medium continues inside the inner one") {
    // A box z in [0, 4] (sigma 0.3) around a sphere of radius 1 at z = 2 (sigma 0.5): the ray
    // is in the box's medium for 4 and in the sphere's for 2 of them.
    Scene s;
    s.objects.push_back(solid(Box{{-1.5, -1.5, 0}, {1.5, 1.5, 4}}, absorbing(0.3)));
    s.objects.push_back(solid(Sphere{{0, 0, 2}, 1.0}, absorbing(0.5)));
    CHECK(seen(s) == Approx(std::exp(-0.3 * 4 - 0.5 * 2)).epsilon(1e-9));
}

TEST_CASE("media: touching and overlapping CSG operands share one medium exactly once") {
    SECTION("union of two touching boxes") {
        Scene s;
        s.objects.push_back(csg(CsgOp::Union,
                                {solid(Box{{-1, -1, 0}, {1, 1, 1}}, nullptr), solid(Box{{-1, -1, 1}, {1, 1, 3}}, nullptr)},
                                absorbing(0.4)));
        CHECK(seen(s) == Approx(std::exp(-0.4 * 3)).epsilon(1e-9));
    }
    SECTION("union of two overlapping boxes: no gap and no double count in the overlap") {
        Scene s;
        s.objects.push_back(csg(CsgOp::Union,
                                {solid(Box{{-1, -1, 0}, {1, 1, 2}}, nullptr), solid(Box{{-1, -1, 1}, {1, 1, 3}}, nullptr)},
                                absorbing(0.4)));
        CHECK(seen(s) == Approx(std::exp(-0.4 * 3)).epsilon(1e-9));
    }
    SECTION("merge of two overlapping spheres") {
        Scene s;
        s.objects.push_back(csg(CsgOp::Merge,
                                {solid(Sphere{{0, 0, 1}, 1.0}, nullptr), solid(Sphere{{0, 0, 2}, 1.0}, nullptr)},
                                absorbing(0.7)));
        CHECK(seen(s) == Approx(std::exp(-0.7 * 3)).epsilon(1e-9));
    }
    SECTION("difference: the hole holds no medium") {
        // box z in [0, 4] minus a sphere of radius 1 at z = 2: inside for 2 of the 4.
        Scene s;
        s.objects.push_back(csg(CsgOp::Difference,
                                {solid(Box{{-1.5, -1.5, 0}, {1.5, 1.5, 4}}, nullptr), solid(Sphere{{0, 0, 2}, 1.0}, nullptr)},
                                absorbing(0.6)));
        CHECK(seen(s) == Approx(std::exp(-0.6 * 2)).epsilon(1e-9));
    }
    SECTION("intersection of a box and a sphere") {
        // box z in [0, 1.5] and sphere radius 1 at z = 1: inside for z in [0, 1.5].
        Scene s;
        s.objects.push_back(csg(CsgOp::Intersection,
                                {solid(Box{{-1.5, -1.5, 0}, {1.5, 1.5, 1.5}}, nullptr), solid(Sphere{{0, 0, 1}, 1.0}, nullptr)},
                                absorbing(0.9)));
        CHECK(seen(s) == Approx(std::exp(-0.9 * 1.5)).epsilon(1e-9));
    }
    SECTION("two separate objects touching face to face, different media") {
        Scene s;
        s.objects.push_back(solid(Box{{-1, -1, 0}, {1, 1, 1}}, absorbing(0.2)));
        s.objects.push_back(solid(Box{{-1, -1, 1}, {1, 1, 3}}, absorbing(0.5)));
        CHECK(seen(s) == Approx(std::exp(-0.2 * 1 - 0.5 * 2)).epsilon(1e-9));
    }
    SECTION("nested glass of another ior inside the medium") {
        // A refracting sphere on the axis bends nothing (normal incidence through its centre).
        Scene s;
        s.objects.push_back(solid(Box{{-1.5, -1.5, 0}, {1.5, 1.5, 4}}, absorbing(0.3)));
        auto glass = absorbing(0.1);
        glass->ior = 1.5;
        s.objects.push_back(solid(Sphere{{0, 0, 2}, 1.0}, glass));
        CHECK(seen(s) == Approx(std::exp(-0.3 * 4 - 0.1 * 2)).epsilon(1e-9));
    }
}

TEST_CASE("media: a camera inside the medium integrates from the camera") {
    Scene s;
    s.objects.push_back(solid(Box{{-1, -1, -1}, {1, 1, 2}}, absorbing(0.5)));
    CHECK(seen(s, {0, 0, 0}) == Approx(std::exp(-0.5 * 2)).epsilon(1e-9));
}

TEST_CASE("media: POV-Ray's hollow rule - no media on a segment inside a non-hollow solid") {
    Scene s;
    s.objects.push_back(solid(Box{{-1, -1, 0}, {1, 1, 2}}, absorbing(0.5), false));
    CHECK(seen(s) == Approx(1.0).epsilon(1e-12));
    // A hollow medium inside a non-hollow clear box: off as well.
    Scene t;
    t.objects.push_back(solid(Box{{-2, -2, -1}, {2, 2, 3}}, nullptr, false));
    t.objects.push_back(solid(Box{{-1, -1, 0}, {1, 1, 2}}, absorbing(0.5)));
    CHECK(seen(t) == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("media: emission adds sigma_e L for a non-absorbing medium") {
    Scene s;
    s.background = RGBFT(RGB(0.0));
    auto in = std::make_shared<Interior>();
    Media m;
    m.emission = RGB(0.1);
    in->media.push_back(m);
    s.objects.push_back(solid(Box{{-1, -1, 0}, {1, 1, 2}}, in));
    s.camera = camera_z({0, 0, -5});
    RenderScene rs(s);
    RenderSettings st;
    st.width = st.height = 1;
    st.progress = false;
    CHECK(render(rs, st).image.color[0].g == Approx(0.1 * 2).epsilon(1e-9));
}

TEST_CASE("media: the phase functions' averages over the sphere") {
    // Isotropic and Henyey-Greenstein average to exactly 1 over the sphere (no 1/(4 pi), as
    // POV-Ray writes them). POV-Ray's constants for Mie hazy, Mie murky and Rayleigh are its
    // own and kept (the images depend on them); their sphere averages are, in closed form,
    // 2 k_hazy (x^8 averages 1/9 for x = (1 + c) / 2), k_murky (1 + 50/33) and k_rayleigh 4/3.
    auto average = [](int type, double g) {
        const int n = 200000;
        double sum = 0.0;
        for (int i = 0; i < n; ++i) sum += media_phase(type, g, -1.0 + (i + 0.5) * 2.0 / n);
        return sum / n;  // (1 / 4 pi) * integral over the sphere = (1 / 2) * integral over c
    };
    CHECK(average(1, 0.0) == Approx(1.0).epsilon(1e-9));
    for (double g : {0.0, 0.5, -0.3, 0.8}) {
        INFO("g " << g);
        CHECK(average(5, g) == Approx(1.0).epsilon(1e-4));
    }
    CHECK(average(2, 0.0) == Approx(0.576655375 * 2.0).epsilon(1e-6));
    CHECK(average(3, 0.0) == Approx(0.495714547 * (1.0 + 50.0 / 33.0)).epsilon(1e-6));
    CHECK(average(4, 0.0) == Approx(0.799372013 * 4.0 / 3.0).epsilon(1e-6));
    // forward scattering (c = 1: the light straight ahead) is the strongest for g > 0
    CHECK(media_phase(5, 0.6, 1.0) > media_phase(5, 0.6, -1.0));
}

TEST_CASE("media: chi-square thresholds of methods 1 and 2") {
    // 10% quantiles of chi-square (tables): df 1 -> 0.01579, df 9 -> 4.168, df 30 -> 20.599
    CHECK(chi_square_inverse_upper(1.0, 0.9) == Approx(0.015791).epsilon(1e-4));
    CHECK(chi_square_inverse_upper(9.0, 0.9) == Approx(4.16816).epsilon(1e-5));
    CHECK(chi_square_inverse_upper(30.0, 0.9) == Approx(20.5992).epsilon(1e-5));
}
