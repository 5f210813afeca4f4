#include <catch2/catch.hpp>

#include "helpers.hpp"

using namespace test_parser;
using pov::Vec3;

namespace {
const pov::Object& only(const Parsed& p) {
    REQUIRE(p.scene.objects.size() == 1);
    return p.scene.objects[0];
}
}  // namespace

TEST_CASE("each shape keyword builds its geometry", "[objects]") {
    {
        auto p = parse("box { <-1, -2, -3>, <1, 2, 3> }");
        const auto& b = std::get<pov::Box>(only(p).geometry);
        CHECK(b.corner1 == Vec3(-1, -2, -3));
        CHECK(b.corner2 == Vec3(1, 2, 3));
    }
    {
        auto p = parse("cylinder { <0, 0, 0>, <0, 2, 0>, 0.5 open }");
        const auto& c = std::get<pov::Cylinder>(only(p).geometry);
        CHECK(c.cap == Vec3(0, 2, 0));
        CHECK(c.radius == 0.5);
        CHECK(c.open);
    }
    {
        auto p = parse("cone { <0, 0, 0>, 1, <0, 3, 0>, 0.25 }");
        const auto& c = std::get<pov::Cone>(only(p).geometry);
        CHECK(c.base_radius == 1.0);
        CHECK(c.cap_radius == 0.25);
        CHECK_FALSE(c.open);
    }
    {
        auto p = parse("plane { <0, 1, 0>, -1 }");
        const auto& pl = std::get<pov::Plane>(only(p).geometry);
        CHECK(pl.normal == Vec3(0, 1, 0));
        CHECK(pl.distance == -1.0);
    }
    {
        auto p = parse("torus { 2, 0.5 sturm }");
        const auto& t = std::get<pov::Torus>(only(p).geometry);
        CHECK(t.major == 2.0);
        CHECK(t.minor == 0.5);
        CHECK(t.sturm);
    }
    {
        auto p = parse("disc { <0, 1, 0>, y, 2, 0.5 }");
        const auto& d = std::get<pov::Disc>(only(p).geometry);
        CHECK(d.radius == 2.0);
        CHECK(d.hole_radius == 0.5);
    }
    {
        auto p = parse("triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> }");
        CHECK(std::get<pov::Triangle>(only(p).geometry).p[1] == Vec3(1, 0, 0));
    }
    {
        auto p = parse("smooth_triangle { <0, 0, 0>, z, <1, 0, 0>, y, <0, 1, 0>, x }");
        const auto& t = std::get<pov::SmoothTriangle>(only(p).geometry);
        CHECK(t.n[0] == Vec3(0, 0, 1));
        CHECK(t.n[2] == Vec3(1, 0, 0));
    }
    {
        auto p = parse("polygon { 4, <0, 0>, <1, 0>, <1, 1>, <0, 1> }");
        const auto& pg = std::get<pov::Polygon>(only(p).geometry);
        REQUIRE(pg.points.size() == 4);
        CHECK(pg.points[2] == Vec3(1, 1, 0));
    }
    {
        auto p = parse("mesh { triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> } "
                       "smooth_triangle { <0, 0, 0>, z, <1, 0, 0>, z, <0, 0, 1>, z texture { pigment { rgb 1 } } } "
                       "inside_vector y }");
        const auto& m = *std::get<pov::Mesh>(only(p).geometry).data;
        CHECK(m.faces.size() == 2);
        CHECK(m.vertices.size() == 6);
        CHECK(m.faces[0].n[0] == -1);
        CHECK(m.faces[1].n[2] >= 0);
        CHECK(m.faces[1].tex[0] == 0);
        CHECK(m.faces[0].tex[0] == -1);
        CHECK(m.has_inside_vector);
    }
}

