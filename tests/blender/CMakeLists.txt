# Blender tests: scenes built in Blender (tests/blender/scenes/*.py) and exported by Blender's own
# POV-Ray exporter add-on, rendered by POV-Ray and by povtrace from the exporter's .pov and .ini,
# and compared (see docs/blender.md).
#
#   ctest -L blender                     all of them (blender:export runs first, as a fixture)
#   ctest -R blender:mirror_glass        one scene (the export runs too)
#
# Registered only where Blender (with its POV-Ray add-on) and POV-Ray are found; otherwise one
# test, blender:skipped, says why and ctest counts it as skipped.
#
# -DPOVTRACE_BLENDER_RADIOSITY=ON: the same scenes exported with the exporter's radiosity on (its
# defaults), as tests blender-radiosity:<scene>, at the thresholds issue 16 sets for radiosity:
# PSNR >= 35 dB and <= 3% of pixels off by more than 0.02 (5.1/255). Off by default until povtrace
# renders radiosity.

find_program(POVTRACE_BLENDER_EXECUTABLE blender DOC "Blender, for the Blender tests (tests/blender)")
find_program(POVTRACE_POVRAY_EXECUTABLE povray DOC "POV-Ray 3.7, the reference of the Blender tests")
option(POVTRACE_BLENDER_RADIOSITY "Also run the Blender tests with the exporter's radiosity on" OFF)

set(_why "")
if(NOT POVTRACE_BLENDER_EXECUTABLE)
  set(_why "blender not found (Debian package blender; set POVTRACE_BLENDER_EXECUTABLE)")
elseif(NOT EXISTS /usr/share/blender/scripts/addons/render_povray/__init__.py)
  # other installations keep the add-on elsewhere: the export test finds out when it runs
  message(STATUS "Blender tests: Blender's POV-Ray add-on (render_povray) not in the Debian place; "
                 "the export will tell whether Blender has it")
endif()
if(NOT _why AND NOT POVTRACE_POVRAY_EXECUTABLE)
  set(_why "povray not found (Debian package povray): no reference to compare with")
endif()
if(_why)
  message(STATUS "Blender tests SKIPPED: ${_why}")
  povtrace_skipped_test(blender:skipped "Blender tests: ${_why}")
  set_tests_properties(blender:skipped PROPERTIES LABELS blender)
  return()
endif()
message(STATUS "Blender tests: ${POVTRACE_BLENDER_EXECUTABLE} with POV-Ray ${POVTRACE_POVRAY_EXECUTABLE}")

file(GLOB _scene_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.py)
set(_scenes "")
foreach(f IN LISTS _scene_files)
  get_filename_component(n ${f} NAME_WE)
  list(APPEND _scenes ${n})
endforeach()
list(SORT _scenes)

# What both renderers get after the exporter's .ini: the project's standard anti-aliasing
# threshold without jitter (the .ini's own Sampling_Method, depth and gamma stay), no display.
set(BLENDER_TEST_OPTIONS +A0.3 -J -D)

# blender_test_group(<prefix> <folder> <export flags> <min PSNR> <max fraction> <tolerance /255>)
function(blender_test_group prefix dir flags min_psnr max_fraction tolerance)
  set(export_cmd ${POVTRACE_BLENDER_EXECUTABLE} -b --factory-startup -noaudio
      --python ${CMAKE_CURRENT_SOURCE_DIR}/export_scenes.py -- --out ${dir} ${flags})
  add_test(NAME ${prefix}:export COMMAND ${export_cmd})
  set_tests_properties(${prefix}:export PROPERTIES FIXTURES_SETUP ${prefix}_export
                       LABELS blender TIMEOUT 300)
  string(REPLACE ";" "|" options "${BLENDER_TEST_OPTIONS}")
  foreach(scene IN LISTS _scenes)
    add_test(NAME ${prefix}:${scene}
      COMMAND ${CMAKE_COMMAND}
        -DDIR=${dir} -DSCENE=${scene}
        -DPOVTRACE=$<TARGET_FILE:povtrace> -DPOVRAY=${POVTRACE_POVRAY_EXECUTABLE}
        -DCOMPARE=$<TARGET_FILE:compare_images> "-DOPTIONS=${options}"
        -DMIN_PSNR=${min_psnr} -DMAX_FRACTION=${max_fraction} -DTOLERANCE=${tolerance}
        -DFAIL_DIR=${CMAKE_BINARY_DIR}/blender-test-failures/${prefix}/${scene}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_blender_test.cmake)
    set_tests_properties(${prefix}:${scene} PROPERTIES FIXTURES_REQUIRED ${prefix}_export
                         LABELS blender TIMEOUT 120)
  endforeach()
endfunction()

blender_test_group(blender ${CMAKE_CURRENT_BINARY_DIR}/radiosity-off "" 40 0.005 2)
if(POVTRACE_BLENDER_RADIOSITY)
  blender_test_group(blender-radiosity ${CMAKE_CURRENT_BINARY_DIR}/radiosity-on --radiosity 35 0.03 5.1)
endif()
