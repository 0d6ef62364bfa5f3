# Sets GENERATED_FILES to the generated code under generated/ (relative to
# the working directory, the source root), found when the test runs so that
# newly generated files are included: every .cpp, and every header without
# a .cpp of the same name (a header with one is checked through it).
file(GLOB_RECURSE sources LIST_DIRECTORIES false RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     generated/*.cpp generated/*.cc)
file(GLOB_RECURSE headers LIST_DIRECTORIES false RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     generated/*.h generated/*.hpp)
set(GENERATED_FILES ${sources})
foreach(header IN LISTS headers)
  string(REGEX REPLACE "\\.[^.]*$" "" stem "${header}")
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stem}.cpp AND NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stem}.cc)
    list(APPEND GENERATED_FILES ${header})
  endif()
endforeach()
list(SORT GENERATED_FILES)
if(NOT GENERATED_FILES)
  message(FATAL_ERROR "no generated code under generated/ (run from the source root)")
endif()
# The controllers apart: their sources call the robot functions and the
# kernels that other generated sources define (bondc_robot_<robot>.cpp,
# bondc_kernels_<n>*.cpp), so the checks that need the bodies read all of
# generated/controllers/*.cpp in one translation unit (CONTROLLER_UNIT; the
# shared sources are include-guarded). CONTROLLER_HEADERS: every header there,
# each checked alone for being self-contained. OTHER_FILES: the models and
# robots.
set(CONTROLLER_SOURCES ${GENERATED_FILES})
list(FILTER CONTROLLER_SOURCES INCLUDE REGEX "^generated/controllers/")
file(GLOB CONTROLLER_HEADERS LIST_DIRECTORIES false RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} generated/controllers/*.h)
list(SORT CONTROLLER_HEADERS)
set(OTHER_FILES ${GENERATED_FILES})
list(FILTER OTHER_FILES EXCLUDE REGEX "^generated/controllers/")

# bondc_controller_unit(PATH): writes a file including every controller source.
function(bondc_controller_unit path)
  set(text "// Every generated controller source, one translation unit (tests/rtcheck).\n")
  foreach(source IN LISTS CONTROLLER_SOURCES)
    string(REGEX REPLACE "^generated/" "" included "${source}")
    string(APPEND text "#include \"${included}\"\n")
  endforeach()
  file(WRITE ${path} "${text}")
endfunction()

# bondc_shard(LIST): keeps every SHARDS-th entry of LIST from the SHARD-th
# (-DSHARD=k -DSHARDS=n), so that n tests spread a check over the cores.
macro(bondc_shard list)
  if(DEFINED SHARDS)
    set(_all ${${list}})
    set(${list})
    list(LENGTH _all _count)
    if(_count GREATER ${SHARD})
      math(EXPR _last "${_count} - 1")
      foreach(_i RANGE ${SHARD} ${_last} ${SHARDS})
        list(GET _all ${_i} _file)
        list(APPEND ${list} ${_file})
      endforeach()
    endif()
  endif()
endmacro()
