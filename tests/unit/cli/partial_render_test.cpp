// Partial renders (+SR +ER +SC +EC), --tile K/N part files and --merge (docs/animation.md).
// The render areas and the image contents below were measured with POV-Ray 3.7.0: it reports
// "rows 3 to 4, columns 1 to 8" for +SR0.25 +ER0.5 on an 8 x 8 image, and writes the whole
// image with the pixels outside the area black (and opaque with +UA).
#include <catch2/catch.hpp>

#include "cli_helpers.hpp"
#include "tracer/cli/part_file.hpp"
#include "tracer/cli/region.hpp"

#include <sched.h>

#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace pov::cli;
using namespace povtrace::test;

namespace {

PixelRect region_of(const std::vector<std::string>& args, int w, int h) {
    return render_region(parse_command_line(args).region, w, h);
}

// A scene with edges everywhere, so that every anti-aliasing method resamples across tile and
// block borders.
const char* const kScene =
    "#version 3.7; global_settings { assumed_gamma 1 }\n"
    "camera { location <0,0,-4> look_at 0 angle 50 }\n"
    "light_source { <3,4,-5> rgb 1 }\n"
    "plane { z, 1 pigment { checker rgb 1 rgb <0.1,0.2,0.6> scale 0.31 } }\n"
    "sphere { <-0.4,0.1,0>, 0.9 pigment { rgb <1,0.4,0.2> } finish { specular 0.6 } }\n"
    "box { <0.3,-1,-0.5>, <1.3,0.2,0.5> rotate 30*y pigment { rgbt <0.2,1,0.3,0.4> } }\n";

}  // namespace

TEST_CASE("partial render: rows and columns as POV-Ray 3.7 reads them", "[cli][partial]") {
    // POV-Ray's reports on an 8 x 8 image (1-based, inclusive) -> half-open 0-based here
    CHECK(region_of({"+SR3", "+ER6", "+SC2", "+EC5"}, 8, 8) == PixelRect{1, 2, 5, 6});
    CHECK(region_of({"+SR0.25", "+ER0.5"}, 8, 8) == PixelRect{0, 2, 8, 4});  // rows 3 to 4
    CHECK(region_of({"+SC0.5"}, 8, 8) == PixelRect{4, 0, 8, 8});             // columns 5 to 8
    CHECK(region_of({"+SR0.5", "+ER1.0"}, 8, 8) == PixelRect{0, 4, 8, 8});   // an end of 1.0 is a fraction
    CHECK(region_of({"+SR1.0", "+ER2"}, 8, 8) == PixelRect{0, 0, 8, 2});     // a start of 1.0 is row 1
    CHECK(region_of({"+SR0", "+ER3"}, 8, 8) == PixelRect{0, 0, 8, 3});
    CHECK(region_of({"Start_Row=2", "End_Row=3", "Start_Column=0.25", "End_Column=0.75"}, 8, 8) == PixelRect{2, 1, 6, 3});
    CHECK(region_of({"+SR5", "+ER3"}, 8, 8).empty());  // POV-Ray: an all-black image
    CHECK_THROWS_AS(region_of({"+SR7", "+ER100"}, 8, 8), OptionError);  // "Invalid end column or row"
    CHECK_THROWS_AS(region_of({"+SC9"}, 8, 8), OptionError);
}

TEST_CASE("partial render: --tile bands cover the area exactly", "[cli][partial]") {
    const PixelRect area{3, 5, 50, 42};
    int next = area.y0;
    for (int k = 1; k <= 7; ++k) {
        const PixelRect b = tile_band(area, k, 7);
        CHECK(b.x0 == 3);
        CHECK(b.x1 == 50);
        CHECK(b.y0 == next);
        next = b.y1;
    }
    CHECK(next == area.y1);
    CHECK(tile_part_path("out/a.png", 3, 16) == "out/a.png.tile03of16.part");
    CHECK(parse_command_line({"--tile=2/5"}).tile == std::make_pair(2, 5));
    CHECK_THROWS_AS(parse_command_line({"--tile=6/5"}), OptionError);
    CHECK_THROWS_AS(parse_command_line({"--tile=3"}), OptionError);
}

TEST_CASE("partial render: the area as a full render has it and the rest black", "[cli][partial][e2e]") {
    const fs::path dir = scratch() / "partial_area";
    fs::create_directories(dir);
    write_file(dir / "s.pov", kScene);
    const std::string base = "+I" + (dir / "s.pov").string() + " +W24 +H18 -D +FP ";
    REQUIRE(run_povtrace(base + "+O" + (dir / "full.ppm").string()).exit_code == 0);
    REQUIRE(run_povtrace(base + "+O" + (dir / "part.ppm").string() + " +SR5 +ER11 +SC0.25 +EC0.5").exit_code == 0);
    const std::string full = slurp(dir / "full.ppm"), part = slurp(dir / "part.ppm");
    REQUIRE(full.size() == part.size());
    const size_t header = full.size() - 24 * 18 * 3;
    CHECK(full.substr(0, header) == part.substr(0, header));
    int inside_nonzero = 0;
    for (int y = 0; y < 18; ++y)
        for (int x = 0; x < 24; ++x)
            for (int c = 0; c < 3; ++c) {
                const size_t i = header + size_t((y * 24 + x) * 3 + c);
                const bool inside = y >= 4 && y < 11 && x >= 6 && x < 12;
                if (inside) {
                    CHECK(part[i] == full[i]);
                    inside_nonzero += part[i] != 0;
                } else {
                    CHECK(part[i] == 0);
                }
            }
    CHECK(inside_nonzero > 0);
}

