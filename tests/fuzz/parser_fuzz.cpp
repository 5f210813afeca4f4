// libFuzzer target for the scene-language parser: any input must either parse or raise
// pov::SceneError; crashes, hangs, leaks and sanitizer reports are findings.
#include <cstddef>
#include <cstdint>
#include <string>

#include "parser/load_scene.hpp"
#include "scene/diagnostic.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    pov::parse::ParseOptions options;
    options.message_sink = [](const std::string&) {};
    options.use_default_library = true;  // the standard include files are part of the surface
    try {
        (void)pov::parse::load_scene_from_string(text, "fuzz.pov", options);
    } catch (const pov::SceneError&) {
    }
    return 0;
}
