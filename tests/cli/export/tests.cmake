# End-to-end runs of `gac export` (tests/cli/export/check_export.sh); cases that need an
# outside client (node's gltf-validator, Blender, ffprobe) are skipped (exit 77) where it is missing.
foreach(case formats gltf-validator blender run-directory bad-input plot filmstrip video)
  add_test(NAME cli.export.${case}
    COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/check_export.sh $<TARGET_FILE:gac> ${case}
            ${CMAKE_CURRENT_BINARY_DIR}/export_${case} ${PROJECT_SOURCE_DIR}/samples
            "$<$<TARGET_EXISTS:png_probe>:$<TARGET_FILE:png_probe>>" ${PROJECT_SOURCE_DIR}/tests/tools)
  set_tests_properties(cli.export.${case} PROPERTIES LABELS "cli" SKIP_RETURN_CODE 77 TIMEOUT 60)
endforeach()
