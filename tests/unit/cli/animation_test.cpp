// Animation as POV-Ray 3.7 runs it: the frames, clocks, SDL values and file names below were
// measured with POV-Ray 3.7.0 (Debian's povray) on a scene that #debug-prints them
// (docs/animation.md).
#include <catch2/catch.hpp>

#include "cli_helpers.hpp"
#include "tracer/cli/animation.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace pov::cli;
using namespace povtrace::test;

namespace {
AnimationPlan plan_of(const std::vector<std::string>& args) { return plan_animation(parse_command_line(args).animation); }
}  // namespace

TEST_CASE("animation: no frame range or 0..0 or 1..1 is a still", "[cli][animation]") {
    CHECK_FALSE(plan_of({}).animated);
    CHECK_FALSE(plan_of({"+KFI0", "+KFF0"}).animated);
    CHECK_FALSE(plan_of({"+KFI1", "+KFF1"}).animated);
    CHECK_FALSE(plan_of({"+KI0.5", "+KF3"}).animated);
    // +KFI1 alone, or 3..3: POV-Ray renders one animation frame
    CHECK(plan_of({"+KFI1"}).animated);
    CHECK(plan_of({"+KFI3", "+KFF3"}).frames() == std::vector<int>{3});
}

TEST_CASE("animation: frames and clocks as POV-Ray 3.7 gives them", "[cli][animation]") {
    AnimationPlan p = plan_of({"+KFF3"});  // POV-Ray: frames 1 2 3, clock 0 0.5 1, files t1 t2 t3
    CHECK(p.frames() == std::vector<int>{1, 2, 3});
    CHECK(p.clock(1) == 0.0);
    CHECK(p.clock(2) == Approx(0.5));
    CHECK(p.clock(3) == Approx(1.0));
    CHECK(p.digits == 1);
    CHECK(p.total_frames() == 3);

    p = plan_of({"+KFI2", "+KFF4", "+KI1", "+KF2", "+KC"});  // clock 1, 1.333333, 1.666667; final_frame 5
    CHECK(p.frames() == std::vector<int>{2, 3, 4});
    CHECK(p.final_frame == 5);
    CHECK(p.clock_delta == Approx(1.0 / 3.0));
    CHECK(p.clock(4) == Approx(1.666667).margin(1e-6));

    p = plan_of({"+KFI0", "+KFF9", "+KC"});  // frames 0..9, delta 0.1, final_frame 10: names t00..t09
    CHECK(p.frames().size() == 10);
    CHECK(p.frames().front() == 0);
    CHECK(p.frames().back() == 9);
    CHECK(p.final_frame == 10);
    CHECK(p.digits == 2);
    CHECK(p.clock_delta == Approx(0.1));

    p = plan_of({"+KFI-3", "+KFF2"});  // negative frames are 0: 0 1 2, delta 0.5
    CHECK(p.frames() == std::vector<int>{0, 1, 2});
    CHECK(p.clock_delta == Approx(0.5));

    p = plan_of({"+KFF12", "+STP5"});  // 1 6 11, "frame 6 of 12"
    CHECK(p.frames() == std::vector<int>{1, 6, 11});
    CHECK(p.total_frames() == 12);
}

TEST_CASE("animation: subsets by frame number and by fraction", "[cli][animation]") {
    AnimationPlan p = plan_of({"+KFI1", "+KFF20", "+SF5", "+EF7"});  // clock 0.210526 at frame 5
    CHECK(p.frames() == std::vector<int>{5, 6, 7});
    CHECK(p.clock(5) == Approx(0.210526).margin(1e-6));
    CHECK(p.total_frames() == 3);
    CHECK(p.digits == 2);
    p = plan_of({"+KFI1", "+KFF20", "+SF0.5", "+EF0.6"});  // 20 * 0.5 = 10 .. 20 * 0.6 = 12
    CHECK(p.frames() == std::vector<int>{10, 11, 12});
    p = plan_of({"+KFI5", "+KFF20", "+SF2", "+EF3"});  // clamped: start 5, end 5
    CHECK(p.frames() == std::vector<int>{5});
    // the INI keys
    p = plan_of({"Initial_Frame=1", "Final_Frame=20", "Subset_Start_Frame=5", "Subset_End_Frame=7",
                 "Initial_Clock=2", "Final_Clock=4", "Cyclic_Animation=off", "Frame_Step=2"});
    CHECK(p.frames() == std::vector<int>{5, 7});
    CHECK(p.clock(1) == 2.0);
    CHECK(p.clock(20) == Approx(4.0));
}

TEST_CASE("animation: frame file names are POV-Ray's", "[cli][animation]") {
    Options o = parse_command_line({"+Idir/t.pov"});
    CHECK(frame_output_path(o, 5, 2) == "t05.png");
    CHECK(frame_output_path(o, 0, 2) == "t00.png");
    CHECK(frame_output_path(o, 123, 3) == "t123.png");
    o = parse_command_line({"+It.pov", "+Oout/anim.png"});
    CHECK(frame_output_path(o, 7, 3) == "out/anim007.png");
    o = parse_command_line({"+It.pov", "+Oanim"});
    CHECK(frame_output_path(o, 7, 1) == "anim7.png");
    o = parse_command_line({"+It.pov", "+Oanim.", "+FP"});
    CHECK(frame_output_path(o, 7, 1) == "anim7.ppm");
    o = parse_command_line({"+It.pov", "+Oa.b.PNG", "+FN"});  // the extension is removed case-sensitively
    CHECK(frame_output_path(o, 2, 1) == "a.b.PNG2.png");
    o = parse_command_line({"+It.pov", "+Oframes/"});
    CHECK(frame_output_path(o, 12, 2) == "frames/t12.png");
}

