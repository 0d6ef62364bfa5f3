# rtcheck (issue 8): the corpus of violating and clean programs against
# golden output, the command lines of bondc-rtcheck and `bondc rtcheck`, the
# analysis core; rtcheck and clang++ -Weverything on all generated code.
find_package(GTest REQUIRED)
include(GoogleTest)

# Runs the tool as a subprocess: libclang stays out of the test binary.
add_executable(rtcheck_tests corpus_test.cpp cli_test.cpp core_test.cpp)
target_link_libraries(rtcheck_tests PRIVATE bondc_rtcheck_core GTest::gtest_main)
target_compile_definitions(rtcheck_tests PRIVATE
  BONDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BONDC_RTCHECK_EXE="$<TARGET_FILE:bondc-rtcheck>"
  BONDC_EXE="$<TARGET_FILE:bondc>")
add_dependencies(rtcheck_tests bondc-rtcheck bondc)
bondc_target_warnings(rtcheck_tests)
gtest_discover_tests(rtcheck_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES LABELS rtcheck TIMEOUT 120 DISCOVERY_TIMEOUT 60)

# The checks of all generated code. The controllers are read in one
# translation unit (they share the kernels' instantiations), the models and
# robots file by file; ctest runs the parts in parallel.
set(unit ${CMAKE_CURRENT_BINARY_DIR}/generated_controllers_unit.cpp)
foreach(part other controllers)
  add_test(NAME rtcheck_generated_${part}
    COMMAND ${CMAKE_COMMAND} -DRTCHECK=$<TARGET_FILE:bondc-rtcheck> -DPART=${part} -DUNIT=${unit}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(rtcheck_generated_${part} PROPERTIES LABELS rtcheck TIMEOUT 300)
endforeach()

# The -Weverything compile does not depend on how this tree is built, so a
# sanitizer build does not repeat it.
if(NOT BONDC_SANITIZE AND NOT BONDC_FUZZ)
  find_program(BONDC_CLANGXX_14 clang++-14 REQUIRED)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  get_target_property(eigen_include_dirs Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  list(GET eigen_include_dirs 0 eigen_include_dir)
  set(weverything ${CMAKE_COMMAND} -DCLANGXX=${BONDC_CLANGXX_14} -DEIGEN_DIR=${eigen_include_dir})
  set(weverything_unit ${CMAKE_CURRENT_BINARY_DIR}/weverything_controllers_unit.cpp)
  foreach(part other controllers)
    add_test(NAME generated_weverything_${part}
      COMMAND ${weverything} -DPART=${part} -DUNIT=${weverything_unit}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/weverything_generated.cmake
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(generated_weverything_${part} PROPERTIES LABELS rtcheck TIMEOUT 300)
  endforeach()
endif()
