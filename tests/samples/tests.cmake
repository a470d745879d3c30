# The sample characters (samples/<name>/): every one validates, its committed thesis XML is
# exactly what `gac convert` writes from its .gac.json, and `gac info` reports the counts
# docs/samples.md lists. Included by tests/CMakeLists.txt.
set(GAC_SAMPLE_NAMES 1dof 3dof 5dof 7dof 7dof-ball-kick 11dof 15dof-humanoid quadruped-8dof)

set(gac_sample_folders "")
foreach(sample ${GAC_SAMPLE_NAMES})
  list(APPEND gac_sample_folders ${PROJECT_SOURCE_DIR}/samples/${sample})
endforeach()
add_test(NAME samples.validate_all COMMAND $<TARGET_FILE:gac> validate ${gac_sample_folders})
set_tests_properties(samples.validate_all PROPERTIES LABELS "cli;samples" FAIL_REGULAR_EXPRESSION "invalid;warning:;[1-9][0-9]* warning")

# name | bodies | revolute joints | fixed joints | genome length | moving mass (kg) between | and
set(GAC_SAMPLE_FACTS
  "1dof|2|1|0|3|1.49|1.51"
  "3dof|8|3|4|15|35.99|36.01"
  "5dof|8|5|2|19|35.99|36.01"
  "7dof|8|7|0|25|35.99|36.01"
  "7dof-ball-kick|11|7|0|21|36.49|36.51"
  "11dof|13|11|1|37|44.39|44.41"
  "15dof-humanoid|17|15|1|65|45.99|46.01"
  "quadruped-8dof|13|8|4|25|35.99|36.01")
foreach(facts ${GAC_SAMPLE_FACTS})
  string(REPLACE "|" ";" facts "${facts}")
  list(GET facts 0 sample)
  add_test(NAME samples.${sample}.xml_matches_json
           COMMAND ${CMAKE_COMMAND} -DGAC=$<TARGET_FILE:gac> -DSAMPLE_DIR=${PROJECT_SOURCE_DIR}/samples/${sample}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/samples/${sample} -P ${CMAKE_CURRENT_LIST_DIR}/check_sample_xml.cmake)
  list(SUBLIST facts 1 6 expected)
  add_test(NAME samples.${sample}.info
           COMMAND ${CMAKE_COMMAND} -DGAC=$<TARGET_FILE:gac> -DSAMPLE_DIR=${PROJECT_SOURCE_DIR}/samples/${sample}
                   "-DEXPECTED=${expected}" -P ${CMAKE_CURRENT_LIST_DIR}/check_sample_info.cmake)
  set_tests_properties(samples.${sample}.xml_matches_json samples.${sample}.info PROPERTIES LABELS "cli;samples")
endforeach()
