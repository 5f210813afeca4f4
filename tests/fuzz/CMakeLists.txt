# Built only with -DPOVTRACE_FUZZ=ON and clang (see README, "Fuzzing").
add_executable(povtrace_parser_fuzz parser_fuzz.cpp)
target_compile_options(povtrace_parser_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(povtrace_parser_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(povtrace_parser_fuzz PRIVATE povtrace_parser)

# The renderer too: each input that parses is prepared and rendered at 8x6 (render_fuzz.cpp).
add_executable(povtrace_render_fuzz render_fuzz.cpp)
target_compile_options(povtrace_render_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(povtrace_render_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(povtrace_render_fuzz PRIVATE povtrace_parser povtrace_render)

# The binary files read by povtrace's own code: df3, TrueType, PNG and GIF palettes (file_fuzz.cpp).
add_executable(povtrace_file_fuzz file_fuzz.cpp)
target_compile_options(povtrace_file_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(povtrace_file_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(povtrace_file_fuzz PRIVATE povtrace_texture)
