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
# Radiosity on (the exporter's defaults), tests blender-radiosity:<scene>, for the scenes listed in
# BLENDER_RADIOSITY_SCENES below with the thresholds stated there (docs/blender.md). With
# -DPOVTRACE_BLENDER_RADIOSITY=ON, also all scenes at issue 16's thresholds for radiosity
# (PSNR >= 35 dB, <= 3% of pixels off by more than 0.02), as blender-radiosity-all:<scene>.

find_program(POVTRACE_BLENDER_EXECUTABLE blender DOC "Blender, for the Blender tests (tests/blender)")
find_program(POVTRACE_POVRAY_EXECUTABLE povray DOC "POV-Ray 3.7, the reference of the Blender tests")
option(POVTRACE_BLENDER_RADIOSITY "Also run every Blender test scene with the exporter's radiosity on at 35 dB / 3%" OFF)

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

# blender_test_group(<prefix> <folder> <export flags> <min PSNR> <max fraction> <tolerance /255>
#                    [scene|min PSNR|max fraction ...])
# Without the trailing list: every scene, with the given thresholds; with it: only those scenes
# (exported alone), each with its own thresholds.
function(blender_test_group prefix dir flags min_psnr max_fraction tolerance)
  set(entries "")
  set(names "")
  if(ARGN)
    foreach(e IN LISTS ARGN)
      string(REPLACE "|" ";" parts "${e}")
      list(GET parts 0 n)
      list(APPEND names ${n})
      list(APPEND entries "${e}")
    endforeach()
  else()
    foreach(n IN LISTS _scenes)
      list(APPEND entries "${n}|${min_psnr}|${max_fraction}")
    endforeach()
  endif()
  set(export_cmd ${POVTRACE_BLENDER_EXECUTABLE} -b --factory-startup -noaudio
      --python ${CMAKE_CURRENT_SOURCE_DIR}/export_scenes.py -- --out ${dir} ${flags} ${names})
  add_test(NAME ${prefix}:export COMMAND ${export_cmd})
  set_tests_properties(${prefix}:export PROPERTIES FIXTURES_SETUP ${prefix}_export
                       LABELS blender TIMEOUT 300)
  string(REPLACE ";" "|" options "${BLENDER_TEST_OPTIONS}")
  foreach(e IN LISTS entries)
    string(REPLACE "|" ";" parts "${e}")
    list(GET parts 0 scene)
    list(GET parts 1 min_psnr)
    list(GET parts 2 max_fraction)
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

# Radiosity on. POV-Ray is not reproducible against itself at the exporter's radiosity settings
# (error_bound 10, nearest_count 1, count 35): five POV-Ray runs of each scene (1 and 2 threads,
# render blocks of 8, 16, 32 and 64 pixels) differ pairwise by as much as the figures in the
# comments (worst PSNR / worst % of pixels off by > 0.02). Each scene's threshold is issue 16's
# 35 dB / 3%, loosened to POV-Ray's own worst pair where that is worse (PSNR rounded down, % up
# to the next whole percent): povtrace must be as close to POV-Ray as POV-Ray is to itself.
# Both renderers run with +WT1 here: POV-Ray with one thread is the one configuration in which
# it gives the same image every time (with several, a test's reference would change from run
# to run). Left out: dof_camera (39.1 dB, 12.9% against POV-Ray's own 45.5 dB, 1.1%) and
# uv_image (42.3 dB, 5.3% against 45.8 dB, 0%): real differences, not noise (docs/blender.md).
set(BLENDER_RADIOSITY_SCENES
  "default_cube|35|0.03"       # POV-Ray against itself: identical
  "light_area|30|0.35"         # 30.7 dB, 34.3%
  "light_point|34|0.29"        # 34.6 dB, 28.9%
  "light_spot|35|0.03"         # 53.3 dB, 0.01%
  "light_sun|35|0.04"          # 42.2 dB, 3.6%
  "many_objects|35|0.07"       # 41.4 dB, 6.9%
  "metaballs|35|0.05"          # 41.4 dB, 4.2%
  "mirror_glass|35|0.07"       # 40.2 dB, 6.7%
  "smooth_materials|35|0.08"   # 40.8 dB, 7.9%
  "text|35|0.04")              # 43.7 dB, 3.5%
set(BLENDER_TEST_OPTIONS +A0.3 -J -D +WT1)
blender_test_group(blender-radiosity ${CMAKE_CURRENT_BINARY_DIR}/radiosity-on --radiosity 35 0.03 5.1
                   ${BLENDER_RADIOSITY_SCENES})
if(POVTRACE_BLENDER_RADIOSITY)
  blender_test_group(blender-radiosity-all ${CMAKE_CURRENT_BINARY_DIR}/radiosity-on-all --radiosity 35 0.03 5.1)
endif()
