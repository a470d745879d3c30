# GUI tests of the editor's Evolution panel: scripts under xvfb-run (tests/editor/gui/lib.sh),
# checked by --dump-state (read with jq) and by pixels (png_probe, png_diff).
if(TARGET gac-editor)
  add_executable(png_diff ${CMAKE_CURRENT_LIST_DIR}/../../tools/png_diff.cpp)
  target_link_libraries(png_diff PRIVATE PkgConfig::IMGUI)  # brings -lstb and its include path
  gac_set_warnings(png_diff)
  file(GLOB GAC_EVOLUTION_GUI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.sh)
  list(FILTER GAC_EVOLUTION_GUI_TESTS EXCLUDE REGEX "/evolution_lib\\.sh$")
  foreach(test_script ${GAC_EVOLUTION_GUI_TESTS})
    get_filename_component(test_name ${test_script} NAME_WE)
    add_test(NAME editor_gui_${test_name}
             COMMAND bash ${test_script} $<TARGET_FILE:gac-editor> $<TARGET_FILE:png_probe>
                     ${CMAKE_BINARY_DIR}/gui-tests/${test_name} ${PROJECT_SOURCE_DIR}
                     $<TARGET_FILE:png_diff>)
    # One Xvfb at a time: xvfb-run -a can race for a display number.
    set_tests_properties(editor_gui_${test_name} PROPERTIES LABELS "gui" RESOURCE_LOCK xvfb TIMEOUT 120)
  endforeach()
endif()
