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
# The registry entries (<stem>_registry.cpp) are the controllers' C
# interface for bondc experiment: create() and destroy() allocate by
# design, outside the real-time path, and the project's own warnings
# build them; they are not real-time code.
list(FILTER CONTROLLER_SOURCES EXCLUDE REGEX "_registry\\.cpp$")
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

# bondc_check_headers_come_first(): every controller header is the first
# #include of a controller source (its own, or a kernel part's), so that
# compiling the sources compiles each header alone: it is self-contained.
function(bondc_check_headers_come_first)
  set(first)
  foreach(source IN LISTS CONTROLLER_SOURCES)
    file(STRINGS ${source} includes REGEX "^#include " LIMIT_COUNT 1)
    if(includes MATCHES "^#include \"([^\"]+)\"")
      list(APPEND first generated/controllers/${CMAKE_MATCH_1})
    endif()
  endforeach()
  foreach(header IN LISTS CONTROLLER_HEADERS)
    list(FIND first ${header} at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${header} is no source's first include, so nothing shows it is self-contained")
    endif()
  endforeach()
endfunction()
