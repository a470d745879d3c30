# Google Benchmark programs, one per bench/*_bench.cpp file.
file(GLOB GAC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${GAC_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE gac_core benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE GAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gac_set_warnings(${name})
endforeach()
