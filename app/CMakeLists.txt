# Executables: `gac` (CLI, core only) and `gac-editor`.
file(GLOB_RECURSE GAC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(gac ${GAC_CLI_SOURCES})
target_link_libraries(gac PRIVATE gac_core CLI11::CLI11)
gac_set_warnings(gac)

if(GAC_BUILD_EDITOR AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/editor_main.cpp)
  add_executable(gac-editor ${CMAKE_CURRENT_SOURCE_DIR}/editor_main.cpp)
  target_link_libraries(gac-editor PRIVATE gac_editor)
  gac_set_warnings(gac-editor)
endif()
