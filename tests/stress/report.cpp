// povtrace_stress_report: prints every figure of the numerical stress suite (issue 3,
// items 1-7) as tables. The checks with bounds are in tests/unit/stress; this tool runs the
// same code with larger counts.
//
//   povtrace_stress_report [--rays N] [--threads T] [--only leaks|reintersect|accuracy|quartic|speckle]
//                          [--solid NAME] [--povtrace PATH] [--povray PATH] [--out DIR]
//
// --rays N: rays per solid for item 1 (default 10^6; the recorded figure uses 10^7);
// --solid NAME: item 1 for that solid only (e.g. mesh_sphere, three_cylinders).
// Item 7/5 speckles: renders tests/stress/scenes/*.pov with povtrace (in-process and with the
// executable) and with POV-Ray (`povray`, if found) at 320x240 without anti-aliasing and
// counts speckle pixels by the rule of tests/unit/stress/speckle.hpp.
#include <OpenImageIO/imageio.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "../unit/stress/leaks.hpp"
#include "../unit/stress/quartic.hpp"
#include "../unit/stress/reintersect.hpp"
#include "../unit/stress/render_util.hpp"

using namespace stress;

namespace {

bool read_png(const std::string& path, RgbImage& out) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return false;
    const OIIO::ImageSpec& spec = in->spec();
    out.w = spec.width;
    out.h = spec.height;
    std::vector<float> px(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(spec.nchannels));
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data())) return false;
    out.rgb.resize(std::size_t(out.w) * std::size_t(out.h) * 3);
    for (std::size_t i = 0; i < std::size_t(out.w) * std::size_t(out.h); ++i)
        for (int c = 0; c < 3; ++c)
            out.rgb[3 * i + std::size_t(c)] = px[i * std::size_t(spec.nchannels) + std::size_t(std::min(c, spec.nchannels - 1))];
    return true;
}

// Runs a renderer with POV-Ray's command line; -1 if it failed or wrote no image.
int speckles_of(const std::string& exe, const std::string& scene, const std::string& png, bool povray) {
    std::filesystem::remove(png);
    const std::string dir = std::filesystem::path(scene).parent_path().string();
    std::string cmd = "'" + exe + "' +I'" + scene + "' +O'" + png + "' +W320 +H240 -A -D -V -GA +FN +L'" + dir + "'";
    if (povray) cmd += " -P +WT1";
    cmd += " > /dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) return -1;
    RgbImage im;
    if (!read_png(png, im)) return -1;
    return count_speckles(im);
}

std::string which(const std::string& name) {
    const char* path = std::getenv("PATH");
    if (!path) return "";
    std::string p = path;
    std::size_t s = 0;
    while (s <= p.size()) {
        const std::size_t e = p.find(':', s);
        const std::string dir = p.substr(s, e == std::string::npos ? std::string::npos : e - s);
        const std::string cand = dir + "/" + name;
        if (!dir.empty() && std::filesystem::exists(cand)) return cand;
        if (e == std::string::npos) break;
        s = e + 1;
    }
    return "";
}

}  // namespace

