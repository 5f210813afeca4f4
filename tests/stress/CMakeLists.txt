# Numerical stress suite (issue 3, items 1-7): the figures tool and render stress scenes.
# The Catch2 checks live in tests/unit/stress (povtrace_stress_tests); they and the tool share
# the headers there. Ground truth: long double, __float128 and CGAL exact number types.
if(TARGET povtrace_stress_tests)
  target_link_libraries(povtrace_stress_tests PRIVATE povtrace_parser)
  target_link_libraries(povtrace_stress_tests PRIVATE quadmath)
endif()

find_package(CGAL QUIET)
if(CGAL_FOUND)
  add_executable(povtrace_stress_report report.cpp)
  target_link_libraries(povtrace_stress_report PRIVATE povtrace_parser povtrace_render CGAL::CGAL quadmath PkgConfig::OIIO)
  target_compile_definitions(povtrace_stress_report PRIVATE
    POVTRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" POVTRACE_BINARY_DIR="${PROJECT_BINARY_DIR}")
endif()
