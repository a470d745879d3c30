# libFuzzer targets, one per reader (docs/testing.md, "Fuzzing"). Built by the `fuzz` preset
# (clang, ASan + UBSan); `make fuzz` runs each on its corpus in fuzz/corpus/NAME.
set(GAC_FUZZ_TARGETS project_json thesis_xml generation_file environment_state trajectory run_files editor_script)
add_custom_target(gac_fuzzers)
foreach(name ${GAC_FUZZ_TARGETS})
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE gac_core)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  gac_set_warnings(fuzz_${name})
  add_dependencies(gac_fuzzers fuzz_${name})
endforeach()
# The script parser is the editor's; it needs only GLFW's key codes (a header in /usr/include).
target_sources(fuzz_editor_script PRIVATE ${PROJECT_SOURCE_DIR}/editor/script/script.cpp)
