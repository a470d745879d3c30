cmake_minimum_required(VERSION 3.25)
project(gac VERSION 0.1.0 LANGUAGES C CXX)

# GAC: Genetic Animation Creator. Every dependency is a Debian package
# (scripts/install-deps); nothing third-party is vendored.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(GAC_BUILD_EDITOR "Build the Dear ImGui editor" ON)
option(GAC_BUILD_TESTS "Build the tests" ON)
option(GAC_BUILD_BENCH "Build the benchmarks" ON)
option(GAC_BUILD_FUZZ "Build the libFuzzer targets (clang only: the fuzz preset)" OFF)

include(cmake/GacWarnings.cmake)
include(thirdparty/dependencies.cmake)

add_subdirectory(core)
if(GAC_BUILD_EDITOR)
  add_subdirectory(editor)
endif()
add_subdirectory(app)
if(GAC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GAC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(GAC_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
