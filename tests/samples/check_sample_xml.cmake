# Converts SAMPLE_DIR/<name>.gac.json to a thesis folder in WORK_DIR with GAC and fails unless
# each of the three XML files equals the one committed in SAMPLE_DIR byte for byte.
get_filename_component(name ${SAMPLE_DIR} NAME)
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${GAC} convert ${SAMPLE_DIR}/${name}.gac.json ${WORK_DIR}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "gac convert ${name}.gac.json failed (${code}):\n${out}${err}")
endif()
foreach(file Structure.xml Phenotype.xml Application_inputs.xml)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${SAMPLE_DIR}/${file} ${WORK_DIR}/${file} RESULT_VARIABLE differs)
  if(NOT differs EQUAL 0)
    message(FATAL_ERROR "samples/${name}/${file} differs from what `gac convert ${name}.gac.json` writes "
                        "(${WORK_DIR}/${file}); the JSON is the source: regenerate the XML with gac convert")
  endif()
endforeach()
