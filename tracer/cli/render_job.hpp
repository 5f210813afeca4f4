#pragma once
// One frame (or the still) of a povtrace run, as the single-process loop (app.cpp) and the MPI
// runner (mpi/mpi_run.cpp) both need it: the frames to render, the scene parsed with the
// frame's values, and the part of the image to trace (docs/animation.md).
#include <memory>
#include <string>
#include <vector>

#include "parser/load_scene.hpp"
#include "scene/scene.hpp"
#include "tracer/cli/animation.hpp"
#include "tracer/cli/options.hpp"
#include "tracer/cli/region.hpp"
#include "tracer/geometry/render_scene.hpp"
#include "tracer/render/renderer.hpp"

namespace pov::cli {

struct FrameJob {
    std::string output;  // the frame's image file
    std::string target;  // what is written: the image, or its part file with --tile
    FrameValues values;
    int frame = 0;
};

// Every frame of the run in order (one job for a still).
std::vector<FrameJob> frame_jobs(const Options& o, const AnimationPlan& plan);

// The parser's options for a frame: include folders, declares, the frame's clock values and
// where #fopen may write.
parse::ParseOptions frame_parse_options(const Options& o, const std::string& output, const FrameValues& frame);

// A frame parsed and prepared for tracing.
struct PreparedFrame {
    std::unique_ptr<Scene> scene;
    std::unique_ptr<trace::RenderScene> render_scene;
    double parse_seconds = 0.0, prepare_seconds = 0.0;
};
PreparedFrame prepare_frame(const Options& o, const FrameJob& job);

// The render settings that trace `rect` only.
trace::RenderSettings settings_for(const Options& o, const PixelRect& rect);

// What a part's pixels depend on: parts of different renders must not be merged.
std::string render_key(const Options& o, const FrameValues& v, const PixelRect& area);

// Pixels outside `rect` black and opaque, as POV-Ray writes a partial render.
void black_outside(trace::Image& img, const PixelRect& rect);

}  // namespace pov::cli
