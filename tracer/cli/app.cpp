#include "tracer/cli/app.hpp"
#include "tracer/render/camera_warnings.hpp"

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>

#include "parser/load_scene.hpp"
#include "scene/diagnostic.hpp"
#include "tracer/cli/check.hpp"
#include "tracer/cli/image_output.hpp"
#include "tracer/cli/options.hpp"
#include "scene/memory_budget.hpp"
#include "tracer/geometry/render_scene.hpp"
#include "tracer/render/renderer.hpp"

#ifndef POVTRACE_VERSION
#error "POVTRACE_VERSION comes from project(VERSION) in CMakeLists.txt"
#endif

namespace pov::cli {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

void print_summary(const std::string& input, const std::string& output, const trace::RenderSettings& rs,
                   double parse_s, double prepare_s, const trace::RenderResult& result, size_t solids,
                   bool written) {
    const auto& r = result.rays;
    std::fprintf(stderr,
                 "povtrace: %s -> %s\n"
                 "  resolution   %d x %d, antialias %s\n"
                 "  parse        %.3f s\n"
                 "  prepare      %.3f s (%zu solids)\n"
                 "  render       %.3f s on %d threads\n"
                 "  rays         camera %llu, reflected %llu, refracted %llu, shadow %llu\n",
                 input.c_str(), written ? output.c_str() : "(not written)", rs.width, rs.height,
                 rs.antialias ? (rs.aa_method == trace::AaMethod::ErrorDriven ? "+AM3" : rs.aa_method == trace::AaMethod::Recursive ? "+AM2" : "+AM1") : "off", parse_s, prepare_s, solids,
                 result.seconds, result.threads, static_cast<unsigned long long>(r.camera),
                 static_cast<unsigned long long>(r.reflected), static_cast<unsigned long long>(r.refracted),
                 static_cast<unsigned long long>(r.shadow));
    if (result.photons_stored > 0)
        std::fprintf(stderr, "  photons      %zu shot, %zu stored\n", result.photons_shot, result.photons_stored);
}

parse::ParseOptions parse_options(const Options& options, const std::string& output) {
    parse::ParseOptions popts;
    popts.library_paths = options.library_paths;
    popts.declares = options.declares;
    popts.clock = options.clock;
    popts.image_width = options.render.width;
    popts.image_height = options.render.height;
    // Where #fopen may write (load_scene adds the scene's folder), as POV-Ray's default
    // povray.conf: the output's folder and its subfolders, the current folder itself.
    const std::string out_dir = std::filesystem::path(output).parent_path().string();
    popts.write_dirs.push_back({out_dir.empty() ? std::string(".") : out_dir, true});
    popts.write_dirs.push_back({".", false});
    for (const auto& d : options.allow_write) popts.write_dirs.push_back({d, true});
    return popts;
}

}  // namespace

int run(const std::vector<std::string>& args) {
    Options options;
    try {
        options = parse_command_line(args);
    } catch (const std::exception& e) {
        std::cerr << "povtrace: error: " << e.what() << "\n";
        return 1;
    }
    if (options.show_help) {
        std::cout << help_text();
        return 0;
    }
    if (options.show_version) {
        std::cout << "povtrace " << POVTRACE_VERSION << " (POV-Ray 3.7 scene language)\n";
        return 0;
    }
    memory::set_limit(options.memory_limit ? *options.memory_limit : memory::default_limit());
    if (options.input.empty()) {
        std::cerr << "povtrace: error: no input scene (use +I<file>; see --help)\n";
        return 1;
    }

    const std::string output = resolved_output_path(options);
    OutputSpec spec{output, resolved_file_type(options), options.bits_per_color, options.output_alpha};
    try {
        if (options.output_to_file && !options.check) check_output_writable(output);
    } catch (const std::exception& e) {
        std::cerr << "povtrace: error: " << e.what() << "\n";
        return 1;
    }

    try {
        const parse::ParseOptions popts = parse_options(options, output);
        if (options.check) return run_check(options.input, popts);

        const auto t0 = Clock::now();
        const Scene scene = parse::load_scene(options.input, popts);
        const double parse_s = seconds_since(t0);

        const auto t1 = Clock::now();
        const trace::RenderScene prepared(scene);
        const double prepare_s = seconds_since(t1);

        for (const std::string& w : trace::camera_warnings(prepared)) std::cerr << "povtrace: warning: " << w << "\n";
        const trace::RenderResult result = trace::render(prepared, options.render);

        for (const std::string& w : prepared.end_of_render_warnings()) std::cerr << "povtrace: warning: " << w << "\n";
        if (options.output_to_file) write_image(result.image, scene.working_gamma(), spec);
        print_summary(options.input, output, options.render, parse_s, prepare_s, result,
                      prepared.solid_count(), options.output_to_file);
        return 0;
    } catch (const SceneError& e) {
        std::cerr << e.format() << "\n";
        return 1;
    } catch (const std::bad_alloc&) {
        if (memory::limit() != 0)
            std::cerr << "povtrace: error: out of memory: the scene needs more than the limit of "
                      << ((memory::limit() + (1u << 20) - 1) >> 20) << " MiB (--memory-limit=SIZE sets it; 0 = none)\n";
        else
            std::cerr << "povtrace: error: out of memory\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "povtrace: error: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace pov::cli
