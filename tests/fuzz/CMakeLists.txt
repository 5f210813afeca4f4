# Built only with -DPOVTRACE_FUZZ=ON and clang (see README, "Fuzzing").
add_executable(povtrace_parser_fuzz parser_fuzz.cpp)
target_compile_options(povtrace_parser_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(povtrace_parser_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(povtrace_parser_fuzz PRIVATE povtrace_parser)
