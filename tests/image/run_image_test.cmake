# One image test, run by ctest as `cmake -P run_image_test.cmake` with -D variables:
#   POVTRACE   the povtrace executable        SCENE      examples/<scene>.pov (absolute)
#   OUTPUT     where to write our render      REFERENCE  reference/<name>.png (absolute)
#   SIZE       e.g. "+W320|+H240"             AA         anti-aliasing options ("|"-separated)
#   INCLUDE    POV-Ray include folder (+L)    COMPARE    the compare_images executable
#   MIN_PSNR / MAX_FRACTION  thresholds       FAIL_DIR   where to put images on failure
# Step 1 renders the scene with povtrace (a failed or missing render fails the test);
# step 2 compares with the POV-Ray reference (compare_images writes the three images
# ours/reference/difference into FAIL_DIR when they differ too much).
foreach(v POVTRACE SCENE OUTPUT REFERENCE SIZE AA INCLUDE COMPARE MIN_PSNR MAX_FRACTION FAIL_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_image_test.cmake: -D${v}=... missing")
  endif()
endforeach()

# list arguments arrive with "|" separators
string(REPLACE "|" ";" SIZE "${SIZE}")
string(REPLACE "|" ";" AA "${AA}")

file(REMOVE_RECURSE "${FAIL_DIR}")
file(REMOVE "${OUTPUT}")
get_filename_component(out_dir "${OUTPUT}" DIRECTORY)
file(MAKE_DIRECTORY "${out_dir}")
get_filename_component(scene_dir "${SCENE}" DIRECTORY)

set(render_cmd "${POVTRACE}" "+I${SCENE}" "+O${OUTPUT}" ${SIZE} ${AA} "+L${INCLUDE}")
string(REPLACE ";" " " shown "${render_cmd}")
message(STATUS "render: ${shown}")
execute_process(COMMAND ${render_cmd}
  WORKING_DIRECTORY "${scene_dir}"
  RESULT_VARIABLE render_rc
  OUTPUT_VARIABLE render_out ERROR_VARIABLE render_out)
if(NOT render_rc EQUAL 0 OR NOT EXISTS "${OUTPUT}")
  message("${render_out}")
  message(FATAL_ERROR "povtrace failed (exit ${render_rc}) rendering ${SCENE}")
endif()

set(compare_cmd "${COMPARE}" "${OUTPUT}" "${REFERENCE}"
  --min-psnr ${MIN_PSNR} --max-fraction ${MAX_FRACTION} --out-dir "${FAIL_DIR}")
execute_process(COMMAND ${compare_cmd} RESULT_VARIABLE compare_rc
  OUTPUT_VARIABLE compare_out ERROR_VARIABLE compare_out)
message("${compare_out}")
if(NOT compare_rc EQUAL 0)
  message(FATAL_ERROR "image differs from the POV-Ray reference (compare_images exit ${compare_rc}); "
                      "see ${FAIL_DIR}")
endif()
