# rtcheck_generated: bondc-rtcheck (RTCHECK) on all generated code must
# report nothing. Entry points: the default ones and every function in
# namespace bondc (generated models, robots, controllers and the runtime
# they call).
include(${CMAKE_CURRENT_LIST_DIR}/generated_files.cmake)
list(LENGTH GENERATED_FILES count)
execute_process(COMMAND ${RTCHECK} ${GENERATED_FILES} --entry step derivatives outputs "bondc::*"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bondc-rtcheck reported findings in generated code (exit ${rc}); see above")
endif()
message("rtcheck: ${count} generated files, no findings")
