# gac_core: the GUI-free library (model, io, sim, fitness, ga, evolution, export, util).
file(GLOB_RECURSE GAC_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER GAC_CORE_SOURCES EXCLUDE REGEX "/evolution/mpi/")
add_library(gac_core STATIC ${GAC_CORE_SOURCES})
target_include_directories(gac_core PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(gac_core SYSTEM PUBLIC ${TINYGLTF_INCLUDE_DIR})
target_link_libraries(gac_core
  PUBLIC gac_bullet Threads::Threads
  PRIVATE tinyxml2::tinyxml2 nlohmann_json::nlohmann_json Eigen3::Eigen)
gac_set_warnings(gac_core)

# gac_mpi: `gac evolve --mpi` (core/evolution/mpi/mpi_job.hpp), on Open MPI when CMake found
# it, else a joinJob() that says the build has no MPI. Only `gac` links it.
if(GAC_HAVE_MPI)
  file(GLOB GAC_MPI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/evolution/mpi/*.cpp)
  list(FILTER GAC_MPI_SOURCES EXCLUDE REGEX "/mpi_unavailable\\.cpp$")
  add_library(gac_mpi STATIC ${GAC_MPI_SOURCES})
  target_link_libraries(gac_mpi PUBLIC gac_core PRIVATE MPI::MPI_C)
  # The C API only: <mpi.h> would otherwise pull in the deprecated C++ bindings from C++.
  target_compile_definitions(gac_mpi PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
else()
  add_library(gac_mpi STATIC ${CMAKE_CURRENT_SOURCE_DIR}/evolution/mpi/mpi_unavailable.cpp)
  target_link_libraries(gac_mpi PUBLIC gac_core)
endif()
gac_set_warnings(gac_mpi)
