# End-to-end runs of `gac simulate` and `gac bench-sim` (tests/cli/simulate/check_simulate.sh).
foreach(sample 1dof 3dof 5dof 7dof 7dof-ball-kick 11dof 15dof-humanoid quadruped-8dof)
  add_test(NAME cli.simulate.sample.${sample}
    COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/check_simulate.sh $<TARGET_FILE:gac> sample
            ${CMAKE_CURRENT_BINARY_DIR}/simulate_${sample} ${PROJECT_SOURCE_DIR}/samples/${sample})
  set_tests_properties(cli.simulate.sample.${sample} PROPERTIES LABELS "cli")
endforeach()
foreach(case processes state trajectory bad-input bench)
  add_test(NAME cli.simulate.${case}
    COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/check_simulate.sh $<TARGET_FILE:gac> ${case}
            ${CMAKE_CURRENT_BINARY_DIR}/simulate_${case} ${PROJECT_SOURCE_DIR}/samples)
  set_tests_properties(cli.simulate.${case} PROPERTIES LABELS "cli")
endforeach()
