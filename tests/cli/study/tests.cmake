# End-to-end runs of `gac study` (tests/cli/study/check_study.sh), on tiny evaluation budgets.
foreach(case results bad-input existing operators optimisers)
  add_test(NAME cli.study.${case}
    COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/check_study.sh $<TARGET_FILE:gac> ${case}
            ${CMAKE_CURRENT_BINARY_DIR}/study_${case} ${PROJECT_SOURCE_DIR}/samples)
  set_tests_properties(cli.study.${case} PROPERTIES LABELS "cli" TIMEOUT 60)
endforeach()
