# GUI tests of gac-editor: scripts run under xvfb-run, checked by --dump-state and pixels.
if(TARGET gac-editor)
  add_executable(png_probe ${CMAKE_CURRENT_LIST_DIR}/../tools/png_probe.cpp)
  target_link_libraries(png_probe PRIVATE PkgConfig::IMGUI)  # brings -lstb and its include path
  gac_set_warnings(png_probe)
  file(GLOB GAC_EDITOR_GUI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/gui/*.sh)
  list(FILTER GAC_EDITOR_GUI_TESTS EXCLUDE REGEX "/lib\\.sh$")
  foreach(test_script ${GAC_EDITOR_GUI_TESTS})
    get_filename_component(test_name ${test_script} NAME_WE)
    add_test(NAME editor_gui_${test_name}
             COMMAND bash ${test_script} $<TARGET_FILE:gac-editor> $<TARGET_FILE:png_probe>
                     ${CMAKE_BINARY_DIR}/gui-tests/${test_name})
    # One Xvfb at a time: xvfb-run -a can race for a display number.
    set_tests_properties(editor_gui_${test_name} PROPERTIES LABELS "gui" RESOURCE_LOCK xvfb TIMEOUT 120)
  endforeach()
endif()
