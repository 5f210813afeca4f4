find_package(Catch2 REQUIRED)
include(Catch)

add_library(povtrace_catch_main OBJECT catch_main.cpp)
target_link_libraries(povtrace_catch_main PUBLIC Catch2::Catch2)
if(POVTRACE_SANITIZE)
  target_compile_options(povtrace_catch_main PRIVATE -fno-sanitize=undefined)
endif()

# A test whose prerequisite is missing is still listed, and ctest counts it as skipped (not
# passed, not vanished): it prints POVTRACE_SKIPPED and the reason. Unit tests that find a
# prerequisite missing at run time print the same marker (see tests/skip.hpp).
set(POVTRACE_SKIP_MARKER "POVTRACE_SKIPPED:")
function(povtrace_skipped_test name reason)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "${POVTRACE_SKIP_MARKER} ${reason}")
  set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "${POVTRACE_SKIP_MARKER}")
endfunction()

# Unit tests: one executable per area, tests/unit/<area>/*.cpp, linked against that
# area's library (parser, geometry, render, texture, cli).
function(povtrace_unit_tests area lib)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${area}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(povtrace_${area}_tests ${sources} $<TARGET_OBJECTS:povtrace_catch_main>)
  target_link_libraries(povtrace_${area}_tests PRIVATE ${lib} Catch2::Catch2)
  target_include_directories(povtrace_${area}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Test files are written one by one (helpers of the same name, using-directives): no unity
  # build for them; the precompiled Catch2 header below is their shared part.
  set_target_properties(povtrace_${area}_tests PROPERTIES UNITY_BUILD OFF)
  # Catch2's header is a third of a test file's compile time: precompile it once per program
  # (not under a compiler launcher such as ccache, which would stop caching these files).
  if(NOT CMAKE_CXX_COMPILER_LAUNCHER)
    target_precompile_headers(povtrace_${area}_tests PRIVATE <catch2/catch.hpp> <string> <vector> <memory>)
  endif()
  # Sanitizer build: the libraries keep ASan and UBSan; the test files themselves get ASan only.
  # UBSan doubled their compile time (Catch2's expanded assertions) and checks no library code.
  if(POVTRACE_SANITIZE)
    target_compile_options(povtrace_${area}_tests PRIVATE -fno-sanitize=undefined)
  endif()
  target_compile_definitions(povtrace_${area}_tests PRIVATE
    POVTRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" POVTRACE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # --warn NoTests: a ctest entry whose name matches no test case fails instead of passing
  # empty (a ';' in a test name once split it into two names that ran nothing).
  catch_discover_tests(povtrace_${area}_tests TEST_PREFIX "${area}: " EXTRA_ARGS --warn NoTests
                       PROPERTIES SKIP_REGULAR_EXPRESSION "${POVTRACE_SKIP_MARKER}" LABELS "unit;${area}")
endfunction()

povtrace_unit_tests(parser povtrace_parser)
povtrace_unit_tests(geometry povtrace_geometry)
povtrace_unit_tests(render povtrace_render)
povtrace_unit_tests(texture povtrace_texture)
povtrace_unit_tests(cli "povtrace_cli;PkgConfig::OIIO")
# Numerical stress tests (issue: numerical stability): ground truth from CGAL's exact number types.
find_package(CGAL QUIET)
if(CGAL_FOUND)
  povtrace_unit_tests(stress "povtrace_render;CGAL::CGAL")
else()
  povtrace_skipped_test("stress: (all)" "CGAL not found (Debian package libcgal-dev)")
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/stress/CMakeLists.txt)
  add_subdirectory(stress)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/errors/CMakeLists.txt)
  add_subdirectory(errors)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/image/CMakeLists.txt)
  add_subdirectory(image)
endif()
if(POVTRACE_MPI)
  add_subdirectory(mpi)       # mpirun -np 2 against one process (docs/mpi.md)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/blender/CMakeLists.txt)
  add_subdirectory(blender)   # after image/: uses compare_images
endif()

# The cli tests run the povtrace executable end to end.
if(TARGET povtrace_cli_tests)
  add_dependencies(povtrace_cli_tests povtrace)
endif()
# The texture tests read images through the OpenImageIO module.
if(TARGET povtrace_texture_tests)
  add_dependencies(povtrace_texture_tests povtrace_oiio)
endif()