TEST_CASE("animation: the SDL reads each frame's values and each frame is parsed anew", "[cli][animation][e2e]") {
    const fs::path dir = scratch() / "anim_values";
    fs::create_directories(dir);
    write_file(dir / "t.pov",
               "#version 3.7;\n"
               "#debug concat(\"CLK frame=\", str(frame_number,0,0), \" clock=\", str(clock,0,6), \" delta=\", "
               "str(clock_delta,0,6), \" on=\", str(clock_on,0,0), \"\\n\")\n"
               "#debug concat(\"CLK2 if=\", str(initial_frame,0,0), \" ff=\", str(final_frame,0,0), \" ic=\", "
               "str(initial_clock,0,6), \" fc=\", str(final_clock,0,6), \"\\n\")\n"
               "global_settings { assumed_gamma 1 }\n"
               "background { rgb clock }\n");
    const std::string base = "+I" + (dir / "t.pov").string() + " +O" + (dir / "t.ppm").string() + " +W2 +H2 -D ";
    // POV-Ray 3.7 with +KFI2 +KFF4 +KI1 +KF2 +KC printed exactly these lines:
    Run r = run_povtrace(base + "+KFI2 +KFF4 +KI1 +KF2 +KC");
    REQUIRE(r.exit_code == 0);
    for (const char* line : {"CLK frame=2 clock=1.000000 delta=0.333333 on=1",
                             "CLK frame=3 clock=1.333333 delta=0.333333 on=1",
                             "CLK frame=4 clock=1.666667 delta=0.333333 on=1",
                             "CLK2 if=2 ff=5 ic=1.000000 fc=2.000000"})
        CHECK_THAT(r.err, Catch::Contains(line));
    CHECK_THAT(r.err, Catch::Contains("rendering frame 3 of 3"));
    CHECK_THAT(r.err, Catch::Contains("3 frames rendered"));
    for (const char* name : {"t2.ppm", "t3.ppm", "t4.ppm"}) CHECK(fs::exists(dir / name));
    CHECK_FALSE(fs::exists(dir / "t5.ppm"));
    // each frame parsed with its own clock: background 1 (clipped: 255) in t2 and t3, ...
    CHECK(slurp(dir / "t2.ppm").back() == char(255));
    // ... and a still: every animation value 0, clock_on 1 only with +K (POV-Ray)
    r = run_povtrace(base);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.err, Catch::Contains("CLK frame=0 clock=0.000000 delta=0.000000 on=0"));
    CHECK_THAT(r.err, Catch::Contains("CLK2 if=0 ff=0 ic=0.000000 fc=0.000000"));
    r = run_povtrace(base + "+K0.3");
    CHECK_THAT(r.err, Catch::Contains("CLK frame=0 clock=0.300000 delta=0.000000 on=1"));
    const std::string still = slurp(dir / "t.ppm");
    REQUIRE(still.size() > 4);
    // clock 0.3 with assumed_gamma 1 -> sRGB code 149
    CHECK(static_cast<unsigned char>(still.back()) == 149);
}

TEST_CASE("animation: +C skips the frames already written", "[cli][animation][e2e]") {
    const fs::path dir = scratch() / "anim_continue";
    fs::create_directories(dir);
    write_file(dir / "c.pov", "#version 3.7; global_settings { assumed_gamma 1 } background { rgb clock }\n");
    write_file(dir / "c2.ppm", "sentinel");
    const std::string base = "+I" + (dir / "c.pov").string() + " +O" + (dir / "c.ppm").string() + " +W2 +H2 -D +KFF3 ";
    Run r = run_povtrace(base + "+C");
    REQUIRE(r.exit_code == 0);
    CHECK(slurp(dir / "c2.ppm") == "sentinel");
    CHECK(fs::exists(dir / "c1.ppm"));
    CHECK(fs::exists(dir / "c3.ppm"));
    CHECK_THAT(r.err, Catch::Contains("2 frames rendered, 1 skipped"));
    r = run_povtrace(base);  // without +C every frame is rendered again
    REQUIRE(r.exit_code == 0);
    CHECK(slurp(dir / "c2.ppm") != "sentinel");
}

TEST_CASE("animation: several switches on one INI line as in POV-Ray's splinefollow.ini", "[cli][animation]") {
    const fs::path dir = scratch();
    write_file(dir / "k.ini", "Input_File_Name=k.pov\n+kf0.1666 +kff20 +kc declare=fp=0\nCyclic_Animation=on\n");
    const Options o = parse_command_line({(dir / "k.ini").string()});
    CHECK(o.animation.final_clock == Approx(0.1666));
    CHECK(o.animation.final_frame == 20);
    CHECK(o.animation.cyclic);
    REQUIRE(o.declares.size() == 1);
    CHECK(o.declares[0].first == "fp");
}
