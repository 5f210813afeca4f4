// Photons, fake caustics and dispersion (docs/photons.md): the kd-tree gather against a
// brute-force search, the photon density and energy behind a clear target, determinism over
// thread counts, the fake-caustic shadow factor and the dispersion bands.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tests/unit/render/scene_helpers.hpp"
#include "tracer/render/dispersion.hpp"
#include "tracer/render/fake_caustics.hpp"
#include "tracer/render/photons.hpp"
#include "tracer/render/random.hpp"

using namespace pov;
using namespace pov::trace;
using namespace render_test;

namespace {

Photon photon_at(double x, double y, double z) {
    Photon p{};
    p.pos[0] = float(x);
    p.pos[1] = float(y);
    p.pos[2] = float(z);
    return p;
}

// The squared distances a brute-force search keeps: every photon below size^2 (flattened
// as documented), the max_count smallest.
std::vector<double> brute(const std::vector<Photon>& ps, const Vec3& q, double size, int max_count, const Vec3* n) {
    std::vector<double> d;
    for (const Photon& p : ps) {
        const Vec3 v(double(p.pos[0]) - q.x, double(p.pos[1]) - q.y, double(p.pos[2]) - q.z);
        double d2 = glm::dot(v, v);
        if (n) d2 += std::abs(glm::dot(*n, v)) * d2 * 16.0;
        if (d2 < size * size) d.push_back(d2);
    }
    std::sort(d.begin(), d.end());
    if (int(d.size()) > max_count) d.resize(size_t(max_count));
    return d;
}

Finish matte() {
    Finish f;
    f.ambient = RGB(0.0);
    f.diffuse = 1.0;
    return f;
}

// A point light 10 above a white floor, and a clear (transmit 1, ior 1) target slab in
// between: photons go straight through it and land on the floor.
Scene clear_target_scene(double spacing, double jitter) {
    Scene s;
    s.camera = camera_z(Vec3(0.0, 5.0, -10.0));
    Light l;
    l.location = Vec3(0.0, 10.0, 0.0);
    s.lights.push_back(l);
    s.objects.push_back(plane(Vec3(0.0, 1.0, 0.0), 0.0, texture(RGBFT(RGB(1.0), 0.0, 0.0), matte())));
    Object slab = box(Vec3(-1.0, 1.0, -1.0), Vec3(1.0, 1.2, 1.0), texture(RGBFT(RGB(1.0), 0.0, 1.0), Finish()));
    slab.flags.photons.target = true;
    slab.flags.photons.refraction = PhotonSwitch::On;
    s.objects.push_back(slab);
    s.settings.photons.enabled = true;
    s.settings.photons.spacing = spacing;
    s.settings.photons.jitter = jitter;
    return s;
}

}  // namespace

TEST_CASE("photon kd-tree gather finds what a brute-force search finds", "[photons]") {
    Rng rng(7);
    std::vector<Photon> ps;
    for (int i = 0; i < 4000; ++i) ps.push_back(photon_at(rng.next() * 4 - 2, rng.next() * 0.2, rng.next() * 4 - 2));
    PhotonMap map;
    map.build(ps);
    REQUIRE(map.size() == ps.size());
    const Vec3 up(0.0, 1.0, 0.0);
    for (int i = 0; i < 300; ++i) {
        const Vec3 q(rng.next() * 4 - 2, rng.next() * 0.2, rng.next() * 4 - 2);
        const double size = 0.05 + rng.next() * 0.4;
        const int max_count = 1 + int(rng.next() * 80);
        for (const Vec3* n : {static_cast<const Vec3*>(nullptr), &up}) {
            PhotonGather g;
            const int found = map.gather(q, size, max_count, n, n != nullptr, g);
            const std::vector<double> want = brute(ps, q, size, max_count, n);
            REQUIRE(found == int(want.size()));
            std::vector<double> got = g.dist2;
            std::sort(got.begin(), got.end());
            for (size_t k = 0; k < got.size(); ++k) REQUIRE(got[k] == Approx(want[k]).epsilon(1e-12));
            // The radius: the search size, or the farthest kept photon when more were in range.
            const bool more = int(brute(ps, q, size, 1 << 30, n).size()) > max_count;
            if (more) CHECK(g.radius == Approx(std::sqrt(want.back())));
            else CHECK(g.radius == size);
        }
    }
}

