# GUI tests of what the editor keeps of an evolution: the run directory it writes (checked
# with `gac replay` and `gac evolve --resume`), the animation kept in the document, the
# exported trajectory (checked with `gac simulate`) and the overlays at the shown pose.
if(TARGET gac-editor)
  file(GLOB GAC_EVOLUTION_RESULT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.sh)
  list(FILTER GAC_EVOLUTION_RESULT_TESTS EXCLUDE REGEX "/results_lib\\.sh$")
  foreach(test_script ${GAC_EVOLUTION_RESULT_TESTS})
    get_filename_component(test_name ${test_script} NAME_WE)
    add_test(NAME editor_gui_${test_name}
             COMMAND bash ${test_script} $<TARGET_FILE:gac-editor> $<TARGET_FILE:png_probe>
                     ${CMAKE_BINARY_DIR}/gui-tests/${test_name} ${PROJECT_SOURCE_DIR}
                     $<TARGET_FILE:png_diff> $<TARGET_FILE:gac>)
    # One Xvfb at a time: xvfb-run -a can race for a display number.
    set_tests_properties(editor_gui_${test_name} PROPERTIES LABELS "gui" RESOURCE_LOCK xvfb TIMEOUT 120)
  endforeach()
endif()
