cmake_minimum_required(VERSION 3.20)
project(povtrace VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(POVTRACE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(POVTRACE_WERROR "Treat warnings as errors" OFF)
option(POVTRACE_TESTS "Build the test suite" ON)
option(POVTRACE_FUZZ "Build the libFuzzer parser target (clang only)" OFF)
# Unity build: each target's sources compiled in batches (CMake's default of 8 files), the
# headers (PEGTL, the scene types, Catch2) parsed once per batch instead of once per file. The
# README's set-up and test commands turn it on; for editing leave it off (a changed file then
# recompiles alone). Names at file scope must differ between the files of a target
# (docs/building.md).
option(POVTRACE_UNITY "Unity (batched) build of every target" OFF)
option(POVTRACE_MPI "Build povtrace to share tiles over MPI ranks (Debian libopenmpi-dev; docs/mpi.md)" OFF)
if(POVTRACE_UNITY)
  set(CMAKE_UNITY_BUILD ON)
endif()
option(POVTRACE_X86_64_V3 "Compile for x86-64-v3 (AVX2, FMA, BMI2) when the build machine runs it" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
# No contraction of a * b + c into FMA: results are the same at every instruction-set level.
add_compile_options(-ffp-contract=off)
if(POVTRACE_X86_64_V3 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  # ~5% less CPU time (csg_nested_glass), images bit-identical. Only if a program built so
  # runs here and the CPU reports the features: the build machine is the one that renders.
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS -march=x86-64-v3)
  check_cxx_source_runs("int main() { __builtin_cpu_init(); return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") && __builtin_cpu_supports(\"bmi2\") ? 0 : 1; }"
                        POVTRACE_HAVE_X86_64_V3)
  unset(CMAKE_REQUIRED_FLAGS)
  if(POVTRACE_HAVE_X86_64_V3)
    add_compile_options(-march=x86-64-v3)
  endif()
endif()
if(POVTRACE_WERROR)
  add_compile_options(-Werror)
endif()
if(POVTRACE_SANITIZE OR POVTRACE_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(POVTRACE_FUZZ)
  # Instrument every library for coverage; the fuzzer's main comes from tests/fuzz.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(pegtl REQUIRED)
find_package(glm REQUIRED)
find_package(TBB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

# scene/: plain value types
file(GLOB_RECURSE SCENE_SOURCES CONFIGURE_DEPENDS scene/*.cpp)
add_library(povtrace_scene STATIC ${SCENE_SOURCES})
target_include_directories(povtrace_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(povtrace_scene PUBLIC glm::glm)

# grammar/: PEGTL rules only (header-only)
add_library(povtrace_grammar INTERFACE)
target_include_directories(povtrace_grammar INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(povtrace_grammar INTERFACE taocpp::pegtl)

# parser/: the scene-language interpreter
file(GLOB_RECURSE PARSER_SOURCES CONFIGURE_DEPENDS parser/*.cpp)
add_library(povtrace_parser STATIC ${PARSER_SOURCES})
target_link_libraries(povtrace_parser PUBLIC povtrace_scene povtrace_grammar povtrace_texture)  # images are read while parsing
target_link_libraries(povtrace_parser PUBLIC povtrace_geometry)  # trace() intersects the object while parsing
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # The keyword table is one PEGTL sor<> of ~500 alternatives: deeper than clang's default fold limit.
  target_compile_options(povtrace_parser PRIVATE -fbracket-depth=1024)
endif()

# tracer/geometry/: render form, shapes, CSG interval lists, BVH (no PEGTL, no OpenImageIO)
file(GLOB_RECURSE GEOMETRY_SOURCES CONFIGURE_DEPENDS tracer/geometry/*.cpp)
add_library(povtrace_geometry STATIC ${GEOMETRY_SOURCES})
# the surfaces carry their prepared appearance (tracer/texture)
target_link_libraries(povtrace_geometry PUBLIC povtrace_scene povtrace_texture)

# tracer/texture/: patterns, noise, image maps (no OpenImageIO: images are read through the module)
file(GLOB_RECURSE TEXTURE_SOURCES CONFIGURE_DEPENDS tracer/texture/*.cpp tracer/function/*.cpp)  # functions evaluate patterns and pigments, patterns evaluate functions
add_library(povtrace_texture STATIC ${TEXTURE_SOURCES})
find_package(ZLIB REQUIRED)
target_link_libraries(povtrace_texture PUBLIC povtrace_scene ZLIB::ZLIB ${CMAKE_DL_LIBS})
target_compile_definitions(povtrace_texture PRIVATE POVTRACE_PLUGIN_DIR="${CMAKE_BINARY_DIR}")

# tracer/render/: the Whitted integrator, sampling, the tiled image loop
file(GLOB_RECURSE RENDER_SOURCES CONFIGURE_DEPENDS tracer/render/*.cpp)
add_library(povtrace_render STATIC ${RENDER_SOURCES})
target_link_libraries(povtrace_render PUBLIC povtrace_geometry povtrace_texture TBB::tbb)

# tracer/cli/: the command-line program and image output (PNG, PPM, TGA and HDR written
# directly, PNG deflated with zlib; EXR through OpenImageIO in a module loaded only when needed).
find_package(ZLIB REQUIRED)
file(GLOB CLI_LIB_SOURCES CONFIGURE_DEPENDS tracer/cli/*.cpp)
list(FILTER CLI_LIB_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(povtrace_cli STATIC ${CLI_LIB_SOURCES})
target_link_libraries(povtrace_cli PUBLIC povtrace_parser povtrace_render ZLIB::ZLIB ${CMAKE_DL_LIBS})
target_compile_definitions(povtrace_cli PRIVATE POVTRACE_PLUGIN_DIR="${CMAKE_BINARY_DIR}"
                                          POVTRACE_VERSION="${PROJECT_VERSION}")

add_library(povtrace_oiio MODULE tracer/cli/oiio/oiio_writer.cpp tracer/cli/oiio/oiio_reader.cpp)
target_include_directories(povtrace_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(povtrace_oiio PRIVATE PkgConfig::OIIO)
set_target_properties(povtrace_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                      CXX_VISIBILITY_PRESET hidden)

add_executable(povtrace tracer/cli/main.cpp)
target_link_libraries(povtrace PRIVATE povtrace_cli)
set_target_properties(povtrace PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(povtrace povtrace_oiio)
if(POVTRACE_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_sources(povtrace PRIVATE tracer/cli/mpi/mpi_run.cpp)
  target_include_directories(povtrace PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(povtrace PRIVATE MPI::MPI_CXX)
  target_compile_definitions(povtrace PRIVATE POVTRACE_MPI=1)
endif()

if(POVTRACE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(POVTRACE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