TEST_CASE("mesh2 as Blender writes it", "[objects][mesh]") {
    auto p = parse(R"(
#declare DATACube =
mesh2 {
vertex_vectors { 4, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0> }
normal_vectors { 1, <0,0,-1> }
uv_vectors { 4, <0,0>, <1,0>, <1,1>, <0,1> }
#declare MAT_Material = texture{ pigment { rgb <1,0,0> } }
texture_list { 2 texture{MAT_Material} texture{ pigment { rgb <0,0,1> } } }
face_indices { 2, <0,1,2>, 0,0,0, <0,2,3>, 1,0,1 }
normal_indices { 2, <0,0,0>, <0,0,0> }
uv_indices { 2, <0,1,2>, <0,2,3> }
inside_vector <0,0,1>
}
object { DATACube matrix <1,0,0, 0,1,0, 0,0,1, 5,0,0> }
)");
    const auto& o = only(p);
    const auto& m = *std::get<pov::Mesh>(o.geometry).data;
    REQUIRE(m.faces.size() == 2);
    CHECK(m.faces[1].v[2] == 3);
    CHECK(m.faces[1].tex[0] == 1);
    CHECK(m.faces[1].tex[1] == 0);
    CHECK(m.faces[1].tex[2] == 1);
    CHECK(m.faces[0].n[1] == 0);
    CHECK(m.faces[1].uv[2] == 3);
    CHECK(m.textures.size() == 2);
    CHECK(m.textures[0]->layers[0].pigment->color.rgb == pov::RGB(1, 0, 0));
    CHECK(m.has_inside_vector);
    CHECK(o.transform.point(Vec3(0)) == Vec3(5, 0, 0));
}

TEST_CASE("transforms compose in the order written", "[objects][transforms]") {
    // rotate then translate: x -> y -> y + (1,0,0)
    auto p = parse("sphere { 0, 1 rotate <0, 0, 90> translate <1, 0, 0> }");
    const Vec3 q = only(p).transform.point(Vec3(1, 0, 0));
    CHECK(q.x == Approx(1.0));
    CHECK(q.y == Approx(1.0));
    CHECK(q.z == Approx(0.0).margin(1e-12));
    // translate then rotate: (1,0,0) + x = (2,0,0) -> (0,2,0)
    auto r = parse("sphere { 0, 1 translate x rotate 90*z }");
    const Vec3 s = only(r).transform.point(Vec3(1, 0, 0));
    CHECK(s.x == Approx(0.0).margin(1e-12));
    CHECK(s.y == Approx(2.0));
    auto t = parse("#declare T = transform { scale 2 translate y } sphere { 0, 1 transform T transform { T inverse } }");
    const Vec3 u = only(t).transform.point(Vec3(1, 1, 1));
    CHECK(u.x == Approx(1.0));
    CHECK(u.y == Approx(1.0));
    auto m = parse("sphere { 0, 1 matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 2, 3> scale <1, 2, 1> }");
    CHECK(only(m).transform.point(Vec3(0)) == Vec3(1, 4, 3));
    // object { Ident } keeps the declared transform and adds more
    auto o = parse("#declare S = sphere { 0, 1 translate x } object { S translate y }");
    CHECK(only(o).transform.point(Vec3(0)) == Vec3(1, 1, 0));
}

TEST_CASE("CSG, inverse, clipped_by and flags", "[objects][csg]") {
    auto p = parse("difference { box { -1, 1 } sphere { 0, 1.2 } translate x no_shadow hollow double_illuminate }");
    const auto& o = only(p);
    const auto& c = std::get<pov::Csg>(o.geometry);
    CHECK(c.op == pov::CsgOp::Difference);
    CHECK(c.children.size() == 2);
    CHECK(o.flags.no_shadow);
    CHECK(o.flags.hollow);
    CHECK(o.flags.double_illuminate);
    CHECK(std::get<pov::Csg>(parse("merge { sphere { 0, 1 } sphere { x, 1 } }").scene.objects[0].geometry).op == pov::CsgOp::Merge);
    CHECK(std::get<pov::Csg>(parse("intersection { sphere { 0, 1 } sphere { x, 1 } }").scene.objects[0].geometry).op == pov::CsgOp::Intersection);
    CHECK(parse("sphere { 0, 1 inverse }").scene.objects[0].inverse);
    CHECK_FALSE(parse("sphere { 0, 1 hollow off }").scene.objects[0].flags.hollow);
    // clipped_by objects are stored in the object's space: written after `translate x`
    // at world x=1, the clip box sits at the object's origin
    auto q = parse("sphere { 0, 1 translate x clipped_by { box { <0, -1, -1>, <2, 1, 1> } } }");
    const auto& clip = only(q).clipped_by.at(0);
    CHECK(clip.transform.point(Vec3(0)) == Vec3(-1, 0, 0));
    CHECK(only(q).transform.then(clip.transform).point(Vec3(0)) == Vec3(0));
}