TEST_CASE("partial render: tiles merged are the full render byte for byte", "[cli][partial][e2e]") {
    const fs::path dir = scratch() / "partial_merge";
    fs::create_directories(dir);
    write_file(dir / "s.pov", kScene);
    // 70 x 50: three +AM1 blocks across, two down, and bands that cut through them
    for (const std::string aa : {"-A", "+A0.1 +AM1 +R2", "+A0.1 +AM2 +R2", "+A0.1 +AM3 +R2"}) {
        for (const std::string extra : {"", " +UA +SR0.3 +ER40 +SC11 +EC0.8"}) {
            const std::string base = "+I" + (dir / "s.pov").string() + " +W70 +H50 -D " + aa + extra;
            const fs::path full = dir / "full.png", merged = dir / "merged.png";
            fs::remove(merged);
            for (const auto& e : fs::directory_iterator(dir))
                if (e.path().extension() == ".part") fs::remove(e.path());
            REQUIRE(run_povtrace(base + " +O" + full.string()).exit_code == 0);
            const int n = 4;  // bands of 12-13 rows: the third crosses the +AM1 block edge at row 32
            for (int k = 1; k <= n; ++k) {
                const Run r = run_povtrace(base + " +O" + merged.string() + " --tile=" + std::to_string(k) + "/" +
                                           std::to_string(n) + " +WT1");
                REQUIRE(r.exit_code == 0);
            }
            CHECK_FALSE(fs::exists(merged));  // the tiles write part files only
            const Run m = run_povtrace("--merge +O" + merged.string() + (extra.empty() ? "" : " +UA"));
            INFO(aa + extra + ": " + m.err);
            REQUIRE(m.exit_code == 0);
            CHECK(slurp(merged) == slurp(full));
        }
    }
}

TEST_CASE("partial render: merge refuses missing or overlapping or foreign parts", "[cli][partial][e2e]") {
    const fs::path dir = scratch() / "partial_bad";
    fs::create_directories(dir);
    write_file(dir / "s.pov", kScene);
    const std::string base = "+I" + (dir / "s.pov").string() + " +W20 +H12 -D +O" + (dir / "m.png").string();
    for (int k : {1, 2, 4})
        REQUIRE(run_povtrace(base + " --tile=" + std::to_string(k) + "/4").exit_code == 0);
    Run r = run_povtrace("--merge +O" + (dir / "m.png").string());
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains("do not cover the image"));
    CHECK_FALSE(fs::exists(dir / "m.png"));
    // tile 3 of a render with other settings
    REQUIRE(run_povtrace(base + " +K0.5 --tile=3/4").exit_code == 0);
    r = run_povtrace("--merge +O" + (dir / "m.png").string());
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains("belongs to another render"));
    // the right tile 3 completes it; then a band of a 3-way split overlaps
    REQUIRE(run_povtrace(base + " --tile=3/4").exit_code == 0);
    CHECK(run_povtrace("--merge +O" + (dir / "m.png").string()).exit_code == 0);
    REQUIRE(run_povtrace(base + " --tile=2/3").exit_code == 0);
    r = run_povtrace("--merge +O" + (dir / "m.png").string());
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains("overlap"));
    // a truncated and a damaged part file
    const fs::path part = dir / "m.png.tile1of4.part";
    const std::string bytes = slurp(part);
    write_file(part, bytes.substr(0, bytes.size() - 9));
    r = run_povtrace("--merge +O" + (dir / "m.png").string() + " " + part.string());
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains("truncated"));
    write_file(part, bytes.substr(0, bytes.size() - 1) + "X");
    r = run_povtrace("--merge +O" + (dir / "m.png").string() + " " + part.string());
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains("damaged"));
}

TEST_CASE("partial render: +C skips a part already written", "[cli][partial][e2e]") {
    const fs::path dir = scratch() / "partial_continue";
    fs::create_directories(dir);
    write_file(dir / "s.pov", kScene);
    const std::string base = "+I" + (dir / "s.pov").string() + " +W20 +H12 -D +O" + (dir / "c.png").string();
    REQUIRE(run_povtrace(base + " --tile=1/2").exit_code == 0);
    const auto t = fs::last_write_time(dir / "c.png.tile1of2.part");
    const Run r = run_povtrace(base + " --tile=1/2 +C");
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.err, Catch::Contains("skipped (+C)"));
    CHECK(fs::last_write_time(dir / "c.png.tile1of2.part") == t);
}

TEST_CASE("partial render: PNG bytes do not depend on the cores a process may use", "[cli][partial][e2e]") {
    // A merge, an MPI rank bound to one core and a job on another machine must write the bytes
    // of the full render: the PNG writer's deflate pieces are not one per core.
    const fs::path dir = scratch() / "partial_cores";
    fs::create_directories(dir);
    write_file(dir / "s.pov", kScene);
    const std::string base = "+I" + (dir / "s.pov").string() + " +W640 +H480 -D -A";
    REQUIRE(run_povtrace(base + " +O" + (dir / "all.png").string()).exit_code == 0);
    cpu_set_t all, one;
    REQUIRE(sched_getaffinity(0, sizeof all, &all) == 0);
    CPU_ZERO(&one);
    for (int c = 0; c < CPU_SETSIZE; ++c)
        if (CPU_ISSET(c, &all)) {
            CPU_SET(c, &one);
            break;
        }
    REQUIRE(sched_setaffinity(0, sizeof one, &one) == 0);  // povtrace inherits one core
    const Run r = run_povtrace(base + " +O" + (dir / "one.png").string());
    REQUIRE(sched_setaffinity(0, sizeof all, &all) == 0);
    REQUIRE(r.exit_code == 0);
    CHECK(slurp(dir / "one.png") == slurp(dir / "all.png"));
}
