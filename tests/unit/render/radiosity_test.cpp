// Radiosity (tracer/render/radiosity.cpp, docs/radiosity.md): closed-form irradiance cases,
// the sample index against a brute-force search, and the image's independence of the thread
// count and tile size.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "tests/unit/render/scene_helpers.hpp"
#include "tracer/geometry/render_scene.hpp"
#include "tracer/render/integrator.hpp"
#include "tracer/render/optics.hpp"
#include "tracer/render/radiosity.hpp"
#include "tracer/render/renderer.hpp"

using namespace render_test;

namespace {

Finish emissive(double e) {
    Finish f;
    f.ambient = RGB(0.0);
    f.emission = RGB(e);
    f.diffuse = 0.0;
    return f;
}

Finish matte(double diffuse, double ambient = 0.0) {
    Finish f;
    f.ambient = RGB(ambient);
    f.diffuse = diffuse;
    return f;
}

// A white matte ball inside a closed sphere glowing with colour `glow`: every sample ray of
// the ball sees `glow`, so its irradiance is exactly that.
Scene enclosure(const RGB& glow, double diffuse, double ambient) {
    Scene s;
    s.camera = camera_z(Vec3(0.0, 0.0, 0.0));
    s.objects.push_back(sphere(Vec3(0.0), 20.0, texture(RGBFT{glow, 0.0, 0.0}, emissive(1.0))));
    s.objects.push_back(sphere(Vec3(0.0, 0.0, 5.0), 1.0, texture(RGBFT{RGB(1.0), 0.0, 0.0}, matte(diffuse, ambient))));
    s.settings.radiosity.enabled = true;
    s.settings.radiosity.pretrace_start = 0.5;
    s.settings.radiosity.pretrace_end = 0.25;
    return s;
}

RGB centre_pixel(const Scene& s, int size = 3) {
    const trace::RenderScene rs(s);
    trace::RenderSettings st;
    st.width = st.height = size;
    st.progress = false;
    const trace::RenderResult r = trace::render(rs, st);
    return r.image.color[size_t(size / 2) * size_t(size) + size_t(size / 2)];
}

}  // namespace

TEST_CASE("radiosity: a matte ball in a glowing enclosure gets diffuse times the glow", "[radiosity]") {
    const RGB glow(0.5, 0.4, 0.3);
    // ambient 1 is ignored once radiosity is on (#version 3.7): only the gathered light counts
    Scene s = enclosure(glow, 0.6, 1.0);
    const RGB c = centre_pixel(s);
    CHECK(c.r == Approx(0.6 * 0.5).epsilon(1e-9));
    CHECK(c.g == Approx(0.6 * 0.4).epsilon(1e-9));
    CHECK(c.b == Approx(0.6 * 0.3).epsilon(1e-9));

    SECTION("brightness scales the gathered light") {
        s.settings.radiosity.brightness = 2.0;
        CHECK(centre_pixel(s).g == Approx(2.0 * 0.6 * 0.4).epsilon(1e-9));
    }
    SECTION("gray_threshold 1 turns it grey") {
        s.settings.radiosity.gray_threshold = 1.0;
        const double g = grey(glow);
        const RGB c1 = centre_pixel(s);
        CHECK(c1.r == Approx(0.6 * g).epsilon(1e-9));
        CHECK(c1.b == Approx(0.6 * g).epsilon(1e-9));
    }
    SECTION("scenes older than 3.7 keep their ambient term") {
        s.version = 3.6;
        s.settings.ambient_light = RGB(0.5);
        CHECK(centre_pixel(s).g == Approx(0.6 * 0.4 + 1.0 * 0.5).epsilon(1e-9));
    }
    SECTION("without radiosity the ambient term is back and the glow is not seen") {
        s.settings.radiosity.enabled = false;
        CHECK(centre_pixel(s).g == Approx(1.0).epsilon(1e-9));
    }
    SECTION("a no_radiosity enclosure is invisible to the sample rays") {
        s.objects[0].flags.no_radiosity = true;
        CHECK(centre_pixel(s).g == Approx(0.0).margin(1e-12));
    }
}