TEST_CASE("several clipped_by and bounded_by blocks add up, materials give each object its own interior", "[objects][csg]") {
    // POV-Ray keeps every clipped_by block (the object is cut by all of them).
    auto p = parse("sphere { 0, 1 clipped_by { plane { y, 0 } } clipped_by { plane { x, 0 } } "
                   "bounded_by { box { -1, 1 } } bounded_by { sphere { 0, 2 } } }");
    CHECK(only(p).clipped_by.size() == 2);
    CHECK(only(p).bounded_by.size() == 2);
    auto m = parse("#declare M = material { interior { ior 1.5 } }\n"
                   "sphere { 0, 1 material { M } } sphere { 0, 0.5 material { M } }");
    REQUIRE(m.scene.objects.size() == 2);
    REQUIRE(m.scene.objects[0].interior);
    CHECK(m.scene.objects[0].interior->ior == Approx(1.5));
    CHECK(m.scene.objects[0].interior != m.scene.objects[1].interior);
}

TEST_CASE("textures: layering, object pigment/finish, transforms, #default", "[objects][textures]") {
    // layers are stored top first: the texture written last
    auto p = parse("sphere { 0, 1 texture { pigment { rgb <1, 0, 0> } } texture { pigment { rgbt <0, 0, 1, 0.5> } } }");
    const auto& t = *only(p).texture;
    REQUIRE(t.layers.size() == 2);
    CHECK(t.layers[0].pigment->color.rgb == pov::RGB(0, 0, 1));
    CHECK(t.layers[1].pigment->color.rgb == pov::RGB(1, 0, 0));
    auto l = parse("#declare L = texture { pigment { rgb 1 } } texture { pigment { rgbf <1, 0, 0, 1> } } sphere { 0, 1 texture { L } }");
    CHECK(only(l).texture->layers.size() == 2);
    CHECK(only(l).texture->layers[0].pigment->color.filter == 1.0);

    // pigment{} / finish{} on the object modify its texture
    auto q = parse("sphere { 0, 1 pigment { rgb <0, 1, 0> } finish { phong 0.7 ambient 0.2 diffuse 0.8, 0.1 } }");
    const auto& layer = only(q).texture->layers[0];
    CHECK(layer.pigment->color.rgb == pov::RGB(0, 1, 0));
    CHECK(layer.finish->phong == Approx(0.7));
    CHECK(layer.finish->ambient == pov::RGB(0.2));
    CHECK(layer.finish->diffuse == Approx(0.8));
    CHECK(layer.finish->diffuse_back == Approx(0.1));
    CHECK(layer.finish->phong_size == 40.0);  // POV-Ray default kept

    // a pattern attached before a transform moves with the object; one attached after does not
    auto r = parse("union { sphere { 0, 1 pigment { checker rgb 1 rgb 0 } } translate <3, 0, 0> pigment { gradient y } }");
    const auto& u = only(r);
    const auto& child = std::get<pov::Csg>(u.geometry).children[0];
    const auto& cw = child.texture->layers[0].pigment->pattern.warps;
    REQUIRE(cw.size() == 1);
    CHECK(cw[0].transform.point(Vec3(0)) == Vec3(3, 0, 0));
    CHECK(u.texture->layers[0].pigment->pattern.warps.empty());

    // untextured objects get the #default texture in force; CSG children stay null (inherit)
    auto d = parse("#default { finish { ambient 0.3 } pigment { rgb 0.5 } } union { sphere { 0, 1 } sphere { x, 1 } }");
    CHECK(only(d).texture->layers[0].finish->ambient == pov::RGB(0.3));
    CHECK(only(d).texture->layers[0].pigment->color.rgb == pov::RGB(0.5));
    CHECK(std::get<pov::Csg>(only(d).geometry).children[0].texture == nullptr);
    auto b = parse("sphere { 0, 1 }");
    CHECK(only(b).texture->layers[0].pigment->color.rgb == pov::RGB(0));  // POV-Ray: black
    CHECK(only(b).texture->layers[0].finish->diffuse == 0.6);
}

