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
    // No include folders: an #include fails fast instead of re-parsing colors.inc on every
    // execution (thousands of executions a second instead of ~50). The include files are
    // covered by the parser tests.
    options.use_default_library = false;
    try {
        (void)pov::parse::load_scene_from_string(text, "fuzz.pov", options);
    } catch (const pov::SceneError&) {
    }
    return 0;
}
