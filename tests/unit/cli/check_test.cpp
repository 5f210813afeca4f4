// povtrace --check, end to end: one line per unsupported feature on stdout, exit 0/1/2; a
// render of the same scene still stops at the first feature with the normal error.
#include <catch2/catch.hpp>

#include "cli_helpers.hpp"

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using namespace povtrace::test;

namespace {

// Two features that no povtrace release has yet (blob component textures; subsurface light transport), the
// second in two places.
const char* kTwoFeatures =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1 }\n"
    "blob { sphere { 0, 1, 1 pigment { rgb 1 } } }\n"
    "light_source { <5, 5, -5> rgb 1 }\n"
    "sphere { 0, 1 pigment { rgb 1 } finish { subsurface { translucency 0.5 } } }\n"
    "sphere { 1, 1 pigment { rgb 1 } finish { subsurface { translucency 0.5 } } }\n";

}  // namespace

TEST_CASE("povtrace --check lists a blob component texture and a subsurface finish with their locations, exit 1", "[cli][check]") {
    const fs::path scene = scratch() / "two.pov";
    write_file(scene, kTwoFeatures);
    const Run r = run_povtrace("--check +I" + scene.string());
    CHECK(r.exit_code == 1);
    CHECK(r.out == scene.string() + ":3:25: unsupported: blob component textures\n" + scene.string() +
                       ":5:42: unsupported: finish 'subsurface' (2 places)\n");
}

TEST_CASE("povtrace --check: exit 0 and no output for a supported scene, a parse error as in a render with exit 2", "[cli][check]") {
    const fs::path ok = scratch() / "ok.pov";
    write_file(ok, "#version 3.7;\nglobal_settings { assumed_gamma 1 }\nsphere { 0, 1 pigment { rgb 1 } }\n");
    Run r = run_povtrace("--check +I" + ok.string());
    CHECK(r.exit_code == 0);
    CHECK(r.out.empty());

    const fs::path bad = scratch() / "bad.pov";
    write_file(bad, "#version 3.7;\nsphere { 0, 1 finish { subsurface { translucency 1 } } }\nsphere { 0 }\n");
    r = run_povtrace("--check +I" + bad.string());
    CHECK(r.exit_code == 2);
    CHECK(r.out == bad.string() + ":2:24: unsupported: finish 'subsurface'\n");
    CHECK_THAT(r.err, Catch::Contains(bad.string() + ":3:12: error: "));
    CHECK_THAT(r.err, Catch::Contains("sphere { 0 }\n           ^"));
}

TEST_CASE("a render still stops at the first unsupported feature, with the normal error", "[cli][check]") {
    const fs::path scene = scratch() / "two_render.pov";
    write_file(scene, kTwoFeatures);
    const fs::path image = scratch() / "two_render.png";
    fs::remove(image);
    const Run r = run_povtrace("+I" + scene.string() + " +O" + image.string() + " +W8 +H8");
    CHECK(r.exit_code == 1);
    CHECK(r.err == scene.string() + ":3:25: error: blob component textures is not supported yet\n"
                                    "blob { sphere { 0, 1, 1 pigment { rgb 1 } } }\n"
                                    "                        ^\n");
    CHECK(r.out.empty());
    CHECK_FALSE(fs::exists(image));
}
