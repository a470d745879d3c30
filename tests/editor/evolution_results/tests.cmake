# GUI tests of what the editor keeps of an evolution: the run directory it writes (checked
# with `gac replay` and `gac evolve --resume`), the animation kept in the document, the
# exported trajectory (checked with `gac simulate`) and the overlays at the shown pose.
if(TARGET gac-editor)
  gac_add_editor_gui_tests(${CMAKE_CURRENT_LIST_DIR} results_lib.sh)
endif()
