#include <catch2/catch.hpp>
#include <string>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tracer/cli/options.hpp"

using namespace pov::cli;

TEST_CASE("POV-Ray switches set the render options", "[cli]") {
    const Options o = parse_command_line({"+Iscene.pov", "+Oout.png", "+W320", "+H240", "+A0.2", "+AM2",
                                          "+R4", "-J", "+L/tmp/a", "+L/tmp/b", "+WT3", "+K0.5", "-D", "+V"});
    CHECK(o.input == "scene.pov");
    CHECK(o.output == "out.png");
    CHECK(o.render.width == 320);
    CHECK(o.render.height == 240);
    CHECK(o.render.antialias);
    CHECK(o.render.aa_threshold == Approx(0.2));
    CHECK(o.render.aa_method == pov::trace::AaMethod::Recursive);
    CHECK(o.render.aa_depth == 4);
    CHECK_FALSE(o.render.jitter);
    CHECK(o.library_paths == std::vector<std::string>{"/tmp/a", "/tmp/b"});
    CHECK(o.render.threads == 3);
    CHECK(o.clock == Approx(0.5));
}

TEST_CASE("+A alone keeps POV-Ray's default threshold, -A turns it off", "[cli]") {
    CHECK(parse_command_line({"+A"}).render.aa_threshold == Approx(0.3));
    CHECK(parse_command_line({"+A"}).render.antialias);
    CHECK_FALSE(parse_command_line({"+A", "-A"}).render.antialias);
    CHECK(parse_command_line({"+J0.5"}).render.jitter_amount == Approx(0.5));
}

TEST_CASE("output type comes from +F or the extension", "[cli]") {
    Options o = parse_command_line({"+Ia.pov", "+Oa.exr"});
    CHECK(resolved_file_type(o) == FileType::EXR);
    o = parse_command_line({"+Ia.pov", "+FN16"});
    CHECK(resolved_file_type(o) == FileType::PNG);
    CHECK(o.bits_per_color == 16);
    CHECK(resolved_output_path(o) == "a.png");
    o = parse_command_line({"+Idir/scene.pov", "+FT"});
    CHECK(resolved_output_path(o) == "scene.tga");
    o = parse_command_line({"+Ia.pov", "+Oimg.ppm"});
    CHECK(resolved_file_type(o) == FileType::PPM);
}

TEST_CASE("Declare=Name=Value and INI keys on the command line", "[cli]") {
    const Options o = parse_command_line({"Declare=Size=2.5", "Declare=Name=\"text\"", "Width=64",
                                          "Antialias=on", "Input_File_Name=x.pov"});
    REQUIRE(o.declares.size() == 2);
    CHECK(o.declares[0] == std::pair<std::string, std::string>{"Size", "2.5"});
    CHECK(o.declares[1].second == "text");
    CHECK(o.render.width == 64);
    CHECK(o.render.antialias);
    CHECK(o.input == "x.pov");
}

TEST_CASE("INI files: keys, comments, sections, bare switches", "[cli]") {
    const auto dir = std::filesystem::temp_directory_path() / ("povtrace_cli_ini_test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto ini = dir / "render.ini";
    {
        std::ofstream f(ini);
        f << "; a comment\nInput_File_Name=scene.pov\nWidth = 100 ; trailing\nHeight=50\n"
             "Antialias=On\nAntialias_Threshold=0.1\n+R2\n[Big]\nWidth=1000\n";
    }
    Options o = parse_command_line({ini.string()});
    CHECK(o.input == "scene.pov");
    CHECK(o.render.width == 100);
    CHECK(o.render.height == 50);
    CHECK(o.render.aa_threshold == Approx(0.1));
    CHECK(o.render.aa_depth == 2);
    o = parse_command_line({ini.string() + "[Big]"});
    CHECK(o.render.width == 1000);
    // a later command-line switch overrides the INI file
    o = parse_command_line({ini.string(), "+W7"});
    CHECK(o.render.width == 7);
    std::filesystem::remove_all(dir);
}

TEST_CASE("unknown and bad options are errors that name them", "[cli]") {
    auto message_of = [](std::vector<std::string> args) {
        try {
            parse_command_line(args);
        } catch (const OptionError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK_THAT(message_of({"+Zfoo"}), Catch::Contains("+Zfoo"));
    CHECK_THAT(message_of({"--frobnicate"}), Catch::Contains("--frobnicate"));
    CHECK_THAT(message_of({"+W-5"}), Catch::Contains("width"));
    CHECK_THAT(message_of({"+H0"}), Catch::Contains("height"));
    CHECK_THAT(message_of({"+W99999999"}), Catch::Contains("width"));
    CHECK_THAT(message_of({"+Wabc"}), Catch::Contains("abc"));
    CHECK_THAT(message_of({"Frobnicate=1"}), Catch::Contains("Frobnicate"));
    CHECK_THAT(message_of({"missing.ini"}), Catch::Contains("missing.ini"));
    CHECK_THAT(message_of({"+R12"}), Catch::Contains("+R12"));
    CHECK_THAT(message_of({"+AM4"}), Catch::Contains("+AM4"));
}

TEST_CASE("+AM3 selects povtrace's adaptive antialiasing, also from an INI file", "[cli]") {
    CHECK(parse_command_line({"+Iscene.pov", "+A0.1", "+AM3"}).render.aa_method == pov::trace::AaMethod::ErrorDriven);
    CHECK(parse_command_line({"+Iscene.pov", "Sampling_Method=3"}).render.aa_method == pov::trace::AaMethod::ErrorDriven);
}

TEST_CASE("display, pause and verbose switches are accepted and ignored", "[cli]") {
    const Options o = parse_command_line({"+D", "-D", "+P", "-V", "+GA", "-GA", "+BS16", "+Q9", "+X"});
    CHECK(o.render.width == 800);
    CHECK(o.input.empty());
}

TEST_CASE("quality below 9 turns radiosity off, the radiosity switches are accepted", "[cli][radiosity]") {
    CHECK(parse_command_line({"+Iscene.pov"}).render.quality == 9);
    CHECK(parse_command_line({"+Iscene.pov", "+Q8"}).render.quality == 8);
    CHECK(parse_command_line({"+Iscene.pov", "Quality=4"}).render.quality == 4);
    const Options o = parse_command_line({"+Iscene.pov", "+HR", "+RVP", "+RFIcache.rca", "Radiosity_Vain_Pretrace=on",
                                          "High_Reproducibility=on", "Radiosity_File_Name=x.rca"});
    CHECK(o.render.width == 800);
    CHECK(o.render.height == 600);
    CHECK(o.render.aa_depth == 3);  // +RVP is not +R
}
