#include <catch2/catch.hpp>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "tracer/cli/options.hpp"

using namespace pov::cli;

// The .ini Blender 3.4's POV-Ray exporter writes beside its .pov (render.py, write_pov_ini), key
// for key; see docs/blender.md.
TEST_CASE("the INI file Blender's exporter writes sets what POV-Ray reads from it", "[cli][blender]") {
    const auto dir = std::filesystem::temp_directory_path() / ("povtrace_blender_ini-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto ini = dir / "scene.ini";
    {
        std::ofstream f(ini);
        f << "Version=3.7\nAll_File=1\nInput_File_Name='/some/dir/scene.pov'\n"
             "Output_File_Name='/some/dir/scene.png'\nWidth=160\nHeight=120\nBounding_Method=2\n"
             "Display=1\nPause_When_Done=0\nOutput_File_Type=N\nOutput_Alpha=1\nAntialias=on\n"
             "Antialias_Depth=2\nAntialias_Threshold=0.03\nSampling_Method=2\nAntialias_Gamma=2.5\n"
             "Jitter=off\n";
    }
    Options o = parse_command_line({ini.string()});
    CHECK(o.input == "/some/dir/scene.pov");
    CHECK(o.output == "/some/dir/scene.png");
    CHECK(o.render.width == 160);
    CHECK(o.render.height == 120);
    CHECK(o.output_alpha);
    CHECK(o.render.antialias);
    CHECK(o.render.aa_depth == 2);
    CHECK(o.render.aa_threshold == Approx(0.03));
    CHECK(o.render.aa_method == pov::trace::AaMethod(2));
    CHECK(o.render.aa_gamma == Approx(2.5));
    CHECK_FALSE(o.render.jitter);
    CHECK(resolved_file_type(o) == FileType::PNG);
    // the message-stream and bounding keys are read and have no effect on the image
    CHECK(std::find(o.ignored.begin(), o.ignored.end(), "All_File") != o.ignored.end());
    CHECK(std::find(o.ignored.begin(), o.ignored.end(), "Bounding_Method") != o.ignored.end());
    // the switches after the INI file override it, as in POV-Ray
    o = parse_command_line({ini.string(), "+A0.3", "-J", "+AM1", "-UA", "+O/elsewhere/x.png"});
    CHECK(o.render.aa_threshold == Approx(0.3));
    CHECK(o.render.aa_method == pov::trace::AaMethod(1));
    CHECK_FALSE(o.output_alpha);
    CHECK(o.output == "/elsewhere/x.png");
    std::filesystem::remove_all(dir);
}

TEST_CASE("POV-Ray's message-file and bounding INI keys are accepted", "[cli]") {
    for (const char* key : {"Debug_File=dbg.out", "Warning_File=w.out", "Statistic_File=on", "Render_File=false",
                            "Fatal_File=f.out", "Append_File=on", "Warning_Level=5", "BSP_MaxDepth=64",
                            "High_Reproducibility=on", "Render_Block_Step=1"})
        CHECK_NOTHROW(parse_command_line({key}));
}
