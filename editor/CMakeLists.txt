# gac_render: the editor's OpenGL renderer without ImGui (render/, math/, the orbit camera):
# the viewport draws with it, and `gac export` uses it offscreen for video and filmstrips.
file(GLOB GAC_RENDER_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/math/*.cpp)
list(APPEND GAC_RENDER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/viewport/camera.cpp)
add_library(gac_render STATIC ${GAC_RENDER_SOURCES})
target_include_directories(gac_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gac_render PUBLIC gac_core PkgConfig::EPOXY OpenGL::EGL PRIVATE PkgConfig::STB)
gac_set_warnings(gac_render)

# gac_editor: Dear ImGui editor (panels, viewport, scripting) on top of gac_render.
file(GLOB_RECURSE GAC_EDITOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM GAC_EDITOR_SOURCES ${GAC_RENDER_SOURCES})
add_library(gac_editor STATIC ${GAC_EDITOR_SOURCES})
target_include_directories(gac_editor PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(gac_editor PUBLIC GLFW_INCLUDE_NONE)
target_link_libraries(gac_editor PUBLIC gac_render glfw PkgConfig::IMGUI PRIVATE CLI11::CLI11)
gac_set_warnings(gac_editor)
