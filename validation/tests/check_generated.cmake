# Regenerates one robot header into FRESH and compares it with CHECKED_IN.
get_filename_component(fresh_dir ${FRESH} DIRECTORY)
file(MAKE_DIRECTORY ${fresh_dir})
execute_process(COMMAND ${GENERATOR} ${URDF} ${ARGS} -o ${FRESH}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bondc-robotgen failed: ${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${FRESH} ${CHECKED_IN}
                RESULT_VARIABLE differ)
if(NOT differ EQUAL 0)
  message(FATAL_ERROR "${CHECKED_IN} is stale: regenerate it with "
                      "`cmake --build <build dir> --target bondc_regenerate_robots`")
endif()
