// Photon map files in POV-Ray 3.7's layout (tracer/render/photon_file.cpp, docs/photons.md).
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/unit/render/scene_helpers.hpp"
#include "tracer/geometry/render_scene.hpp"
#include "tracer/render/photon_file.hpp"

using namespace pov;
using namespace render_test;

TEST_CASE("photon files: POV-Ray's photon RGBE", "[photons]") {
    const float c[3] = {1.0f, 0.5f, 0.25f};
    unsigned char e[4];
    trace::photon_rgbe(c, e);
    // largest channel 1 = 0.5 * 2^1: mantissa bytes c * 0.5 * 256, exponent byte 1 + 250
    CHECK(int(e[0]) == 128);
    CHECK(int(e[1]) == 64);
    CHECK(int(e[2]) == 32);
    CHECK(int(e[3]) == 251);
    float back[3];
    trace::photon_colour(e, back);
    CHECK(back[0] == 1.0f);
    CHECK(back[1] == 0.5f);
    CHECK(back[2] == 0.25f);
    const float black[3] = {0.0f, 0.0f, 0.0f};
    trace::photon_rgbe(black, e);
    CHECK(int(e[3]) == 0);
    trace::photon_colour(e, back);
    CHECK(back[1] == 0.0f);
    // a dim photon: truncated to 8 bits against the brightest channel
    const float dim[3] = {3.1e-5f, 1.7e-5f, 0.0f};
    trace::photon_rgbe(dim, e);
    trace::photon_colour(e, back);
    CHECK(back[0] <= dim[0]);
    CHECK(back[0] > dim[0] * (1.0f - 1.0f / 128.0f));
    CHECK(std::abs(back[1] - dim[1]) <= dim[0] / 128.0f);
}

TEST_CASE("photon files: save and load keep positions, directions and colours", "[photons]") {
    std::vector<trace::Photon> photons;
    for (int i = 0; i < 50; ++i) {
        trace::Photon p;
        p.pos[0] = 0.25f * float(i);
        p.pos[1] = -1.5f + float(i) / 7.0f;
        p.pos[2] = 1e3f / float(i + 1);
        p.colour[0] = 0.001f * float(i + 1);
        p.colour[1] = 0.0005f * float(i);
        p.colour[2] = 0.002f;
        p.theta = static_cast<signed char>(i - 25);
        p.phi = static_cast<signed char>(3 * i - 70);
        p.axis = static_cast<unsigned char>(i % 3);
        photons.push_back(p);
    }
    const std::string path = (std::filesystem::temp_directory_path() / "povtrace_photon_file_test.ph").string();
    std::string error;
    REQUIRE(trace::save_photon_file(path, photons, error));
    CHECK(std::filesystem::file_size(path) == 4 + 50 * 20 + 4);  // POV-Ray's 20-byte records
    std::vector<trace::Photon> back;
    size_t media = 99;
    REQUIRE(trace::load_photon_file(path, back, media, error));
    CHECK(media == 0);
    REQUIRE(back.size() == photons.size());
    for (size_t i = 0; i < photons.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            CHECK(back[i].pos[k] == photons[i].pos[k]);
            const float big = std::max(photons[i].colour[0], std::max(photons[i].colour[1], photons[i].colour[2]));
            CHECK(std::abs(back[i].colour[k] - photons[i].colour[k]) <= big / 128.0f);
        }
        CHECK(back[i].theta == photons[i].theta);
        CHECK(back[i].phi == photons[i].phi);
    }

    SECTION("a file shorter than its count is refused") {
        std::string bytes;
        {
            std::ifstream f(path, std::ios::binary);
            bytes.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
        }
        {
            std::ofstream f(path, std::ios::binary | std::ios::trunc);
            f.write(bytes.data(), std::streamsize(4 + 10 * 20));
        }
        CHECK_FALSE(trace::load_photon_file(path, back, media, error));
        CHECK(error.find("shorter") != std::string::npos);
    }
    SECTION("an older file without the media count is read") {
        std::filesystem::resize_file(path, 4 + 50 * 20);
        REQUIRE(trace::load_photon_file(path, back, media, error));
        CHECK(back.size() == 50);
        CHECK(media == 0);
    }
    std::remove(path.c_str());
    CHECK_FALSE(trace::load_photon_file(path, back, media, error));
}

TEST_CASE("photon files: a loaded map gives the light of the map that was saved", "[photons]") {
    // a point light over a floor and a clear target slab (photons go straight through)
    Scene s;
    s.camera = camera_z(Vec3(0.0, 5.0, -10.0));
    Light l;
    l.location = Vec3(0.0, 10.0, 0.0);
    s.lights.push_back(l);
    Finish fin;
    fin.ambient = RGB(0.0);
    fin.diffuse = 1.0;
    s.objects.push_back(plane(Vec3(0.0, 1.0, 0.0), 0.0, texture(RGBFT(RGB(1.0), 0.0, 0.0), fin)));
    Object slab = box(Vec3(-1.0, 1.0, -1.0), Vec3(1.0, 1.2, 1.0), texture(RGBFT(RGB(1.0), 0.0, 1.0), Finish()));
    slab.flags.photons.target = true;
    slab.flags.photons.refraction = PhotonSwitch::On;
    s.objects.push_back(slab);
    s.settings.photons.enabled = true;
    s.settings.photons.spacing = 0.05;
    const std::string path = (std::filesystem::temp_directory_path() / "povtrace_photon_map_test.ph").string();
    std::remove(path.c_str());
    s.settings.photons.save_file = path;
    const trace::RenderScene shot_scene(s);
    const trace::ScenePhotons shot(shot_scene, 1);
    REQUIRE(shot.map().size() > 1000);
    REQUIRE(std::filesystem::exists(path));
    CHECK(std::filesystem::file_size(path) == 8 + 20 * shot.map().size());

    Scene again = s;
    again.settings.photons.save_file.clear();
    again.settings.photons.load_file = path;
    again.objects[1].flags.photons.target = false;  // nothing to shoot at: the map must come from the file
    const trace::RenderScene load_scene(again);
    const trace::ScenePhotons loaded(load_scene, 1);
    REQUIRE(loaded.map().size() == shot.map().size());
    const Vec3 up(0.0, 1.0, 0.0);
    for (const Vec3& at : {Vec3(0.0), Vec3(0.4, 0.0, -0.3), Vec3(-0.5, 0.0, 0.5), Vec3(4.0, 0.0, 4.0)}) {
        trace::PhotonGather g1, g2;
        const RGB a = shot.layer_light(fin, at, Vec3(0.0, -1.0, 0.0), up, up, RGB(1.0), 1.0, false, g1);
        const RGB b = loaded.layer_light(fin, at, Vec3(0.0, -1.0, 0.0), up, up, RGB(1.0), 1.0, false, g2);
        CHECK(b.g <= a.g + 1e-12);              // RGBE truncates
        CHECK(b.g >= a.g * (1.0 - 1.0 / 128.0)); // by less than one part in 128
    }
    std::remove(path.c_str());
    again.settings.photons.load_file = path;  // gone now: the render stops with an error
    const trace::RenderScene missing(again);
    CHECK_THROWS(trace::ScenePhotons(missing, 1));
}