TEST_CASE("finish, interior and material blocks", "[objects][textures]") {
    auto p = parse(R"(
#declare F = finish { reflection { rgb <0.1, 0.2, 0.3> metallic 0.5 fresnel 1 falloff 2 exponent 3 } metallic conserve_energy }
sphere { 0, 1 material { texture { pigment { rgbf <1, 1, 1, 0.9> } finish { F specular 0.4 roughness 0.01 } }
                         interior { ior 1.5 fade_distance 2 fade_power 1001 fade_color rgb <0, 1, 0> dispersion 1.02 dispersion_samples 9 caustics 0.15 } } }
)");
    const auto& o = only(p);
    const auto& f = *o.texture->layers[0].finish;
    CHECK(f.reflection.max == pov::RGB(0.1, 0.2, 0.3));
    CHECK(f.reflection.min == pov::RGB(0.0));  // fresnel with one colour: min 0
    CHECK(f.reflection.fresnel);
    CHECK(f.reflection.falloff == 2.0);
    CHECK(f.reflection.exponent == 3.0);
    CHECK(f.reflection.metallic == 0.5);
    CHECK(f.metallic == 1.0);
    CHECK(f.conserve_energy);
    CHECK(f.specular == Approx(0.4));
    REQUIRE(o.interior);
    CHECK(o.interior->ior == 1.5);
    CHECK(o.interior->fade_power == 1001.0);
    CHECK(o.interior->fade_color == pov::RGB(0, 1, 0));
    CHECK(o.interior->dispersion_samples == 9);
    // albedo: POV-Ray turns the value into its factor at the end of the finish block
    auto al = parse("sphere { 0, 1 finish { diffuse albedo 0.6 brilliance 3 phong albedo 0.5 phong_size 9 crand 0.1 } }");
    CHECK(only(al).texture->layers[0].finish->diffuse == Approx(1.2));
    CHECK(only(al).texture->layers[0].finish->phong == Approx(2.5));
    CHECK(only(al).texture->layers[0].finish->crand == Approx(0.1));
    auto q = parse("sphere { 0, 1 finish { reflection 0.25 } }");
    CHECK(only(q).texture->layers[0].finish->reflection.min == pov::RGB(0.25));
    CHECK(only(q).texture->layers[0].finish->reflection.max == pov::RGB(0.25));
}

