# generated_weverything: every generated file compiles with
# `CLANGXX -Weverything -Werror` minus the warnings listed in docs/design.md
# (section Robots and generated code), each for a stated reason. Headers are
# compiled as headers (#pragma once is then in place).
include(${CMAKE_CURRENT_LIST_DIR}/generated_files.cmake)
set(disabled -Wno-c++98-compat -Wno-c++98-compat-pedantic -Wno-pre-c++17-compat -Wno-padded)
set(failed 0)
foreach(file IN LISTS GENERATED_FILES)
  if(file MATCHES "\\.(h|hpp)$")
    set(language c++-header)
  else()
    set(language c++)
  endif()
  execute_process(
    COMMAND ${CLANGXX} -std=c++20 -fsyntax-only -Weverything -Werror ${disabled}
            -isystem ${EIGEN_DIR} -I runtime/include -I generated -x ${language} ${file}
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message("${err}")
    set(failed 1)
  endif()
endforeach()
if(failed)
  message(FATAL_ERROR "generated code has -Weverything warnings; see above")
endif()
