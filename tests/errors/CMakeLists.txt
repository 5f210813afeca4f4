# Bad input: every case in cases/ must fail with its expected file:line:column message
# (expected.txt), a caret, exit code 1, and leave an existing output image untouched.
# The file is split into lines by hand: a CMake list would join the lines after an unbalanced
# '[' or ']' (as in the regex "expected '\]'") or split a line at a ';'. Brackets and semicolons
# are swapped for placeholders while splitting and put back per line.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/expected.txt _text)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/expected.txt)
string(REPLACE "[" "<lb>" _text "${_text}")
string(REPLACE "]" "<rb>" _text "${_text}")
string(REPLACE ";" "<sc>" _text "${_text}")
string(REPLACE "\r" "" _text "${_text}")
string(REPLACE "\n" ";" _lines "${_text}")
foreach(line IN LISTS _lines)
  string(REPLACE "<lb>" "[" line "${line}")
  string(REPLACE "<rb>" "]" line "${line}")
  string(REPLACE "<sc>" ";" line "${line}")
  if(line STREQUAL "" OR line MATCHES "^#")
    continue()
  endif()
  string(REGEX MATCH "^([^ ]+) ([^ ]+) (.*)$" _m "${line}")
  set(case ${CMAKE_MATCH_1})
  set(loc ${CMAKE_MATCH_2})
  set(msg ${CMAKE_MATCH_3})
  get_filename_component(stem ${case} NAME_WE)
  add_test(NAME "errors:${stem}"
           COMMAND ${CMAKE_COMMAND} -DPOVTRACE=$<TARGET_FILE:povtrace>
                   -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/${case} -DLOC=${loc} "-DMESSAGE=${msg}"
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -P ${CMAKE_CURRENT_SOURCE_DIR}/run_error_case.cmake)
  set_tests_properties("errors:${stem}" PROPERTIES LABELS errors TIMEOUT 30)
endforeach()

# Division by zero: POV-Ray warns and goes on; so does povtrace, with the location.
add_test(NAME "errors:division_by_zero_warns"
         COMMAND $<TARGET_FILE:povtrace> +I${CMAKE_CURRENT_SOURCE_DIR}/cases/division_by_zero.pov -F +W4 +H4)
set_tests_properties("errors:division_by_zero_warns" PROPERTIES LABELS errors
  PASS_REGULAR_EXPRESSION "division_by_zero.pov:2:15: warning: division by zero")
# Absurd image sizes and a missing output folder are command-line errors.
add_test(NAME "errors:negative_width"
         COMMAND $<TARGET_FILE:povtrace> +I${CMAKE_CURRENT_SOURCE_DIR}/cases/division_by_zero.pov +W-5 +H4)
set_tests_properties("errors:negative_width" PROPERTIES LABELS errors WILL_FAIL ON)
add_test(NAME "errors:absurd_height"
         COMMAND $<TARGET_FILE:povtrace> +I${CMAKE_CURRENT_SOURCE_DIR}/cases/division_by_zero.pov +W4 +H999999999)
set_tests_properties("errors:absurd_height" PROPERTIES LABELS errors WILL_FAIL ON)
add_test(NAME "errors:missing_output_folder"
         COMMAND $<TARGET_FILE:povtrace> +I${CMAKE_CURRENT_SOURCE_DIR}/cases/division_by_zero.pov +W4 +H4
                 +O/nonexistent-povtrace-folder/out.png)
set_tests_properties("errors:missing_output_folder" PROPERTIES LABELS errors WILL_FAIL ON)
