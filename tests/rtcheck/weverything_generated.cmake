# generated_weverything: every generated file compiles with
# `CLANGXX -Weverything -Werror` minus the warnings listed in docs/design.md
# (section Robots and generated code), each for a stated reason.
#   -DPART=other        the models and robots, file by file; headers are
#                       compiled as headers (#pragma once is then in place)
#   -DPART=controllers  all controller sources in one translation unit
#                       (UNIT), so that the robot code and kernels they
#                       share are checked once; and every controller header
#                       is the first include of a source, so the build of
#                       generated/controllers compiles each one alone: it
#                       includes everything it uses
include(${CMAKE_CURRENT_LIST_DIR}/generated_files.cmake)
set(disabled -Wno-c++98-compat -Wno-c++98-compat-pedantic -Wno-pre-c++17-compat -Wno-padded)
set(flags -std=c++20 -fsyntax-only -Weverything -Werror ${disabled} -isystem ${EIGEN_DIR} -I runtime/include
          -I generated)
if(PART STREQUAL "controllers")
  bondc_controller_unit(${UNIT})
  bondc_check_headers_come_first()
  set(files ${UNIT})
else()
  set(files ${OTHER_FILES})
endif()
set(failed 0)
foreach(file IN LISTS files)
  if(file MATCHES "\\.(h|hpp)$")
    set(language c++-header)
  else()
    set(language c++)
  endif()
  execute_process(COMMAND ${CLANGXX} ${flags} -x ${language} ${file} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message("${err}")
    set(failed 1)
  endif()
endforeach()
if(failed)
  message(FATAL_ERROR "generated code has -Weverything warnings; see above")
endif()
list(LENGTH files count)
message("-Weverything: ${count} files (${PART}), no warnings")
