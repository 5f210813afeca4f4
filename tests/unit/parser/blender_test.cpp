#include <catch2/catch.hpp>

#include "helpers.hpp"

using namespace test_parser;

// The forms Blender 3.4's POV-Ray exporter (io_scene_pov) writes: its global_settings, radiosity and
// photons blocks, the camera with negative right, and declared default textures.
TEST_CASE("a Blender export parses", "[blender]") {
    auto p = parse(R"(#version 3.7;
#declare Default_texture = texture{pigment {rgb 0.8}}
global_settings { assumed_gamma 1.0 max_trace_level 5 radiosity { pretrace_start 0.08 pretrace_end 0.04 count 35 nearest_count 5 error_bound 1.8 recursion_limit 1 low_error_factor 0.5 gray_threshold 0 minimum_reuse 0.015 brightness 1 adc_bailout 0.01/2 normal off media off } ambient_light rgb<0,0,0> photons { spacing 0.003 } }
#declare CURFRAMENUM = 1;
background{rgbt<0.05, 0.05, 0.05, 1>}
camera { location <0,0,0> look_at <0,0,-1> right <-1.7777777777777777,0,0> up <0,1,0>
  angle 39.597752 rotate <-63.559296, 0.000001, -46.691945> translate <7.358891, -6.925791, 4.958309>
  aperture 0.25 blur_samples 8 64 variance 1/128 confidence 0.99 focal_point <0,0,0> }
light_source { <0,0,0> color srgb<1, 1, 1>
  area_light <0.1, 0, 0>,<0, 0.1, 0> 2, 2 area_illumination adaptive 1 jitter
  fade_power 2 matrix <1,0,0, 0,1,0, 0,0,1, 4.076245, 1.005454, 5.903862> }
light_source { <0,0,0> color srgb<1,0.9,0.8> spotlight falloff 22.5 radius 20 tightness 0 point_at <0,0,-1> shadowless
  matrix <1,0,0, 0,1,0, 0,0,1, 0,0,5> }
#default{ pigment{ color srgb 0.8 }}
#declare shader_Material = finish { brilliance 1 phong 0.1 phong_size 9.55
  diffuse 0.8, 0 ambient 1 emission 0 conserve_energy metallic
  reflection { rgb <0.2, 0.2, 0.2> metallic 0.5 fresnel 1 falloff 1 exponent 1 } }
#declare DATACube =
mesh2 {
vertex_vectors { 8, <1.000000,1.000000,1.000000>,<1.000000,1.000000,-1.000000>,<1.000000,-1.000000,1.000000>,<1.000000,-1.000000,-1.000000>,<-1.000000,1.000000,1.000000>,<-1.000000,1.000000,-1.000000>,<-1.000000,-1.000000,1.000000>,<-1.000000,-1.000000,-1.000000> }
normal_vectors { 6, <0,0,1>,<0,0,-1>,<1,0,0>,<-1,0,0>,<0,1,0>,<0,-1,0> }
uv_vectors { 4, <0,0>,<1,0>,<1,1>,<0,1> }
#declare MAT_Material = texture{ pigment {rgbft<0.8, 0.8, 0.8, 0, 0>} finish {shader_Material} }
texture_list { 1 texture{MAT_Material} }
face_indices { 2, <0,4,6>, 0,0,0, <0,6,2>, 0,0,0 }
normal_indices { 2, <0,0,0>, <0,0,0> }
uv_indices { 2, <0,1,2>, <0,2,3> }
interior { ior 1.000000 caustics 0.15 }
radiosity { importance 1 }
}
object { DATACube matrix <1,0,0, 0,1,0, 0,0,1, 0,0,0> hollow double_illuminate no_radiosity }
difference { object { DATACube } object { DATACube scale 0.5 translate x } inside_vector <0, 0, 1> }
)");
    CHECK(p.scene.objects.size() == 2);
    CHECK(p.scene.lights.size() == 2);
    CHECK(p.scene.lights[0].location.x == Approx(4.076245));
    CHECK(p.scene.lights[0].area);
    CHECK(p.scene.lights[0].area_illumination);
    CHECK(p.scene.lights[1].point_at.z == Approx(4.0));
    CHECK(p.scene.camera.aperture == 0.25);
    CHECK(p.scene.background.transmit == 1.0);
    CHECK(p.scene.settings.ambient_light == pov::RGB(0.0));
    const auto& m = *std::get<pov::Mesh>(p.scene.objects[0].geometry).data;
    CHECK(m.faces.size() == 2);
    CHECK(m.textures[0]->layers[0].finish->reflection.fresnel);
    // interior { caustics 0.15 }: POV-Ray keeps 45 N as the fake-caustics exponent (docs/photons.md)
    CHECK(p.scene.objects[0].interior->caustics == Approx(0.15 * 45.0));
    // the photons block is read (spacing 0.003)
    CHECK(p.scene.settings.photons.enabled);
    CHECK(p.scene.settings.photons.spacing == 0.003);
    // radiosity is read as written
    const pov::RadiositySettings& r = p.scene.settings.radiosity;
    CHECK(r.enabled);
    CHECK(r.pretrace_start == 0.08);
    CHECK(r.pretrace_end == 0.04);
    CHECK(r.count == 35);
    CHECK(r.nearest_count == 5);
    CHECK(r.error_bound == 1.8);
    CHECK(r.recursion_limit == 1);
    CHECK(r.adc_bailout == Approx(0.005));
    CHECK(!r.normal);
    CHECK(!r.media);
    CHECK(joined(p.messages).find("radiosity is not supported") == std::string::npos);
    CHECK(joined(p.messages).find("photons are not supported") == std::string::npos);
}

