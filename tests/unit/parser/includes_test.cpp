#include <catch2/catch.hpp>
#include <string>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "helpers.hpp"
#include "skip.hpp"

using namespace test_parser;

namespace {
bool have_povray_includes() {
    for (const auto& d : pov::parse::default_library_paths())
        if (std::filesystem::exists(std::filesystem::path(d) / "colors.inc")) return true;
    return false;
}
}  // namespace

TEST_CASE("POV-Ray's standard include files load", "[includes]") {
    if (!have_povray_includes()) {
        test_support::skip_test("POV-Ray include files not installed (Debian package povray-includes)");
        return;
    }
    for (const char* f : {"colors.inc", "finish.inc", "textures.inc", "glass.inc", "metals.inc", "golds.inc",
                          "consts.inc", "woods.inc", "stones.inc"}) {
        INFO(f);
        // stones.inc uses colour names from colors.inc, as in POV-Ray
        const std::string text = std::string("#version 3.7;\nglobal_settings { assumed_gamma 1 }\n#include \"colors.inc\"\n#include \"") + f +
                                 "\"\nsphere { 0, 1 pigment { Red } }\n";
        Parsed p;
        REQUIRE_NOTHROW(p = parse(text));
        CHECK(p.scene.objects.size() == 1);
        CHECK(p.scene.version == 3.7);  // the include files restore the version they change
    }
    // values from the include files arrive intact
    auto p = parse("#include \"colors.inc\"\n#include \"glass.inc\"\nsphere { 0, 1 pigment { Col_Glass_Ruby } interior { I_Glass1 } }");
    const auto& c = p.scene.objects[0].texture->layers[0].pigment->color;
    CHECK(c.rgb == pov::RGB(0.9, 0.1, 0.2));
    CHECK(c.filter == Approx(0.8));
    CHECK(p.scene.objects[0].interior->ior == Approx(1.5));
    // a colour macro from colors.inc (uses #switch/#range, ?: and .red)
    auto h = parse("#include \"colors.inc\"\nsphere { 0, 1 pigment { rgb CH2RGB(120) } }");
    CHECK(h.scene.objects[0].texture->layers[0].pigment->color.rgb.g == Approx(1.0));
    // textures.inc's pigments are patterns with colour maps (Jade: marble, turbulence 1.8)
    auto j = parse("#include \"textures.inc\"\nsphere { 0, 1 pigment { Jade } }");
    const auto& jade = *j.scene.objects[0].texture->layers[0].pigment;
    CHECK(jade.pattern.type == pov::PatternType::marble);
    CHECK(jade.pattern.turbulence.amount.x == Approx(1.8));
    CHECK(jade.map.entries.size() >= 2);
}

TEST_CASE("include search: scene folder, +L paths, .inc added", "[includes]") {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("povtrace_parser_inc_test-" + std::to_string(::getpid()));
    fs::create_directories(dir / "lib");
    std::ofstream(dir / "lib" / "mine.inc") << "#declare R = 2;\n";
    std::ofstream(dir / "scene.pov") << "#include \"mine\"\nsphere { 0, R }\n";
    pov::parse::ParseOptions opt;
    opt.library_paths = {(dir / "lib").string()};
    opt.message_sink = [](const std::string&) {};
    const pov::Scene s = pov::parse::load_scene((dir / "scene.pov").string(), opt);
    CHECK(std::get<pov::Sphere>(s.objects[0].geometry).radius == 2.0);
    opt.library_paths.clear();
    try {
        pov::parse::load_scene((dir / "scene.pov").string(), opt);
        FAIL("expected an error");
    } catch (const pov::SceneError& e) {
        CHECK(e.format().find("scene.pov:1:1: error: cannot find include file \"mine\"") != std::string::npos);
    }
    fs::remove_all(dir);
}
