# Unit tests mirror the source tree: tests/core/** test gac_core, tests/editor/** gac_editor.
# Any tests/**/tests.cmake is included, so each area registers its own extra tests
# (CLI runs, GUI scripts under xvfb-run) without editing this file.
file(GLOB_RECURSE GAC_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(gac_core_tests ${GAC_CORE_TEST_SOURCES})
target_link_libraries(gac_core_tests PRIVATE gac_core GTest::gtest_main GTest::gmock)
target_compile_definitions(gac_core_tests PRIVATE
  GAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GAC_THESIS_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gac_set_warnings(gac_core_tests)
gtest_discover_tests(gac_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit")

if(TARGET gac_editor)
  file(GLOB_RECURSE GAC_EDITOR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/editor/*.cpp)
  if(GAC_EDITOR_TEST_SOURCES)
    add_executable(gac_editor_tests ${GAC_EDITOR_TEST_SOURCES})
    target_link_libraries(gac_editor_tests PRIVATE gac_editor GTest::gtest_main)
    target_compile_definitions(gac_editor_tests PRIVATE GAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gac_set_warnings(gac_editor_tests)
    # The offscreen pictures render through Mesa's EGL driver, whose allocations
    # LeakSanitizer reports from an unloaded module: leak checks off for those tests only.
    gtest_discover_tests(gac_editor_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-AnimationPictures.*"
                         PROPERTIES LABELS "unit")
    gtest_discover_tests(gac_editor_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "AnimationPictures.*"
                         PROPERTIES LABELS "unit"
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
endif()

# gac_add_editor_gui_tests(DIRECTORY HELPER_SCRIPT): every .sh in DIRECTORY but its helper
# library is a GUI test, run as `bash TEST.sh EDITOR PNG_PROBE WORKDIR SOURCE_DIR PNG_DIFF GAC`.
function(gac_add_editor_gui_tests directory helper_script)
  file(GLOB test_scripts CONFIGURE_DEPENDS ${directory}/*.sh)
  list(FILTER test_scripts EXCLUDE REGEX "/${helper_script}$")
  foreach(test_script ${test_scripts})
    get_filename_component(test_name ${test_script} NAME_WE)
    add_test(NAME editor_gui_${test_name}
             COMMAND bash ${test_script} $<TARGET_FILE:gac-editor> $<TARGET_FILE:png_probe>
                     ${CMAKE_BINARY_DIR}/gui-tests/${test_name} ${PROJECT_SOURCE_DIR}
                     $<TARGET_FILE:png_diff> $<TARGET_FILE:gac>)
    # One Xvfb at a time: xvfb-run -a can race for a display number.
    set_tests_properties(editor_gui_${test_name} PROPERTIES LABELS "gui" RESOURCE_LOCK xvfb TIMEOUT 120)
  endforeach()
endfunction()

file(GLOB_RECURSE GAC_TEST_REGISTRATIONS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests.cmake)
foreach(registration ${GAC_TEST_REGISTRATIONS})
  include(${registration})
endforeach()
