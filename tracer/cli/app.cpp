#include "tracer/cli/app.hpp"
#include "tracer/render/camera_warnings.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>

#include "parser/load_scene.hpp"
#include "scene/diagnostic.hpp"
#include "tracer/cli/animation.hpp"
#include "tracer/cli/check.hpp"
#include "tracer/cli/part_file.hpp"
#include "tracer/cli/region.hpp"
#include "tracer/cli/render_job.hpp"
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

// Parses, prepares and renders one frame (or the still), then writes its image or part file.
int render_one(const Options& options, const FrameJob& job) {
    try {
        const PixelRect area = render_region(options.region, options.render.width, options.render.height);
        const PixelRect rect = options.tile ? tile_band(area, options.tile->first, options.tile->second) : area;
        if (area.empty())
            std::cerr << "povtrace: warning: the end row or column is before the start: nothing is rendered\n";
        const PreparedFrame frame = prepare_frame(options, job);
        const trace::RenderSettings rs = settings_for(options, rect);

        for (const std::string& w : trace::camera_warnings(*frame.render_scene)) std::cerr << "povtrace: warning: " << w << "\n";
        trace::RenderResult result = trace::render(*frame.render_scene, rs);

        for (const std::string& w : frame.render_scene->end_of_render_warnings()) std::cerr << "povtrace: warning: " << w << "\n";
        if (options.output_to_file) {
            if (options.tile) {
                PartHeader h;
                h.width = rs.width;
                h.height = rs.height;
                h.area = area;
                h.rect = rect;
                h.working_gamma = frame.scene->working_gamma();
                h.key = render_key(options, job.values, area);
                write_part(job.target, h, result.image);
            } else {
                black_outside(result.image, rect);
                const OutputSpec spec{job.target, resolved_file_type(options), options.bits_per_color, options.output_alpha};
                write_image(result.image, frame.scene->working_gamma(), spec);
            }
        }
        print_summary(options.input, job.target, rs, frame.parse_seconds, frame.prepare_seconds, result,
                      frame.render_scene->solid_count(), options.output_to_file);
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

// povtrace --merge +O<image> [parts...]: the parts (default: every <image>.tile*of*.part)
// assembled and written as the full render would have written them.
int run_merge(const Options& options) {
    try {
        if (options.output.empty()) throw OptionError("--merge needs the output image (+O<file>)");
        const std::string output = resolved_output_path(options);
        std::vector<std::string> names = options.merge_parts;
        if (names.empty()) names = find_part_files(output);
        if (names.empty()) throw std::runtime_error("no part files '" + output + ".tile*of*.part' to merge");
        std::vector<Part> parts;
        for (const std::string& n : names) parts.push_back(read_part(n));
        const trace::Image img = merge_parts(parts, names);
        check_output_writable(output);
        const OutputSpec spec{output, resolved_file_type(options), options.bits_per_color, options.output_alpha};
        write_image(img, parts.front().header.working_gamma, spec);
        std::fprintf(stderr, "povtrace: merged %zu part files -> %s\n", names.size(), output.c_str());
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "povtrace: error: " << e.what() << "\n";
        return 1;
    }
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
    if (options.merge_requested) return run_merge(options);
    if (options.input.empty()) {
        std::cerr << "povtrace: error: no input scene (use +I<file>; see --help)\n";
        return 1;
    }
    AnimationPlan plan;
    try {
        plan = plan_animation(options.animation);
        (void)render_region(options.region, options.render.width, options.render.height);  // its errors first
    } catch (const std::exception& e) {
        std::cerr << "povtrace: error: " << e.what() << "\n";
        return 1;
    }

    // One job per frame (a still is one job), each parsed afresh with its own clock.
    const std::vector<FrameJob> jobs = frame_jobs(options, plan);
    try {
        for (const FrameJob& job : jobs)
            if (options.output_to_file && !options.check) check_output_writable(job.target);
    } catch (const std::exception& e) {
        std::cerr << "povtrace: error: " << e.what() << "\n";
        return 1;
    }
    if (options.check) return run_check(options.input, frame_parse_options(options, jobs.front().output, jobs.front().values));

    const auto all_start = Clock::now();
    size_t done = 0, skipped = 0;
    for (const FrameJob& job : jobs) {
        const std::string& target = job.target;
        if (plan.animated)
            std::fprintf(stderr, "povtrace: rendering frame %d of %d (frame_number %d, clock %g) -> %s\n",
                         job.frame - plan.subset_start + 1, plan.total_frames(), job.frame, job.values.clock,
                         target.c_str());
        // +C: POV-Ray skips a render whose output file exists (it is written whole, by rename).
        std::error_code ec;
        if (options.continue_trace && options.output_to_file && std::filesystem::file_size(target, ec) > 0 && !ec) {
            std::fprintf(stderr, "povtrace: %s exists: skipped (+C)\n", target.c_str());
            ++skipped;
            continue;
        }
        const int rc = render_one(options, job);
        if (rc != 0) return rc;
        ++done;
        if (plan.animated)
            std::fprintf(stderr, "povtrace: animation %zu of %zu frames done (%.0f%%), %.3f s so far\n",
                         done + skipped, jobs.size(), 100.0 * double(done + skipped) / double(jobs.size()),
                         seconds_since(all_start));
    }
    if (plan.animated)
        std::fprintf(stderr, "povtrace: %zu frames rendered, %zu skipped, %.3f s in all\n", done, skipped,
                     seconds_since(all_start));
    return 0;
}

}  // namespace pov::cli
