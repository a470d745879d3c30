# GUI tests of gac-editor: scripts run under xvfb-run, checked by --dump-state and by pixels
# (png_probe reads regions of one screenshot, png_diff compares two).
if(TARGET gac-editor)
  foreach(tool png_probe png_diff)
    add_executable(${tool} ${CMAKE_CURRENT_LIST_DIR}/../tools/${tool}.cpp)
    target_link_libraries(${tool} PRIVATE PkgConfig::IMGUI)  # brings -lstb and its include path
    gac_set_warnings(${tool})
  endforeach()
  gac_add_editor_gui_tests(${CMAKE_CURRENT_LIST_DIR}/gui lib.sh)
endif()
