# End-to-end runs of `gac validate`, `gac convert` and `gac info` (tests/cli/io/check_io_cli.sh).
foreach(case help validate-valid validate-invalid validate-many validate-usage validate-samples
             validate-start-overlap validate-run-rules validate-run-rules-xml
             convert-round-trip convert-invalid info-text info-json info-invalid)
  add_test(NAME cli.io.${case}
    COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/check_io_cli.sh $<TARGET_FILE:gac> ${case}
            ${CMAKE_CURRENT_BINARY_DIR}/io_cli_${case} ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.io.${case} PROPERTIES LABELS "cli")
endforeach()