TEST_CASE("photon directions keep POV-Ray's 8-bit accuracy", "[photons]") {
    Rng rng(3);
    for (int i = 0; i < 1000; ++i) {
        Vec3 d(rng.next() * 2 - 1, rng.next() * 2 - 1, rng.next() * 2 - 1);
        if (glm::length(d) < 0.1) continue;
        d = glm::normalize(d);
        signed char t, p;
        photon_angles(d, t, p);
        const Vec3 back = photon_direction(t, p);
        // truncation to steps of pi/127 in each angle: at most ~2 steps of arc
        CHECK(glm::dot(back, d) > std::cos(2.0 * std::numbers::pi / 127.0));
    }
}

TEST_CASE("photons through a clear target: count on the floor and the light they carry", "[photons]") {
    const double spacing = 0.05;
    const Scene s = clear_target_scene(spacing, 0.0);
    const RenderScene rs(s);
    const ScenePhotons sp(rs, 1);
    REQUIRE(sp.active());
    // Photons on the floor: the slab's shadow footprint seen from the light (through its top
    // face, y = 1.2, half width 10/8.8; its bottom, y = 1, gives 10/9), at the density of
    // one photon per (10 * spread)^2, spread = spacing / distance to the slab's centre.
    size_t floor = 0;
    for (const Photon& p : sp.map().photons())
        if (std::abs(p.pos[1]) < 1e-3) ++floor;
    const double centre_dist = 10.0 - 1.1;
    const double spread = std::tan(std::atan(spacing / centre_dist));
    const double density = 1.0 / ((10.0 * spread) * (10.0 * spread));
    const double half_lo = 10.0 / 9.0, half_hi = 10.0 / 8.8;
    CHECK(double(floor) > 0.9 * density * 4.0 * half_lo * half_lo);
    CHECK(double(floor) < 1.1 * density * 4.0 * half_hi * half_hi);
    // The photon light under the slab equals the light itself (POV-Ray's lights do not fall
    // off with distance): diffuse 1, white, facing the light.
    const Finish fin = matte();
    const Vec3 up(0.0, 1.0, 0.0);
    for (const Vec3& at : {Vec3(0.0, 0.0, 0.0), Vec3(0.4, 0.0, -0.3), Vec3(-0.5, 0.0, 0.5)}) {
        PhotonGather g;
        const RGB c = sp.layer_light(fin, at, Vec3(0.0, -1.0, 0.0), up, up, RGB(1.0), 1.0, false, g);
        CHECK(c.g == Approx(1.0).epsilon(0.12));
    }
    // Outside the footprint there is no photon light.
    PhotonGather g;
    CHECK(sp.layer_light(fin, Vec3(4.0, 0.0, 4.0), Vec3(0.0, -1.0, 0.0), up, up, RGB(1.0), 1.0, false, g).g == 0.0);
}

TEST_CASE("photon shooting gives the same map for 1 and 2 threads", "[photons]") {
    Scene s = clear_target_scene(0.08, 0.4);
    // a second light and a refracting glass target: several units, random jitter
    Light l2;
    l2.location = Vec3(3.0, 8.0, -2.0);
    l2.color = RGB(0.5, 0.7, 1.0);
    s.lights.push_back(l2);
    auto glass = std::make_shared<Interior>();
    glass->ior = 1.5;
    Object ball = sphere(Vec3(1.5, 1.5, 1.5), 0.7, texture(RGBFT(RGB(1.0), 0.0, 0.9), Finish()), glass);
    ball.flags.photons.target = true;
    ball.flags.photons.refraction = PhotonSwitch::On;
    ball.flags.photons.reflection = PhotonSwitch::On;
    s.objects.push_back(ball);
    const RenderScene rs(s);
    const ScenePhotons a(rs, 1), b(rs, 2), c(rs, 5);
    REQUIRE(a.map().size() > 1000);
    REQUIRE(a.map().size() == b.map().size());
    REQUIRE(a.map().size() == c.map().size());
    for (size_t i = 0; i < a.map().size(); ++i) {
        const Photon& p = a.map().photons()[i];
        const Photon& q = b.map().photons()[i];
        const Photon& r = c.map().photons()[i];
        for (int k = 0; k < 3; ++k) {
            REQUIRE(p.pos[k] == q.pos[k]);
            REQUIRE(p.colour[k] == q.colour[k]);
            REQUIRE(p.pos[k] == r.pos[k]);
        }
    }
}

