#pragma once
// Public entry points of the scene-language interpreter.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "scene/scene.hpp"

namespace pov::parse {

struct ParseOptions {
    std::vector<std::string> library_paths;                    // +L dirs, searched after the scene's folder
    std::vector<std::pair<std::string, std::string>> declares;  // Declare=Name=Value (float text, or a string)
    double clock = 0.0;                                         // +K, or the frame's clock
    // What the animation keywords read (docs/animation.md); POV-Ray makes them all 0 in a still.
    double clock_delta = 0.0, initial_clock = 0.0, final_clock = 0.0;
    double frame_number = 0.0, initial_frame = 0.0, final_frame = 0.0;
    bool clock_on = false;                                      // a clock was given (+K, or animating)
    int image_width = 800, image_height = 600;                  // for image_width/image_height
    std::function<void(const std::string&)> message_sink;       // #debug/#warning text and warnings; default: stderr
    bool use_default_library = true;                            // append POV-Ray's installed include dir
    // Check mode (povtrace --check): each use of a feature povtrace does not implement is
    // handed here instead of ending the parse, and parsing goes on with a placeholder (an
    // unsupported shape is skipped, an unsupported function call is 0, ...), so that every
    // such feature of the scene is seen. Unset: the first one is a SceneError, as in a render.
    std::function<void(const UnsupportedFeature&)> unsupported_sink;

    // #fopen ... write/append may create files only inside these folders (POV-Ray's
    // [File I/O Security] "restricted": read+write paths). load_scene() adds the scene file's
    // folder; the povtrace program adds the output image's folder, the current folder (that
    // folder only, as POV-Ray's default povray.conf `read+write = .`) and each --allow-write
    // folder. Reading (#fopen ... read) searches like #include and is not restricted.
    struct WriteDir {
        std::string path;
        bool subfolders = true;  // also every folder below `path`
    };
    std::vector<WriteDir> write_dirs;  // {"/", true} permits every folder

    // Limits for untrusted input (the fuzzer); 0 = none. Every token the interpreter fetches
    // counts, so loops and macro calls, which re-read their tokens, are bounded too.
    std::uint64_t max_tokens = 0;
    // The interpreter recurses once per nesting level and runs on a thread with this much
    // stack; 0 = on the calling thread, whose stack must then be as large (see DepthGuard).
    std::size_t parse_stack_bytes = std::size_t(512) << 20;
    // Nesting also ends in "nesting too deep" once the interpreter's stack use passes this many
    // bytes (0 = 3/4 of parse_stack_bytes, or no byte bound when that is 0). The fuzzer sets
    // 48 MB: ASan stops tracking stacks that grow beyond 64 MB and then reports false positives.
    std::size_t max_stack_bytes = 0;
};

// Throws pov::SceneError (file:line:column + source line) on any error.
pov::Scene load_scene(const std::string& path, const ParseOptions& options);
pov::Scene load_scene_from_string(const std::string& text, const std::string& name, const ParseOptions& options);

// POV-Ray's standard include folder(s), found at run time: Library_Path lines of the
// povray.ini named by $POVINI, ~/.povray/3.7/povray.ini, /etc/povray/3.7/povray.ini,
// /usr/local/etc/povray/3.7/povray.ini, then /usr/share/povray-3.7/include and
// /usr/local/share/povray-3.7/include when they exist.
std::vector<std::string> default_library_paths();

}  // namespace pov::parse
