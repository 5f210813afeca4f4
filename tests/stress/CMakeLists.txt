# Numerical stress suite (issue 3, items 1-7): the figures tool and render stress scenes.
# The Catch2 checks live in tests/unit/stress (povtrace_stress_tests); they and the tool share
# the headers there. Ground truth: long double, __float128 and CGAL exact number types.
if(TARGET povtrace_stress_tests)
  target_link_libraries(povtrace_stress_tests PRIVATE povtrace_parser)
  target_compile_options(povtrace_stress_tests PRIVATE -fext-numeric-literals)
  target_link_libraries(povtrace_stress_tests PRIVATE quadmath)
endif()
