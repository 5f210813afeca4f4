# MPI tests (docs/mpi.md): only with -DPOVTRACE_MPI=ON; mpirun from Debian's openmpi-bin.
find_program(POVTRACE_MPIRUN mpirun)
if(NOT POVTRACE_MPIRUN)
  povtrace_skipped_test("mpi: (all)" "mpirun not found (Debian package openmpi-bin)")
  return()
endif()
foreach(mode identical rank_dies)
  add_test(NAME "mpi: ${mode}"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_mpi_test.sh ${mode} $<TARGET_FILE:povtrace>
                   ${CMAKE_CURRENT_SOURCE_DIR}/tiles.pov ${CMAKE_CURRENT_BINARY_DIR}/${mode})
  set_tests_properties("mpi: ${mode}" PROPERTIES LABELS "mpi" FAIL_REGULAR_EXPRESSION "FAIL:" RUN_SERIAL TRUE)
endforeach()
