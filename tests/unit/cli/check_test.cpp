// povtrace --check, end to end: one line per unsupported feature on stdout, exit 0/1/2; a
// render of the same scene still stops at the first feature with the normal error.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Run {
    int exit_code;
    std::string out, err;
};

fs::path scratch() {
    const fs::path dir = fs::temp_directory_path() / ("povtrace_check_test-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

void write_file(const fs::path& p, const std::string& text) {
    std::ofstream f(p, std::ios::binary);
    f << text;
}

Run povtrace(const std::string& args) {
    const fs::path out = scratch() / "stdout.txt", err = scratch() / "stderr.txt";
    const std::string cmd = std::string(POVTRACE_BINARY_DIR) + "/povtrace " + args + " >" + out.string() + " 2>" +
                            err.string();
    const int status = std::system(cmd.c_str());
    return {WEXITSTATUS(status), slurp(out), slurp(err)};
}

const char* kTwoFeatures =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1 }\n"
    "camera { location <0, 0, -5> look_at 0 }\n"
    "light_source { <5, 5, -5> rgb 1 }\n"
    "sphere { 0, 1 pigment { mandel } }\n"
    "julia_fractal { <0.4, 0.2, 0, 0> }\n"
    "sphere { 1, 1 pigment { mandel } }\n";

}  // namespace

TEST_CASE("povtrace --check lists a mandel pigment and a julia_fractal with their locations, exit 1", "[cli][check]") {
    const fs::path scene = scratch() / "two.pov";
    write_file(scene, kTwoFeatures);
    const Run r = povtrace("--check +I" + scene.string());
    CHECK(r.exit_code == 1);
    CHECK(r.out == scene.string() + ":5:25: unsupported: pigment pattern 'mandel' (2 places)\n" + scene.string() +
                       ":6:1: unsupported: julia_fractal\n");
}

TEST_CASE("povtrace --check: exit 0 and no output for a supported scene, a parse error as in a render with exit 2", "[cli][check]") {
    const fs::path ok = scratch() / "ok.pov";
    write_file(ok, "#version 3.7;\nglobal_settings { assumed_gamma 1 }\nsphere { 0, 1 pigment { rgb 1 } }\n");
    Run r = povtrace("--check +I" + ok.string());
    CHECK(r.exit_code == 0);
    CHECK(r.out.empty());

    const fs::path bad = scratch() / "bad.pov";
    write_file(bad, "#version 3.7;\nsphere { 0, 1 pigment { mandel } }\nsphere { 0 }\n");
    r = povtrace("--check +I" + bad.string());
    CHECK(r.exit_code == 2);
    CHECK(r.out == bad.string() + ":2:25: unsupported: pigment pattern 'mandel'\n");
    CHECK_THAT(r.err, Catch::Contains(bad.string() + ":3:12: error: "));
    CHECK_THAT(r.err, Catch::Contains("sphere { 0 }\n           ^"));
}

TEST_CASE("a render still stops at the first unsupported feature, with the normal error", "[cli][check]") {
    const fs::path scene = scratch() / "two_render.pov";
    write_file(scene, kTwoFeatures);
    const fs::path image = scratch() / "two_render.png";
    fs::remove(image);
    const Run r = povtrace("+I" + scene.string() + " +O" + image.string() + " +W8 +H8");
    CHECK(r.exit_code == 1);
    CHECK(r.err == scene.string() + ":5:25: error: pigment pattern 'mandel' is not supported yet\n"
                                    "sphere { 0, 1 pigment { mandel } }\n"
                                    "                        ^\n");
    CHECK(r.out.empty());
    CHECK_FALSE(fs::exists(image));
}
