# Warnings are errors in our own code; third-party headers are included as SYSTEM.
# -Wrestrict (GCC only) is off: GCC 12 reports false positives inside libstdc++'s std::string at -O3
# (GCC bug 105329).
function(gac_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
endfunction()