int main(int argc, char** argv) {
    uint64_t rays = 1000000;
    int threads = 2;
    std::string only, solid_filter, povtrace = std::string(POVTRACE_BINARY_DIR) + "/povtrace", povray = which("povray");
    std::string out = std::filesystem::temp_directory_path().string() + "/povtrace-stress";
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "%s needs a value\n", a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--rays") rays = std::strtoull(next().c_str(), nullptr, 10);
        else if (a == "--threads") threads = std::atoi(next().c_str());
        else if (a == "--only") only = next();
        else if (a == "--solid") solid_filter = next();
        else if (a == "--povtrace") povtrace = next();
        else if (a == "--povray") povray = next();
        else if (a == "--out") out = next();
        else {
            std::fprintf(stderr, "usage: %s [--rays N] [--threads T] [--only SECTION] [--solid NAME] [--povtrace PATH] [--povray PATH] [--out DIR]\n", argv[0]);
            return 2;
        }
    }
    if (threads < 1) threads = 1;
    auto want = [&](const char* s) { return only.empty() || only == s; };

    if (want("leaks")) {
        std::printf("\n## 1. Leaks through closed solids (%llu rays per solid over offsets 1, 1e3, 1e6 x scales 1e-3, 1, 1e3; bound 0)\n",
                    (unsigned long long)rays);
        std::printf("| solid | rays | leaks | wrong side | false exit |\n|---|---|---|---|---|\n");
        for (const SolidCase& sc : closed_solids()) {
            // --solid NAME: one solid's row only (long 10^7 runs can be split up)
            if (!solid_filter.empty() && sc.name != solid_filter) continue;
            const LeakFigures f = run_leak_case(sc, rays, 1234, threads);
            std::printf("| %s | %llu | %llu | %llu | %llu |\n", sc.name.c_str(), (unsigned long long)f.rays,
                        (unsigned long long)f.leaks, (unsigned long long)f.wrong_side, (unsigned long long)f.false_exit);
            std::fflush(stdout);
        }
    }
    if (want("reintersect")) {
        std::printf("\n## 2. Re-intersection (POV-Ray rule: tmin 1e-4, shadow 1e-3; bound 0 self-hits)\n");
        std::printf("| solid | camera hits | reflected self | refracted self | shadow self | refracted missed exit | tolerance skips |\n|---|---|---|---|---|---|---|\n");
        for (const SolidCase& sc : closed_solids()) {
            if (sc.bake) continue;
            const ReintersectFigures f = reintersect_case(sc, 2000, 555);
            std::printf("| %s | %llu | %llu | %llu | %llu | %llu | %llu |\n", sc.name.c_str(), (unsigned long long)f.hits,
                        (unsigned long long)f.reflected_self, (unsigned long long)f.refracted_self,
                        (unsigned long long)f.shadow_self, (unsigned long long)f.refracted_missed,
                        (unsigned long long)f.tolerance_skips);
            std::fflush(stdout);
        }
        std::printf("\n| \\|p\\| | smallest reliable gap g/\\|p\\| | g |\n|---|---|---|\n");
        for (double p : {1e-6, 1e-3, 1.0, 1e3, 1e6}) {
            const double g = smallest_gap(p, 1000, 77);
            std::printf("| %g | %g | %g |\n", p, g, g > 0 ? g * p : -1.0);
        }
    }
    if (want("accuracy")) {
        std::printf("\n## 3. Accuracy of t against __float128 truth\n");
        std::printf("| shape | D/r | rays | max \\|dt\\|/t | max \\|dt\\|/r | crossing-count mismatches |\n|---|---|---|---|---|---|\n");
        for (int shape = 0; shape < 3; ++shape)
            for (double ratio : {1.5, 10.0, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7}) {
                const bool torus = shape == 2;
                const AccuracyFigures f = t_accuracy(torus, ratio, torus ? 3000 : 30000, 99 + uint64_t(ratio), shape == 1);
                std::printf("| %s | %g | %llu | %.3g | %.3g | %llu |\n", torus ? "torus" : shape == 1 ? "sphere (scaled)" : "sphere",
                            ratio, (unsigned long long)f.rays, f.max_rel_t, f.max_err_over_r, (unsigned long long)f.count_mismatch);
            }
        std::printf("\n| shape | delta | rays | false hits | false misses |\n|---|---|---|---|---|\n");
        for (int torus = 0; torus < 2; ++torus)
            for (double delta = 1e-2; delta >= 1e-12 * 0.999; delta *= 0.1) {
                const GrazingFigures g = grazing(torus != 0, delta, 20000, 7 + uint64_t(1.0 / delta));
                std::printf("| %s | %g | %llu | %llu | %llu |\n", torus ? "torus" : "sphere", delta, (unsigned long long)g.rays,
                            (unsigned long long)g.false_hits, (unsigned long long)g.false_misses);
            }
    }
    if (want("quartic")) {
        std::printf("\n## 4. Quartic solver (polynomial_roots), CGAL exact coefficients; bound 1e-10 and 0 missed on separated roots\n");
        std::printf("| family | polynomials | roots (exact sign changes) | missed | spurious | max rel err (true roots, simple) | max rel err (known roots) |\n|---|---|---|---|---|---|---|\n");
        for (const char* fam : {"separated", "spread", "double", "cluster"}) {
            const QuarticFigures f = quartic_family(fam, 200000, 4242);
            std::printf("| %s | %llu | %llu | %llu | %llu | %.3g | %.3g |\n", fam, (unsigned long long)f.polys,
                        (unsigned long long)f.roots, (unsigned long long)f.missed, (unsigned long long)f.spurious,
                        f.max_rel_err, f.max_rel_err_known);
        }
    }
    if (want("speckle")) {
        std::filesystem::create_directories(out);
        std::printf("\n## 5/7. Speckle pixels, 320x240, no AA (rule: tests/unit/stress/speckle.hpp; bound 0 for povtrace)\n");
        std::printf("| scene | povtrace (in-process) | povtrace exe | POV-Ray 3.7 |\n|---|---|---|---|\n");
        for (const char* name : {"coincident_difference.pov", "coincident_union.pov", "coincident_merge.pov",
                                 "thin_torus_far.pov", "thin_torus_far_lit.pov", "far_objects.pov", "far_torus_edge.pov"}) {
            const std::string scene = stress_scene(name);
            const int ours = count_speckles(to_rgb(render_file(scene, 320, 240)));
            const std::string base = out + "/" + std::filesystem::path(name).stem().string();
            const int exe = std::filesystem::exists(povtrace) ? speckles_of(povtrace, scene, base + ".povtrace.png", false) : -1;
            const int pr = povray.empty() ? -1 : speckles_of(povray, scene, base + ".povray.png", true);
            std::printf("| %s | %d | %d | %d |\n", name, ours, exe, pr);
            std::fflush(stdout);
        }
        std::printf("(-1: renderer not found or failed; images in %s)\n", out.c_str());
    }
    return 0;
}
