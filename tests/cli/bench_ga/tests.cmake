# End-to-end runs of `gac bench-ga` (tests/cli/bench_ga/check_bench_ga.sh).
foreach(case json threads resume bad-input study cmaes)
  add_test(NAME cli.bench_ga.${case}
    COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/check_bench_ga.sh $<TARGET_FILE:gac> ${case}
            ${CMAKE_CURRENT_BINARY_DIR}/bench_ga_${case})
  set_tests_properties(cli.bench_ga.${case} PROPERTIES LABELS "cli")
endforeach()
