// trace() on an isosurface alone gives POV-Ray 3.7's points and normals: the lone query is
// POV-Ray's own root search (tracer/geometry/isosurface.cpp, docs/functions.md). The values
// are what POV-Ray 3.7.0.10 printed for this scene (the points are the far ends of POV-Ray's
// last subdivision intervals, so the secant root the CSG search uses would not give them).
#include <catch2/catch.hpp>

#include <array>
#include <map>
#include <sstream>
#include <string>

#include "helpers.hpp"

using test_parser::parse;

namespace {
const char* kScene =
        "#version 3.7;\n"
        "#include \"functions.inc\"\n"
        "#declare Ground = isosurface {\n"
        "  function { y - f_snoise3d(x/7, 0, z/2)*0.5 }\n"
        "  max_gradient 1.1\n"
        "  contained_by { box { <-100,-3,-100>, <100,1,100> } }\n"
        "}\n"
        "#declare Rock = isosurface {\n"
        "  function { f_r(x, y, z) - 1 + f_noise3d(x, y, z)*0.5 }\n"
        "  contained_by { sphere { 0, 1 } }\n"
        "  scale <1.5, 0.9, 2> rotate y*30\n"
        "}\n"
        "#declare Open = isosurface {\n"
        "  function { x*x + z*z - 0.25 }\n"
        "  open\n"
        "  contained_by { box { -1, 1 } }\n"
        "}\n"
        "#macro P(Name, Obj, Start, Dir)\n"
        "  #local Nrm = <0,0,0>;\n"
        "  #local Hit = trace(Obj, Start, Dir, Nrm);\n"
        "  #debug concat(Name, \" \", vstr(3, Hit, \" \", 0, 12), \"\\n\")\n"
        "  #debug concat(Name, \"n \", vstr(3, Nrm, \" \", 0, 12), \"\\n\")\n"
        "#end\n"
        "P(\"g1\", Ground, <0.3, 10, -0.7>, -y)\n"
        "P(\"g2\", Ground, <-5.1, 10, 3.3>, -y)\n"
        "P(\"g3\", Ground, <12.25, 10, -8.5>, <0.3, -1, 0.2>)\n"
        "P(\"r1\", Rock, <0, 0, -5>, z)\n"
        "P(\"r2\", Rock, <0.4, 0.2, -5>, <0, 0, 1>)\n"
        "P(\"r3\", Rock, <3, 2, 1>, <-3, -2, -1>)\n"
        "P(\"r4\", Rock, <0, 0, 0>, <0.2, 0.1, 1>)\n"
        "P(\"o1\", Open, <-2, 0.1, 0.05>, x)\n"
        "P(\"o2\", Open, <0, 0.2, 0>, x)\n"
        "P(\"o3\", Open, <0, 5, 0.1>, -y)\n";

struct Expected {
    const char* name;
    double p[3], n[3];
};
}  // namespace

TEST_CASE("trace on a lone isosurface gives POV-Ray's points and normals", "[functions][isosurface]") {
    const auto parsed = parse(kScene);
    std::map<std::string, std::array<double, 3>> got;
    for (const std::string& m : parsed.messages) {
        std::istringstream in(m);
        std::string name;
        std::array<double, 3> v{};
        if (in >> name >> v[0] >> v[1] >> v[2]) got[name] = v;
    }
    const Expected expected[] = {
        {"g1", {0.300000000000, -0.282226562500, -0.700000000000}, {-0.031346143860, 0.997805646855, -0.058320754190}},
        {"g2", {-5.100000000000, 0.180664062500, 3.300000000000}, {0.051645351723, 0.995443055334, 0.080161594505}},
        {"g3", {15.225976562500, 0.080078125000, -6.516015625000}, {-0.044898710816, 0.994533092399, 0.094276369739}},
        {"r1", {0.000000000000, 0.000000000000, -1.558344765586}, {0.256648122781, -0.089739650498, -0.962329744007}},
        {"r2", {0.400000000000, 0.200000000000, -1.335474489916}, {0.429172543014, 0.550364356030, -0.716177355083}},
        {"r3", {0.810251407831, 0.540167605221, 0.270083802610}, {0.428931897551, 0.900976019408, 0.065265915419}},
        {"r4", {0.273526747776, 0.136763373888, 1.367633738879}, {0.024483095909, 0.297078429296, 0.954539147894}},
        {"o1", {-0.497070312500, 0.100000000000, 0.050000000000}, {-0.994868570261, 0.000000000000, 0.101175727855}},
        {"o2", {0.500976562500, 0.200000000000, 0.000000000000}, {0.999999502940, 0.000000000000, 0.000997055075}},
        {"o3", {0.000000000000, 0.000000000000, 0.000000000000}, {0.000000000000, 0.000000000000, 0.000000000000}},
    };
    for (const Expected& e : expected) {
        INFO(e.name);
        REQUIRE(got.count(e.name) == 1);
        REQUIRE(got.count(std::string(e.name) + "n") == 1);
        const auto& p = got[e.name];
        const auto& n = got[std::string(e.name) + "n"];
        for (int k = 0; k < 3; ++k) {
            CHECK(p[std::size_t(k)] == Approx(e.p[k]).margin(2e-12));
            CHECK(n[std::size_t(k)] == Approx(e.n[k]).margin(2e-12));
        }
    }
}