TEST_CASE("radiosity: a glowing ball overhead gives the cosine-weighted solid angle", "[radiosity]") {
    // Seen from the origin with normal +y, a ball of radius R at height h fills a cone of
    // half-angle a with sin a = R / h; cosine-weighted, that is sin^2 a of the hemisphere.
    Scene s;
    s.camera = camera_z(Vec3(0.0, 0.0, -10.0));
    s.objects.push_back(sphere(Vec3(0.0, 2.0, 0.0), 1.0, texture(RGBFT{RGB(1.0), 0.0, 0.0}, emissive(1.0))));
    s.settings.radiosity.enabled = true;
    s.settings.radiosity.count = 1000;
    const trace::RenderScene rs(s);
    trace::RenderSettings st;
    st.width = st.height = 4;
    const trace::Integrator integ(rs, st);
    REQUIRE(integ.radiosity() != nullptr);
    trace::RenderSettings low = st;
    low.quality = 8;  // +Q8: POV-Ray turns radiosity off below quality 9
    CHECK(trace::Integrator(rs, low).radiosity() == nullptr);
    trace::RayCounts counts;
    for (const Vec3& p : {Vec3(0.0), Vec3(0.3, 0.0, -0.2), Vec3(-0.1, 0.0, 0.4)}) {
        const Vec3 up(0.0, 1.0, 0.0);
        trace::TraceContext ctx;
        ctx.counts = &counts;
        const Vec3 d = Vec3(0.0, 2.0, 0.0) - p;
        const double sin2 = 1.0 / glm::dot(d, d);
        const double cos_axis = d.y / glm::length(d);
        // off the axis the cap tilts: cos-weighted irradiance of a tilted cap = sin^2 a cos(tilt)
        const RGB e = integ.radiosity()->ambient(integ, p, up, up, 1.0, ctx);
        CHECK(e.g == Approx(sin2 * cos_axis).margin(0.01));
        CHECK(e.r == e.g);
        // the sample is now in the context's own list, and a second look-up reuses it
        REQUIRE(ctx.rad.local != nullptr);
        CHECK(ctx.rad.local->size(0) == 1);
        const RGB again = integ.radiosity()->ambient(integ, p, up, up, 1.0, ctx);
        CHECK(again.g == Approx(e.g).epsilon(1e-12));
        CHECK(ctx.rad.local->size(0) == 1);
    }
}

TEST_CASE("radiosity: the sample index finds every sample whose reach covers the point", "[radiosity]") {
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> pos(-10.0, 10.0), size(0.01, 4.0);
    trace::RadiositySampleIndex idx;
    std::vector<std::pair<trace::RadiositySample, double>> all;
    for (int i = 0; i < 500; ++i) {
        trace::RadiositySample s;
        s.point = Vec3(pos(gen), pos(gen), pos(gen));
        s.irradiance = RGB(double(i));
        s.harmonic_mean = 1.0;
        const double reach = size(gen);
        idx.add(0, s, reach);
        all.emplace_back(s, reach);
    }
    CHECK(idx.size() == 500);
    CHECK(idx.size(1) == 0);
    for (int q = 0; q < 300; ++q) {
        const Vec3 p(pos(gen), pos(gen), pos(gen));
        std::vector<int> seen;
        idx.visit(0, p, [&](const trace::RadiositySample& s) { seen.push_back(int(s.irradiance.r)); });
        for (size_t i = 0; i < all.size(); ++i) {
            const bool covers = glm::length(all[i].first.point - p) < all[i].second;
            const long n = std::count(seen.begin(), seen.end(), int(i));
            if (covers) CHECK(n == 1);
            else CHECK(n <= 1);
        }
    }
    // merging keeps the order and the depths
    trace::RadiositySampleIndex other;
    other.merge(idx);
    CHECK(other.size(0) == 500);
}

TEST_CASE("radiosity: the image does not depend on the thread count or the tile size", "[radiosity]") {
    // A small room: a light, coloured walls, a ball; two bounces.
    Scene s;
    s.camera = camera_z(Vec3(0.0, 1.0, -4.5));
    const auto red = texture(RGBFT{RGB(0.8, 0.1, 0.1), 0.0, 0.0}, matte(0.7, 0.0));
    const auto green = texture(RGBFT{RGB(0.1, 0.8, 0.1), 0.0, 0.0}, matte(0.7, 0.0));
    const auto white = texture(RGBFT{RGB(0.8), 0.0, 0.0}, matte(0.7, 0.0));
    s.objects.push_back(plane(Vec3(0.0, 1.0, 0.0), 0.0, white));
    s.objects.push_back(plane(Vec3(0.0, -1.0, 0.0), -3.0, white));
    s.objects.push_back(plane(Vec3(1.0, 0.0, 0.0), -1.5, red));
    s.objects.push_back(plane(Vec3(-1.0, 0.0, 0.0), -1.5, green));
    s.objects.push_back(plane(Vec3(0.0, 0.0, -1.0), -2.0, white));
    s.objects.push_back(sphere(Vec3(0.3, 0.5, 0.5), 0.5, white));
    Light l;
    l.location = Vec3(0.0, 2.8, 0.0);
    l.color = RGB(1.0);
    s.lights.push_back(l);
    s.settings.radiosity.enabled = true;
    s.settings.radiosity.count = 20;
    s.settings.radiosity.recursion_limit = 2;
    s.settings.radiosity.pretrace_end = 0.02;
    const trace::RenderScene rs(s);
    auto render_with = [&](int threads, int tile) {
        trace::RenderSettings st;
        st.width = 40;
        st.height = 30;
        st.progress = false;
        st.threads = threads;
        st.tile_size = tile;
        return trace::render(rs, st).image;
    };
    const trace::Image one = render_with(1, 32);
    const trace::Image two = render_with(2, 32);
    const trace::Image two_small_tiles = render_with(2, 5);
    REQUIRE(one.color.size() == two.color.size());
    size_t differ = 0, differ_tiles = 0;
    for (size_t i = 0; i < one.color.size(); ++i) {
        differ += one.color[i] != two.color[i];
        differ_tiles += one.color[i] != two_small_tiles.color[i];
    }
    CHECK(differ == 0);
    CHECK(differ_tiles == 0);
    // and radiosity does something here: bounced light brightens the room
    Scene off = s;
    off.settings.radiosity.enabled = false;
    const trace::RenderScene rs_off(off);
    trace::RenderSettings st;
    st.width = 40;
    st.height = 30;
    st.progress = false;
    const trace::Image direct = trace::render(rs_off, st).image;
    double with = 0.0, without = 0.0;
    for (size_t i = 0; i < one.color.size(); ++i) {
        with += grey(one.color[i]);
        without += grey(direct.color[i]);
        CHECK(grey(one.color[i]) >= grey(direct.color[i]) - 1e-12);
    }
    CHECK(with > 1.2 * without);
}

