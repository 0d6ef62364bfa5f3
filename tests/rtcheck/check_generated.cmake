# rtcheck_generated: bondc-rtcheck (RTCHECK) on all generated code must
# report nothing. Entry points: the default ones and every function in
# namespace bondc (generated models, robots, controllers and the runtime
# they call). -DPART=other checks the models and robots file by file;
# -DPART=controllers all controller sources in one translation unit written
# to UNIT.
include(${CMAKE_CURRENT_LIST_DIR}/generated_files.cmake)
if(PART STREQUAL "controllers")
  bondc_controller_unit(${UNIT})
  set(files ${UNIT})
  list(LENGTH CONTROLLER_SOURCES count)
else()
  set(files ${OTHER_FILES})
  list(LENGTH files count)
endif()
execute_process(COMMAND ${RTCHECK} ${files} --entry step derivatives outputs "bondc::*" -- -I generated
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bondc-rtcheck reported findings in generated code (exit ${rc}); see above")
endif()
message("rtcheck: ${count} generated files (${PART}), no findings")