TEST_CASE("unsupported patterns are errors only when used", "[objects][textures][errors]") {
    CHECK_NOTHROW(parse("#declare P = pigment { pavement color_map { [0 rgb 0] [1 rgb 1] } }\nsphere { 0, 1 }"));
    const std::string e = parse_error("#declare P = pigment { pavement }\n#declare Q = P;\nsphere { 0, 1 pigment { Q } }");
    CHECK(e.find("test.pov:1:24: error: pigment pattern 'pavement' is not supported yet") != std::string::npos);
    CHECK(parse_error("sphere { 0, 1 normal { pavement 0.5 } }").find("normal pattern 'pavement' is not supported yet") != std::string::npos);
    // inside a pigment_map entry and a texture_map entry
    CHECK(parse_error("sphere { 0, 1 pigment { bozo pigment_map { [0 rgb 1] [1 pavement scale 2] } } }").find("test.pov:1:57: error: pigment pattern 'pavement' is not supported yet") != std::string::npos);
    CHECK(parse_error("sphere { 0, 1 texture { bozo texture_map { [0 pigment { rgb 1 }] [1 pigment { pavement }] } } }").find("pigment pattern 'pavement' is not supported yet") != std::string::npos);
    // tiling and material_map are drawn now
    CHECK_NOTHROW(parse("sphere { 0, 1 pigment { tiling 20 } normal { tiling 3, 0.5 } }"));
    CHECK(parse_error("sphere { 0, 1 pigment { tiling 0 } }").find("Tiling number must be between 1 and 27") != std::string::npos);
    CHECK(parse_error("sphere { 0, 1 finish { subsurface { translucency 0.3 } } }").find("finish 'subsurface' is not supported yet") != std::string::npos);
    CHECK(parse("sphere { 0, 1 normal { } }").scene.objects[0].texture->layers[0].normal == nullptr);
    // a blob component's texture is reported where it is written, also in a declaration
    CHECK(parse_error("#declare Q = blob { sphere { 0, 1, 1 pigment { rgb 1 } } }\nsphere { 0, 1 }").find("test.pov:1:38: error: blob component textures is not supported yet") != std::string::npos);
    CHECK(parse_error("#declare Q = blob { sphere { 0, 1, 1 pigment { rgb 1 } } }\nunion { object { Q } sphere { 0, 1 } }").find("test.pov:1:38: error: blob component textures is not supported yet") != std::string::npos);
    CHECK_NOTHROW(parse("sky_sphere { pigment { rgb 1 } }"));  // supported now (parser/atmosphere.cpp)
    // photons are ignored with one warning; radiosity is read (parser/radiosity.cpp)
    auto p = parse("global_settings { radiosity { brightness 1 } photons { count 100 } } sphere { 0, 1 photons { target } no_radiosity radiosity { importance 1 } }");
    CHECK(joined(p.messages).find("photons") != std::string::npos);
    CHECK(joined(p.messages).find("radiosity is not supported") == std::string::npos);
    CHECK(p.scene.settings.radiosity.enabled);
    CHECK(p.scene.objects[0].flags.no_radiosity);
}

TEST_CASE("lights store world-space values", "[objects][lights]") {
    auto p = parse(R"(
light_source { <0, 0, 0> color rgb <1, 0.5, 0.25> spotlight point_at <0, -1, 0> radius 10 falloff 20 tightness 5 translate <0, 10, 0> }
light_source { <1, 2, 3>, 1 parallel shadowless fade_distance 5 fade_power 2 }
light_source { 0, rgb 1 area_light <2, 0, 0>, <0, 0, 2>, 3, 4 adaptive 1 jitter circular orient rotate 90*y }
union { sphere { 0, 1 } light_source { <0, 1, 0> rgb 1 } translate x }
)");
    REQUIRE(p.scene.lights.size() == 4);
    const auto& s = p.scene.lights[0];
    CHECK(s.location == Vec3(0, 10, 0));
    CHECK(s.point_at == Vec3(0, 9, 0));
    CHECK(s.spotlight);
    CHECK(s.radius == 10.0);
    CHECK(s.falloff == 20.0);
    CHECK(s.tightness == 5.0);
    CHECK(s.color == pov::RGB(1, 0.5, 0.25));
    CHECK(p.scene.lights[1].parallel);
    CHECK(p.scene.lights[1].shadowless);
    CHECK(p.scene.lights[1].fade_power == 2.0);
    const auto& a = p.scene.lights[2];
    CHECK(a.area);
    CHECK(a.area_light.size1 == 3);
    CHECK(a.area_light.size2 == 4);
    CHECK(a.area_light.adaptive == 1);
    CHECK(a.area_light.jitter);
    CHECK(a.area_light.axis1.z == Approx(-2.0));  // x rotated 90 about y
    CHECK(p.scene.lights[3].location == Vec3(1, 1, 0));
    CHECK(p.scene.objects.size() == 1);
}

TEST_CASE("orient makes an area light circular, as in POV-Ray", "[objects][lights]") {
    auto p = parse(R"(
light_source { 0, rgb 1 area_light x, z, 5, 5 orient }
light_source { 0, rgb 1 area_light x, z, 1, 4 orient }
light_source { 0, rgb 1 area_light x, z, 5, 5 }
)");
    REQUIRE(p.scene.lights.size() == 3);
    CHECK(p.scene.lights[0].area_light.orient);
    CHECK(p.scene.lights[0].area_light.circular);   // made circular
    CHECK(p.scene.lights[1].area_light.orient);
    CHECK_FALSE(p.scene.lights[1].area_light.circular);  // one point along axis 1: not circular
    CHECK_FALSE(p.scene.lights[2].area_light.circular);
}