TEST_CASE("fake caustics scale a shadow ray by 1 + |cos|^N at each crossing", "[caustics]") {
    CHECK(fake_caustic_factor(1.0, 2.0) == 2.0);
    CHECK(fake_caustic_factor(-0.5, 2.0) == Approx(1.25));
    CHECK(fake_caustic_factor(0.8, 1.0) == Approx(1.8));
    // A wall facing the camera, lit through a clear slab (exponent 2: caustics 2/45) from a light at
    // (6, 0, -8): the shadow ray meets both faces of the slab at cos 0.8, and the wall at
    // N.L = 0.8: 0.8 * (1 + 0.8^2)^2.
    Scene s;
    s.camera = camera_z(Vec3(0.0, 0.0, -5.0));
    Light l;
    l.location = Vec3(6.0, 0.0, -8.0);
    s.lights.push_back(l);
    s.objects.push_back(plane(Vec3(0.0, 0.0, -1.0), 0.0, texture(RGBFT(RGB(1.0), 0.0, 0.0), matte())));
    auto in = std::make_shared<Interior>();
    in->caustics = 2.0;
    Object slab = box(Vec3(-50.0, -50.0, -3.0), Vec3(50.0, 50.0, -2.5), texture(RGBFT(RGB(1.0), 0.0, 1.0), Finish()));
    slab.interior = in;
    slab.flags.no_image = true;
    s.objects.push_back(slab);
    CHECK(one_pixel_green(s) == Approx(0.8 * 1.64 * 1.64).epsilon(1e-9));
}

TEST_CASE("dispersion bands: wavelengths, iors and hues", "[dispersion]") {
    const unsigned n = 7;
    double prev_ior = 1e9;
    RGB hue_sum(0.0);
    for (unsigned i = 0; i < n; ++i) {
        const SpectralBand b = SpectralBand::of(i, n);
        const double lambda = 380.0 + 350.0 * (i + 0.5) / n;
        CHECK(b.wavelength == Approx(lambda).epsilon(1e-6));
        // eta * D^(-(lambda - 555) / 350): violet bends most for D > 1
        const double ior = b.ior(1.5, 1.2);
        CHECK(ior == Approx(1.5 * std::pow(1.2, -(lambda - 555.0) / 350.0)).epsilon(1e-6));
        CHECK(ior < prev_ior);
        prev_ior = ior;
        hue_sum += b.hue();
    }
    // The spread from the violet band to the red one is D^(6/7) for 7 bands.
    CHECK(SpectralBand::of(0, n).ior(1.5, 1.2) / SpectralBand::of(n - 1, n).ior(1.5, 1.2) ==
          Approx(std::pow(1.2, 6.0 / 7.0)).epsilon(1e-6));
    // White light stays (nearly) white: the hues of all bands average to the hue curve's
    // span over 380..730 nm (POV-Ray's table: red 0.9947 - 0.0009, blue 1 - 0.0038).
    hue_sum /= double(n);
    CHECK(hue_sum.r == Approx(0.9938).epsilon(1e-3));
    CHECK(hue_sum.g == Approx(1.0).epsilon(1e-3));
    CHECK(hue_sum.b == Approx(0.9962).epsilon(1e-3));
    // the first band is violet (blue, some red, no green), the last one red
    const RGB v = SpectralBand::of(0, n).hue(), r = SpectralBand::of(n - 1, n).hue();
    CHECK(v.g == 0.0);
    CHECK(v.b > v.r);
    CHECK(r.r > r.b);
    // dispersion ratio across surfaces: entering glass from air is 1 / D, leaving D
    Interior glass;
    glass.dispersion = 1.1;
    InteriorStack outside;
    unsigned samples = 0;
    CHECK(dispersion_ratio(outside, 42, &glass, samples) == Approx(1.0 / 1.1));
    CHECK(samples == 7u);
    InteriorStack inside;
    inside.push(42, &glass);
    CHECK(dispersion_ratio(inside, 42, &glass, samples) == Approx(1.1));
}
