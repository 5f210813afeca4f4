#include "tracer/cli/render_job.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

namespace pov::cli {

namespace {
double seconds_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}
}  // namespace

std::vector<FrameJob> frame_jobs(const Options& o, const AnimationPlan& plan) {
    std::vector<FrameJob> jobs;
    auto add = [&](std::string output, const FrameValues& v, int frame) {
        std::string target = o.tile ? tile_part_path(output, o.tile->first, o.tile->second) : output;
        jobs.push_back({std::move(output), std::move(target), v, frame});
    };
    if (!plan.animated) add(resolved_output_path(o), still_values(o), 0);
    else
        for (int f : plan.frames()) add(frame_output_path(o, f, plan.digits), frame_values(plan, f), f);
    return jobs;
}

parse::ParseOptions frame_parse_options(const Options& options, const std::string& output, const FrameValues& frame) {
    parse::ParseOptions popts;
    popts.library_paths = options.library_paths;
    popts.declares = options.declares;
    popts.clock = frame.clock;
    popts.clock_delta = frame.clock_delta;
    popts.initial_clock = frame.initial_clock;
    popts.final_clock = frame.final_clock;
    popts.frame_number = frame.frame_number;
    popts.initial_frame = frame.initial_frame;
    popts.final_frame = frame.final_frame;
    popts.clock_on = frame.clock_on;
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

PreparedFrame prepare_frame(const Options& o, const FrameJob& job) {
    using Clock = std::chrono::steady_clock;
    PreparedFrame f;
    const auto t0 = Clock::now();
    f.scene = std::make_unique<Scene>(parse::load_scene(o.input, frame_parse_options(o, job.output, job.values)));
    const auto t1 = Clock::now();
    f.render_scene = std::make_unique<trace::RenderScene>(*f.scene);
    f.parse_seconds = seconds_between(t0, t1);
    f.prepare_seconds = seconds_between(t1, Clock::now());
    return f;
}

trace::RenderSettings settings_for(const Options& o, const PixelRect& rect) {
    trace::RenderSettings rs = o.render;
    rs.region_x0 = rect.x0;
    rs.region_y0 = rect.y0;
    rs.region_x1 = rect.x1;
    rs.region_y1 = rect.y1;
    return rs;
}

std::string render_key(const Options& o, const FrameValues& v, const PixelRect& area) {
    const auto& r = o.render;
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "%s %dx%d area %d,%d-%d,%d aa %d/%d/%.17g/%d/%d/%.17g/%.17g q%d ua%d clock %.17g frame %.17g",
                  std::filesystem::path(o.input).filename().string().c_str(), r.width, r.height, area.x0, area.y0,
                  area.x1, area.y1, int(r.antialias), int(r.aa_method), r.aa_threshold, r.aa_depth, int(r.jitter),
                  r.jitter_amount, r.aa_gamma, r.quality, int(r.alpha), v.clock, v.frame_number);
    std::string key = buf;
    for (const auto& [name, value] : o.declares) key += " " + name + "=" + value;
    return key;
}

void black_outside(trace::Image& img, const PixelRect& r) {
    if (r.x0 == 0 && r.y0 == 0 && r.x1 == img.width && r.y1 == img.height) return;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            if (x < r.x0 || x >= r.x1 || y < r.y0 || y >= r.y1) {
                const size_t i = size_t(y) * size_t(img.width) + size_t(x);
                img.color[i] = RGB(0.0);
                img.alpha[i] = 1.0;
            }
}

}  // namespace pov::cli
