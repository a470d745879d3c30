# gac_core: the GUI-free library (model, io, sim, ga, fitness, export).
file(GLOB_RECURSE GAC_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gac_core STATIC ${GAC_CORE_SOURCES})
target_include_directories(gac_core PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(gac_core SYSTEM PUBLIC ${TINYGLTF_INCLUDE_DIR})
target_link_libraries(gac_core
  PUBLIC gac_bullet Threads::Threads
  PRIVATE tinyxml2::tinyxml2 nlohmann_json::nlohmann_json Eigen3::Eigen)
gac_set_warnings(gac_core)
