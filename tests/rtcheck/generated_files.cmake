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
# -DSHARD=k -DSHARDS=n keeps every n-th file from the k-th: the checks run
# as n tests that ctest spreads over the cores.
if(DEFINED SHARDS)
  set(all ${GENERATED_FILES})
  set(GENERATED_FILES)
  list(LENGTH all count)
  math(EXPR last "${count} - 1")
  foreach(i RANGE ${SHARD} ${last} ${SHARDS})
    list(GET all ${i} file)
    list(APPEND GENERATED_FILES ${file})
  endforeach()
endif()
