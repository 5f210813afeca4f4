#pragma once
// What the libFuzzer targets share: the stack check, the one scratch folder inputs may write
// to, and the parse options that bound the work of one input.
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "parser/load_scene.hpp"

namespace povtrace_fuzz {

// The interpreter runs on the fuzzer's thread (no 512 MB thread per execution: creating and
// unpoisoning it under ASan cost ~5 ms, which held the fuzzer at ~180 executions/s).
// DepthGuard allows 1000 nesting levels; with ASan frames that needs far more than the
// default 8 MB of stack, so the run must raise the limit (`ulimit -s 1048576`).
constexpr rlim_t kStackNeeded = rlim_t(512) << 20;
// The only folder inputs may write to (a fixed name, so that the fuzzer can learn it).
inline const char* const kScratch = "/tmp/povtrace-fuzz-scratch";

inline void initialize(const char* target) {
    rlimit r{};
    if (getrlimit(RLIMIT_STACK, &r) == 0 && r.rlim_cur != RLIM_INFINITY && r.rlim_cur < kStackNeeded) {
        std::fprintf(stderr, "%s: the stack limit is %llu KB; run it under `ulimit -s 1048576`\n", target,
                     static_cast<unsigned long long>(r.rlim_cur / 1024));
        std::exit(2);
    }
    std::error_code ec;
    std::filesystem::create_directories(kScratch, ec);
}

inline pov::parse::ParseOptions parse_options() {
    pov::parse::ParseOptions options;
    options.message_sink = [](const std::string&) {};
    // No include folders: an #include fails fast instead of re-parsing colors.inc on every
    // execution (thousands of executions a second instead of ~50). The include files are
    // covered by the parser tests.
    options.use_default_library = false;
    // #fopen ... write may create files only in the scratch folder, emptied after every input,
    // so that #write, #read of what was written and #fclose are fuzzed too.
    options.write_dirs = {{kScratch, true}};
    // A bound on the work one input may cause: #while/#for loops and recursive macros end in
    // an error after this many tokens: ten times what a 4 KB input holds (~2000 tokens). 200000
    // let 0.5% of the inputs take 75% of the time (up to 1.5 s each under ASan).
    options.max_tokens = 20000;
    options.parse_stack_bytes = 0;
    // Below ASan's 64 MB: beyond it ASan stops unpoisoning the stack and reports false positives.
    options.max_stack_bytes = std::size_t(48) << 20;
    return options;
}

inline void empty_scratch() {
    std::error_code ec;
    if (!std::filesystem::is_empty(kScratch, ec))
        for (const auto& e : std::filesystem::directory_iterator(kScratch, ec)) std::filesystem::remove_all(e.path(), ec);
}

}  // namespace povtrace_fuzz