TEST_CASE("background and global_settings", "[objects]") {
    auto p = parse("global_settings { assumed_gamma 1.0 max_trace_level 10 adc_bailout 0.01 ambient_light rgb 0.5 } background { rgbt <0.1, 0.2, 0.3, 0.4> }");
    CHECK(*p.scene.settings.assumed_gamma == 1.0);
    CHECK(p.scene.settings.max_trace_level == 10);
    CHECK(p.scene.settings.adc_bailout == 0.01);
    CHECK(p.scene.settings.ambient_light == pov::RGB(0.5));
    CHECK(p.scene.background.transmit == Approx(0.4));
    auto d = parse("sphere { 0, 1 }");
    CHECK(d.scene.background.transmit == 1.0);  // POV-Ray default: transparent black
    CHECK(joined(d.messages).find("no #version") != std::string::npos);
}

TEST_CASE("object errors name the location", "[objects][errors]") {
    CHECK(parse_error("sphere { 0, 1 translate }").find("test.pov:1:25: error: expected an expression, found '}'") != std::string::npos);
    CHECK(parse_error("sphere { 0, 1 frobble }").find("test.pov:1:15: error: undefined identifier 'frobble'") != std::string::npos);
    CHECK(parse_error("sphere { 0, 1 } }").find("test.pov:1:17: error: unmatched '}'") != std::string::npos);
    CHECK(parse_error("blob { sphere { 0, 1, 1 pigment { rgb 1 } } }").find("test.pov:1:25: error: blob component textures is not supported yet") != std::string::npos);
}

TEST_CASE("finish { F } shares F, anything after F in the block makes a changed copy", "[textures]") {
    auto p = parse("#declare F = finish { phong 0.5 phong_size 10 }\n"
                   "sphere { 0, 1 finish { F } }\n"
                   "sphere { 0, 1 finish { F phong 0.25 } }\n"
                   "sphere { 0, 1 finish { phong 0.75 F } }\n"  // F replaces what came before it
                   "sphere { 0, 1 finish { F } }\n");
    REQUIRE(p.scene.objects.size() == 4);
    const auto fin = [&](std::size_t i) { return p.scene.objects[i].texture->layers.front().finish; };
    CHECK(fin(0)->phong == 0.5);
    CHECK(fin(1)->phong == 0.25);
    CHECK(fin(1)->phong_size == 10.0);
    CHECK(fin(2)->phong == 0.5);
    CHECK(fin(3)->phong == 0.5);  // F itself was not changed by the second sphere
    CHECK(fin(0) == fin(3));      // one shared finish, not a copy per object
}

TEST_CASE("quadric: the four coefficient groups in POV-Ray's order, commas optional", "[objects]") {
    auto p = parse("quadric { <1, 2, 3>, <4, 5, 6>, <7, 8, 9>, -10 }\nquadric { <1,1,0> <0,0,0> <0,0,0>, -1 translate x }");
    REQUIRE(p.scene.objects.size() == 2);
    const auto* q = std::get_if<pov::Quadric>(&p.scene.objects[0].geometry);
    REQUIRE(q != nullptr);
    CHECK(q->squares == pov::Vec3(1, 2, 3));
    CHECK(q->mixed == pov::Vec3(4, 5, 6));
    CHECK(q->linear == pov::Vec3(7, 8, 9));
    CHECK(q->constant == -10.0);
    const auto* q2 = std::get_if<pov::Quadric>(&p.scene.objects[1].geometry);
    REQUIRE(q2 != nullptr);
    CHECK(q2->constant == -1.0);
    CHECK(parse_error("quadric { <1, 1, 1>, <0, 0, 0>, <0, 0, 0> }").find("test.pov:1:") != std::string::npos);
}
