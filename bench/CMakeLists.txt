# Benchmark helpers (see bench/README.md). bench/run.sh builds these with povtrace.
add_executable(image_error image_error.cpp)
target_link_libraries(image_error PRIVATE PkgConfig::OIIO)
set_target_properties(image_error PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
