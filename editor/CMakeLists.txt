# gac_editor: Dear ImGui editor (panels, viewport, renderer, scripting).
file(GLOB_RECURSE GAC_EDITOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(GAC_EDITOR_SOURCES)
  add_library(gac_editor STATIC ${GAC_EDITOR_SOURCES})
  target_include_directories(gac_editor PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_definitions(gac_editor PUBLIC GLFW_INCLUDE_NONE)
  target_link_libraries(gac_editor PUBLIC gac_core glfw PkgConfig::IMGUI PkgConfig::EPOXY OpenGL::EGL)
  gac_set_warnings(gac_editor)
endif()
