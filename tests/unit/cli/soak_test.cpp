// Soak: thousands of small random scenes parsed, prepared and rendered in one process, as a
// program using povtrace as a library would. What the process holds afterwards must be what
// it held after the first hundred: memory counted by operator new (scene/memory_budget.hpp)
// back to within a few pages, resident memory flat, no file descriptor left open.
#include <catch2/catch.hpp>
#include <dirent.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>

#include "cli_helpers.hpp"
#include "parser/load_scene.hpp"
#include "scene/memory_budget.hpp"
#include "tracer/geometry/render_scene.hpp"
#include "tracer/render/renderer.hpp"

namespace {

using povtrace::test::scratch;

int open_fds() {
    int n = 0;
    if (DIR* d = opendir("/proc/self/fd")) {
        while (readdir(d)) ++n;
        closedir(d);
    }
    return n;
}

std::size_t resident_bytes() {
    long pages = 0, resident = 0;
    if (FILE* f = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
        std::fclose(f);
    }
    return static_cast<std::size_t>(resident) * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

// A random scene of the kinds users write: primitives and CSG of them, patterned pigments,
// finishes with reflection, glass, point and area lights, loops, macros, arrays, strings and
// file I/O (so that parser, preparation, tracer and file handling all run).
class SceneGen {
public:
    explicit SceneGen(unsigned seed) : rng_(seed) {}

    std::string scene(int index, const std::string& dir) {
        std::ostringstream s;
        s << "#version 3.7;\nglobal_settings { assumed_gamma 1 max_trace_level " << pick(2, 8) << " }\n";
        s << "camera { location <" << num(-3, 3) << ", " << num(0.5, 3) << ", -6> look_at 0 angle " << pick(30, 70) << " }\n";
        s << "light_source { <" << num(-8, 8) << ", 8, -5> rgb 1 }\n";
        if (pick(0, 2) == 0)
            s << "light_source { <3, 6, -3> rgb 0.5 area_light x, z, 2, 2 adaptive 0 jitter }\n";
        s << "#declare Names = array[3] { \"a\", \"b\", \"c\" };\n";
        s << "#declare Text = concat(Names[" << pick(0, 2) << "], str(" << index << ", 0, 0));\n";
        s << "#macro Ball(P, R) sphere { P, R " << texture() << " } #end\n";
        if (pick(0, 3) == 0) {
            const std::string file = (std::filesystem::path(dir) / "soak.txt").string();
            s << "#fopen Out \"" << file << "\" write\n#write (Out, \"\\\"\", Text, \"\\\",\\n\")\n#fclose Out\n";
            s << "#fopen In \"" << file << "\" read\n#read (In, Back)\n#fclose In\n";
        }
        s << "plane { y, -1 " << texture() << " }\n";
        const int n = pick(1, 6);
        for (int i = 0; i < n; ++i) s << object(2) << "\n";
        s << "#declare I = 0;\n#while (I < " << pick(0, 5) << ")\n  Ball(<I - 2, 0, 1>, 0.3)\n  #declare I = I + 1;\n#end\n";
        return s.str();
    }

private:
    std::mt19937 rng_;

    int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
    std::string num(double lo, double hi) {
        std::ostringstream s;
        s << std::uniform_real_distribution<double>(lo, hi)(rng_);
        return s.str();
    }
    std::string vec(double lo, double hi) { return "<" + num(lo, hi) + ", " + num(lo, hi) + ", " + num(lo, hi) + ">"; }

    std::string texture() {
        std::string pig;
        switch (pick(0, 3)) {
            case 0: pig = "pigment { rgb " + vec(0, 1) + " }"; break;
            case 1: pig = "pigment { checker rgb 1, rgb " + vec(0, 1) + " scale " + num(0.2, 1) + " }"; break;
            case 2: pig = "pigment { bozo color_map { [0 rgb 1] [1 rgb " + vec(0, 1) + "] } turbulence 0.3 }"; break;
            default: pig = "pigment { rgbf <1, 1, 1, 0.9> }"; break;
        }
        std::string fin = pick(0, 1) ? " finish { phong 0.5 reflection " + num(0, 0.5) + " }" : "";
        std::string in = pick(0, 2) == 0 ? " interior { ior " + num(1.1, 1.8) + " }" : "";
        return pig + fin + in;
    }

    std::string primitive() {
        switch (pick(0, 3)) {
            case 0: return "sphere { " + vec(-2, 2) + ", " + num(0.3, 1.2) + " " + texture() + " }";
            case 1: return "box { " + vec(-2, 0) + ", " + vec(0.1, 2) + " " + texture() + " }";
            case 2: return "cylinder { " + vec(-2, 2) + ", " + vec(-2, 2) + ", " + num(0.1, 0.8) + " " + texture() + " }";
            default: return "torus { " + num(0.6, 1.2) + ", " + num(0.1, 0.4) + " rotate " + vec(0, 90) + " " + texture() + " }";
        }
    }

    std::string object(int depth) {
        if (depth == 0 || pick(0, 2) == 0) return primitive();
        static const char* ops[] = {"union", "merge", "intersection", "difference"};
        return std::string(ops[pick(0, 3)]) + " { " + object(depth - 1) + " " + object(depth - 1) + " }";
    }
};

void render_one(const std::string& text, const pov::parse::ParseOptions& opts) {
    const pov::Scene scene = pov::parse::load_scene_from_string(text, "soak.pov", opts);
    const pov::trace::RenderScene prepared(scene);
    pov::trace::RenderSettings rs;
    rs.width = 8;
    rs.height = 6;
    rs.antialias = true;
    rs.threads = 1;
    rs.progress = false;
    const pov::trace::RenderResult r = pov::trace::render(prepared, rs);
    REQUIRE(r.image.width == 8);
}

}  // namespace

TEST_CASE("soak: 2000 random scenes in one process leave memory and file descriptors as they were", "[cli][soak]") {
    const std::string dir = (scratch() / "soak").string();
    std::filesystem::create_directories(dir);
    pov::parse::ParseOptions opts;
    opts.use_default_library = false;
    opts.write_dirs.push_back({dir, true});
    opts.message_sink = [](const std::string&) {};
    SceneGen gen(20261218);

    constexpr int kWarmUp = 100, kScenes = 2000;
    std::size_t live0 = 0, rss0 = 0;
    int fds0 = 0;
    for (int i = 0; i < kScenes; ++i) {
        const std::string text = gen.scene(i, dir);
        INFO("scene " << i << ":\n" << text);
        render_one(text, opts);
        if (i + 1 == kWarmUp) {
            live0 = pov::memory::live();
            rss0 = resident_bytes();
            fds0 = open_fds();
        }
    }
    const std::size_t live1 = pov::memory::live(), rss1 = resident_bytes();
    const int fds1 = open_fds();
    INFO("operator new bytes held after " << kWarmUp << " scenes: " << live0 << ", after " << kScenes << ": " << live1);
    INFO("resident after " << kWarmUp << ": " << rss0 << ", after " << kScenes << ": " << rss1);
    std::printf("soak: %d scenes; operator new bytes held %zu -> %zu, resident %zu -> %zu KiB, fds %d -> %d\n", kScenes,
                live0, live1, rss0 >> 10, rss1 >> 10, fds0, fds1);
    CHECK(live1 <= live0 + 64 * 1024);
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer keeps freed blocks in its quarantine (256 MB by default), so resident
    // memory grows under it without a leak (measured: 264 -> 560 MiB while the bytes held
    // stayed flat); the bytes held through operator new are the measure there.
    (void)rss0;
    (void)rss1;
#else
    CHECK(rss1 <= rss0 + (16u << 20));
#endif
    CHECK(fds1 == fds0);
}
