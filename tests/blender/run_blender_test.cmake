# One Blender test scene, run by ctest as `cmake -P run_blender_test.cmake` with -D variables:
#   DIR       the folder blender:export wrote <SCENE>.pov and <SCENE>.ini into
#   SCENE     the scene's name (tests/blender/scenes/<SCENE>.py)
#   POVTRACE  the renderer under test     POVRAY   POV-Ray 3.7 (the reference)
#   COMPARE   the compare_images program  OPTIONS  switches after the .ini ("|"-separated)
#   MIN_PSNR / MAX_FRACTION / TOLERANCE   thresholds (see tests/image/compare_images.cpp)
#   FAIL_DIR  where compare_images puts ours/reference/difference on failure
# Both programs render the exporter's own .ini with the same switches after it. The test fails
# if povtrace fails, if it warns about a line POV-Ray does not warn about, or if the images
# differ more than the thresholds.
foreach(v DIR SCENE POVTRACE POVRAY COMPARE OPTIONS MIN_PSNR MAX_FRACTION TOLERANCE FAIL_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_blender_test.cmake: -D${v}=... missing")
  endif()
endforeach()
string(REPLACE "|" ";" OPTIONS "${OPTIONS}")

set(ini "${DIR}/${SCENE}.ini")
if(NOT EXISTS "${DIR}/${SCENE}.pov" OR NOT EXISTS "${ini}")
  message(FATAL_ERROR "${DIR}/${SCENE}.pov or .ini missing: the export (test blender:export) failed")
endif()
set(ours "${DIR}/${SCENE}.povtrace.png")
set(theirs "${DIR}/${SCENE}.povray.png")
file(REMOVE "${ours}" "${theirs}")
file(REMOVE_RECURSE "${FAIL_DIR}")

execute_process(COMMAND "${POVRAY}" "${ini}" ${OPTIONS} "+O${theirs}"
  WORKING_DIRECTORY "${DIR}" RESULT_VARIABLE rc OUTPUT_VARIABLE povray_out ERROR_VARIABLE povray_out)
if(NOT rc EQUAL 0 OR NOT EXISTS "${theirs}")
  message("${povray_out}")
  message(FATAL_ERROR "POV-Ray failed (exit ${rc}) on ${ini}: no reference to compare with")
endif()

string(REPLACE ";" " " shown "${POVTRACE};${ini};${OPTIONS};+O${ours}")
message(STATUS "render: ${shown}")
execute_process(COMMAND "${POVTRACE}" "${ini}" ${OPTIONS} "+O${ours}"
  WORKING_DIRECTORY "${DIR}" RESULT_VARIABLE rc OUTPUT_VARIABLE our_out ERROR_VARIABLE our_out)
if(NOT rc EQUAL 0 OR NOT EXISTS "${ours}")
  message("${our_out}")
  message(FATAL_ERROR "povtrace failed (exit ${rc}) on ${ini}")
endif()

# Warnings: POV-Ray writes "File '...' line N: Parse Warning: ...", povtrace "file:N:C: warning: ...".
string(REGEX MATCHALL "line [0-9]+: [A-Za-z ]*Warning" povray_located "${povray_out}")
set(povray_lines "")
foreach(w IN LISTS povray_located)
  string(REGEX REPLACE "line ([0-9]+):.*" "\\1" n "${w}")
  list(APPEND povray_lines ${n})
endforeach()
string(REGEX MATCHALL "[^\n]*[Ww]arning:[^\n]*" our_warnings "${our_out}")
set(unexpected "")
foreach(w IN LISTS our_warnings)
  if(w MATCHES ":([0-9]+):[0-9]+: warning:")
    list(FIND povray_lines "${CMAKE_MATCH_1}" found)
    if(found EQUAL -1)
      list(APPEND unexpected "${w}")
    endif()
  else()
    list(APPEND unexpected "${w}")   # a warning without a place: POV-Ray has none here
  endif()
endforeach()
if(unexpected)
  string(REPLACE ";" "\n  " unexpected "${unexpected}")
  message(FATAL_ERROR "povtrace warns where POV-Ray does not:\n  ${unexpected}\n"
                      "(POV-Ray's warnings are at lines: ${povray_lines})")
endif()

execute_process(COMMAND "${COMPARE}" "${ours}" "${theirs}" --min-psnr ${MIN_PSNR}
  --max-fraction ${MAX_FRACTION} --tolerance ${TOLERANCE} --out-dir "${FAIL_DIR}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE compare_out ERROR_VARIABLE compare_out)
message("${compare_out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${SCENE}: povtrace's image differs from POV-Ray's (compare_images exit ${rc}); see ${FAIL_DIR}")
endif()
