# Tests compare_images itself: runs it with ARGS (a list) and requires exit code EXPECT;
# with EXPECT_FILES (a list of paths) those files must exist afterwards.
#   cmake -DCOMPARE=... -DARGS="a|b|..." -DEXPECT=1 [-DCLEAN_DIR=...] [-DEXPECT_FILES=...] -P ...
string(REPLACE "|" ";" ARGS "${ARGS}")
string(REPLACE "|" ";" EXPECT_FILES "${EXPECT_FILES}")
if(CLEAN_DIR)
  file(REMOVE_RECURSE "${CLEAN_DIR}")
endif()
execute_process(COMMAND "${COMPARE}" ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
message("${out}")
if(NOT rc STREQUAL "${EXPECT}")
  message(FATAL_ERROR "compare_images exited with ${rc}, expected ${EXPECT}")
endif()
foreach(f IN LISTS EXPECT_FILES)
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "compare_images did not write ${f}")
  endif()
endforeach()
