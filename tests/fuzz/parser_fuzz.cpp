// libFuzzer target for the scene-language parser: any input must either parse or raise
// pov::SceneError; crashes, hangs, leaks and sanitizer reports are findings.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.hpp"
#include "scene/diagnostic.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    povtrace_fuzz::initialize("povtrace_parser_fuzz");
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        (void)pov::parse::load_scene_from_string(text, "fuzz.pov", povtrace_fuzz::parse_options());
    } catch (const pov::SceneError&) {
    }
    povtrace_fuzz::empty_scratch();
    return 0;
}
