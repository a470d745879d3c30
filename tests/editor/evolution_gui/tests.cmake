# GUI tests of the editor's Evolution panel: scripts under xvfb-run (tests/editor/gui/lib.sh),
# checked by --dump-state (read with jq) and by pixels (png_probe, png_diff).
if(TARGET gac-editor)
  gac_add_editor_gui_tests(${CMAKE_CURRENT_LIST_DIR} evolution_lib.sh)
endif()
