// End-to-end tests of the povtrace executable: exit codes, messages, and that a failed
// render never touches an existing output image.
#include <catch2/catch.hpp>

#include "cli_helpers.hpp"

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using namespace povtrace::test;

TEST_CASE("a malformed scene: file:line:column, caret, exit 1, existing image kept", "[cli][e2e]") {
    const fs::path dir = scratch();
    write_file(dir / "bad.pov", "#version 3.7;\nsphere { <0,0,0>, 1\n  pigment { color rgb <1,0,0> }\n");
    const std::string sentinel = "not really a png, but it must survive";
    write_file(dir / "keep.png", sentinel);
    const Run r = run_povtrace("+I" + (dir / "bad.pov").string() + " +O" + (dir / "keep.png").string() + " +W16 +H16");
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains("bad.pov:"));
    CHECK_THAT(r.err, Catch::Contains(": error: "));
    CHECK_THAT(r.err, Catch::Contains("^"));
    CHECK(slurp(dir / "keep.png") == sentinel);
}

TEST_CASE("an unknown option and a missing output folder are errors", "[cli][e2e]") {
    Run r = run_povtrace("+Ifoo.pov +Qz9 +Zbogus");
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains("+Zbogus"));
    const fs::path dir = scratch();
    write_file(dir / "ok.pov", "#version 3.7; background { rgb 0.5 }\n");
    r = run_povtrace("+I" + (dir / "ok.pov").string() + " +O/nonexistent-povtrace/x.png +W4 +H4");
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains("does not exist"));
    r = run_povtrace("+I" + (dir / "missing.pov").string() + " +O" + (dir / "m.png").string());
    CHECK(r.exit_code == 1);
    CHECK_FALSE(fs::exists(dir / "m.png"));
}

TEST_CASE("a background-only scene encodes as POV-Ray 3.7 does", "[cli][e2e]") {
    // docs/povray-3.7.md §6: working value 0.5 -> 188 with assumed_gamma 1 (3.7), 128 for #version 3.6.
    const fs::path dir = scratch();
    struct Case { const char* scene; int expected; };
    for (const Case c : {Case{"#version 3.7; global_settings { assumed_gamma 1.0 } background { rgb 0.5 }\n", 188},
                         Case{"#version 3.6; background { rgb 0.5 }\n", 128},
                         Case{"#version 3.7; global_settings { assumed_gamma 2.2 } background { rgb 0.5 }\n", 128}}) {
        write_file(dir / "bg.pov", c.scene);
        fs::remove(dir / "bg.png");
        const Run r = run_povtrace("+I" + (dir / "bg.pov").string() + " +O" + (dir / "bg.png").string() + " +W6 +H4 -D");
        REQUIRE(r.exit_code == 0);
        auto in = OIIO::ImageInput::open((dir / "bg.png").string());
        REQUIRE(in);
        CHECK(in->spec().width == 6);
        CHECK(in->spec().height == 4);
        std::vector<unsigned char> px(static_cast<size_t>(6 * 4 * in->spec().nchannels));
        REQUIRE(in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::UINT8, px.data()));
        for (unsigned char v : px) CHECK(int(v) == c.expected);
    }
}

TEST_CASE("an INI file drives a render", "[cli][e2e]") {
    const fs::path dir = scratch();
    write_file(dir / "s.pov", "#version 3.7; background { rgb <1,0,0> }\n");
    write_file(dir / "s.ini", "Input_File_Name=" + (dir / "s.pov").string() + "\nOutput_File_Name=" +
                                  (dir / "s.png").string() + "\nWidth=5\nHeight=3\nAntialias=Off\nDisplay=Off\n");
    fs::remove(dir / "s.png");
    const Run r = run_povtrace((dir / "s.ini").string());
    REQUIRE(r.exit_code == 0);
    auto in = OIIO::ImageInput::open((dir / "s.png").string());
    REQUIRE(in);
    CHECK(in->spec().width == 5);
    CHECK(in->spec().height == 3);
}

TEST_CASE("+UA writes alpha as POV-Ray 3.7 does", "[cli][e2e]") {
    // Measured with POV-Ray 3.7: a half-transmitting red plane filling the view at ambient 1,
    // over the default (fully transmitting) background, written with +UA: the PNG holds
    // unassociated (188, 0, 0, 128) (read from POV-Ray's file bytes).
    const fs::path dir = scratch();
    write_file(dir / "alpha.pov",
               "#version 3.7; global_settings { assumed_gamma 1.0 }\n"
               "camera { location <0,0,-1> look_at 0 }\n"
               "plane { z, 0 pigment { rgbt <0.5,0,0,0.5> } finish { ambient 1 diffuse 0 } }\n");
    fs::remove(dir / "alpha.png");
    const Run r = run_povtrace("+I" + (dir / "alpha.pov").string() + " +O" + (dir / "alpha.png").string() + " +W4 +H4 +UA -D");
    REQUIRE(r.exit_code == 0);
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // read the stored values, not premultiplied
    auto in = OIIO::ImageInput::open((dir / "alpha.png").string(), &config);
    REQUIRE(in);
    REQUIRE(in->spec().nchannels == 4);
    std::vector<unsigned char> px(4 * 4 * 4);
    REQUIRE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, px.data()));
    CHECK(int(px[0]) == 188);
    CHECK(int(px[1]) == 0);
    CHECK(int(px[2]) == 0);
    CHECK(int(px[3]) == 128);
}

TEST_CASE("a scene that passes --memory-limit: the growing directive's location, exit 1, image kept", "[cli][e2e]") {
    const fs::path dir = scratch();
    write_file(dir / "grow.pov", "#version 3.7;\n#declare S = \"0123456789abcdef\";\n#while (1)\n  #declare S = concat(S, S);\n#end\n");
    write_file(dir / "grow.png", "keep me");
    const Run r = run_povtrace("--memory-limit=64M +I" + (dir / "grow.pov").string() + " +O" + (dir / "grow.png").string() + " +W8 +H8");
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains("grow.pov:4:3: error: the scene needs more memory than the limit of 64 MiB"));
    CHECK_THAT(r.err, Catch::Contains("  #declare S = concat(S, S);\n  ^"));
    CHECK(slurp(dir / "grow.png") == "keep me");
    CHECK(run_povtrace("--memory-limit=lots +I" + (dir / "grow.pov").string()).exit_code == 1);
}
