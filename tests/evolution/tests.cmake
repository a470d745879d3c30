# End-to-end tests of `gac evolve` / `gac replay` on the 1dof sample (real physics).
set(GAC_EVOLVE_TEST ${CMAKE_CURRENT_LIST_DIR}/evolve_cli_test.sh)
set(GAC_EVOLVE_SAMPLE ${PROJECT_SOURCE_DIR}/samples/1dof)
foreach(case reaches-goal threads-agree kill-resume interrupt interrupt-twice time-budget)
  add_test(NAME evolve_cli_${case} COMMAND bash ${GAC_EVOLVE_TEST} ${case} $<TARGET_FILE:gac> ${GAC_EVOLVE_SAMPLE})
  set_tests_properties(evolve_cli_${case} PROPERTIES LABELS "slow;cli" TIMEOUT 60)
endforeach()
foreach(case replay bad-input progress-lines chain end-reason cmaes-threads-agree cmaes-resume cmaes-bad-setting)
  add_test(NAME evolve_cli_${case} COMMAND bash ${GAC_EVOLVE_TEST} ${case} $<TARGET_FILE:gac> ${GAC_EVOLVE_SAMPLE})
  set_tests_properties(evolve_cli_${case} PROPERTIES LABELS "cli" TIMEOUT 60)
endforeach()
# `mpirun -np 2/3 gac evolve --mpi` on localhost (tests/evolution/mpi_cli_test.sh; skipped
# without mpirun). Open MPI's own allocations at exit are no leaks of ours: LeakSanitizer off.
if(GAC_HAVE_MPI)
  set(GAC_MPI_TEST ${CMAKE_CURRENT_LIST_DIR}/mpi_cli_test.sh)
  foreach(case ga-agrees cmaes-agrees kill-resume bad-input)
    add_test(NAME evolve_mpi_${case} COMMAND bash ${GAC_MPI_TEST} ${case} $<TARGET_FILE:gac> ${GAC_EVOLVE_SAMPLE})
    set_tests_properties(evolve_mpi_${case} PROPERTIES LABELS "cli;mpi" TIMEOUT 120 SKIP_RETURN_CODE 77
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endforeach()
else()
  message(STATUS "No MPI: the gac evolve --mpi tests are not registered")
endif()