TEST_CASE("Blender's orthographic camera form", "[blender][camera]") {
    auto p = parse("camera { orthographic angle right <-4,0,0> up <0,2.25,0> location <0,0,10> look_at <0,0,0> }");
    // `angle` without a value: POV-Ray rescales right/up by |look_at - location| / |direction|
    CHECK(p.scene.camera.kind == pov::Camera::Kind::Orthographic);
    CHECK(glm::length(p.scene.camera.right) == Approx(40.0));
    CHECK(glm::length(p.scene.camera.up) == Approx(22.5));
}

TEST_CASE("interior caustics keeps 45 times its value, the old finish form keeps its own", "[blender][textures]") {
    // POV-Ray 3.7 multiplies interior{caustics c} by 45 when it reads it (its shadow rays use
    // 1 + |N.L|^(45 c)); finish{caustics c} (3.0 syntax) is moved to the interior unscaled.
    auto p = parse("sphere { 0, 1 pigment { rgbt 0.9 } interior { caustics 0.15 } }\n"
                   "sphere { 0, 1 pigment { rgbt 0.9 } finish { caustics 0.15 } }");
    REQUIRE(p.scene.objects.size() == 2);
    CHECK(p.scene.objects[0].interior->caustics == Approx(6.75));
    CHECK(p.scene.objects[1].interior->caustics == Approx(0.15));
}

TEST_CASE("an object's radiosity{} and no_radiosity are read silently without global radiosity", "[blender]") {
    // Blender's exporter writes `radiosity { importance 0.5 }` in every mesh; POV-Ray does not
    // warn about it when the scene has no global radiosity (the exporter's radiosity off).
    auto p = parse("#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
                   "sphere { 0, 1 pigment { rgb 1 } radiosity { importance 0.5 } no_radiosity }\n"
                   "mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } face_indices { 1, <0,1,2> }\n"
                   "  radiosity { importance 1 } }");
    CHECK(p.scene.objects.size() == 2);
    CHECK(p.messages.empty());
}

TEST_CASE("an area light without `adaptive` samples its whole grid, as POV-Ray 3.7", "[blender][lights]") {
    // Blender's exporter writes no `adaptive` for its default (constant jittered, jitter off)
    // area lamps: POV-Ray's default level is 100, not 0 (which tests only the four corners).
    auto p = parse("light_source { <0, 5, 0> rgb 1 area_light <2,0,0>, <0,0,1> 7, 3 area_illumination }\n"
                   "light_source { <0, 5, 0> rgb 1 area_light <2,0,0>, <0,0,1> 7, 3 adaptive 0 }");
    REQUIRE(p.scene.lights.size() == 2);
    CHECK(p.scene.lights[0].area_light.adaptive == 100);
    CHECK(p.scene.lights[0].area_illumination);
    CHECK(p.scene.lights[1].area_light.adaptive == 0);
    CHECK_FALSE(p.scene.lights[1].area_illumination);
}