TEST_CASE("radiosity reference mode: no cache, the same irradiance", "[radiosity]") {
    // In the glowing enclosure every ray sees the glow, so the estimate is exact for any N.
    const RGB glow(0.5, 0.4, 0.3);
    const Scene s = enclosure(glow, 0.6, 1.0);
    const trace::RenderScene rs(s);
    trace::RenderSettings st;
    st.width = st.height = 3;
    st.progress = false;
    st.radiosity_reference = 16;
    const trace::RenderResult r = trace::render(rs, st);
    const RGB c = r.image.color[4];
    CHECK(c.r == Approx(0.6 * 0.5).epsilon(1e-9));
    CHECK(c.b == Approx(0.6 * 0.3).epsilon(1e-9));
    const trace::Integrator integ(rs, st);
    REQUIRE(integ.radiosity() != nullptr);
    CHECK(integ.radiosity()->reference_rays() == 16);

    SECTION("a glowing ball overhead: the cosine-weighted solid angle, without the cache") {
        Scene b;
        b.camera = camera_z(Vec3(0.0, 0.0, -10.0));
        b.objects.push_back(sphere(Vec3(0.0, 2.0, 0.0), 1.0, texture(RGBFT{RGB(1.0), 0.0, 0.0}, emissive(1.0))));
        b.settings.radiosity.enabled = true;
        const trace::RenderScene rb(b);
        trace::RenderSettings sb;
        sb.width = sb.height = 4;
        sb.radiosity_reference = 4000;
        const trace::Integrator ib(rb, sb);
        trace::RayCounts counts;
        trace::TraceContext ctx;
        ctx.counts = &counts;
        const Vec3 up(0.0, 1.0, 0.0);
        const RGB e = ib.radiosity()->ambient(ib, Vec3(0.0), up, up, 1.0, ctx);
        CHECK(e.g == Approx(0.25).epsilon(0.01));  // sin^2 a = (1/2)^2
        CHECK(ctx.rad.local == nullptr);             // nothing cached
    }
}

TEST_CASE("radiosity reference mode: the same image for any thread count, near the cached one", "[radiosity]") {
    Scene s;
    s.camera = camera_z(Vec3(0.0, 1.0, -4.5));
    const auto red = texture(RGBFT{RGB(0.8, 0.1, 0.1), 0.0, 0.0}, matte(0.7, 0.0));
    const auto white = texture(RGBFT{RGB(0.8), 0.0, 0.0}, matte(0.7, 0.0));
    s.objects.push_back(plane(Vec3(0.0, 1.0, 0.0), 0.0, white));
    s.objects.push_back(plane(Vec3(0.0, -1.0, 0.0), -3.0, white));
    s.objects.push_back(plane(Vec3(1.0, 0.0, 0.0), -1.5, red));
    s.objects.push_back(plane(Vec3(0.0, 0.0, -1.0), -2.0, white));
    Light l;
    l.location = Vec3(0.0, 2.8, 0.0);
    l.color = RGB(1.0);
    s.lights.push_back(l);
    s.settings.radiosity.enabled = true;
    s.settings.radiosity.count = 100;
    s.settings.radiosity.error_bound = 0.5;
    s.settings.radiosity.recursion_limit = 1;
    const trace::RenderScene rs(s);
    auto render_with = [&](int threads, int reference) {
        trace::RenderSettings st;
        st.width = 24;
        st.height = 18;
        st.progress = false;
        st.threads = threads;
        st.radiosity_reference = reference;
        return trace::render(rs, st).image;
    };
    const trace::Image one = render_with(1, 256), two = render_with(2, 256), cached = render_with(1, 0);
    size_t differ = 0;
    double ref_sum = 0.0, cached_sum = 0.0;
    for (size_t i = 0; i < one.color.size(); ++i) {
        differ += one.color[i] != two.color[i];
        ref_sum += grey(one.color[i]);
        cached_sum += grey(cached.color[i]);
    }
    CHECK(differ == 0);
    // one bounce: the cache interpolates the same integral the reference estimates
    CHECK(cached_sum == Approx(ref_sum).epsilon(0.05));
}
