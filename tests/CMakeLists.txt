# GoogleTest suites, run through CTest. One binary links the front end once.
find_package(GTest REQUIRED)
include(GoogleTest)
add_compile_options(${BONDC_COLD_CODE_OPTIONS})  # -O0 in the sanitizer build

add_executable(bondc_tests
  unit/source_manager_test.cpp
  unit/read_file_test.cpp
  unit/urdf_validation_test.cpp
  unit/lexer_test.cpp
  unit/parser_test.cpp
  unit/units_test.cpp
  unit/elaborate_test.cpp
  unit/unit_check_test.cpp
  unit/causality_test.cpp
  unit/emit_test.cpp
  unit/robustness_test.cpp
  unit/passivity_test.cpp
  unit/shared_object_test.cpp
  diagnostics_test.cpp
  models_test.cpp
  passivity_test.cpp
  passivity_witness_test.cpp
  cli_test.cpp
)
target_link_libraries(bondc_tests PRIVATE bondc_frontend bondc_shared_object bondc::test_support GTest::gtest_main)
target_include_directories(bondc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# GoogleTest and the front end's headers, parsed once for the 18 files
# (about 2 s of each file's 4-11 s at -O2).
target_precompile_headers(bondc_tests PRIVATE <gtest/gtest.h> ${CMAKE_CURRENT_SOURCE_DIR}/test_support.h)
target_compile_definitions(bondc_tests PRIVATE
  BONDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BONDC_EXE="$<TARGET_FILE:bondc>")
bondc_target_warnings(bondc_tests)
add_dependencies(bondc_tests bondc)
gtest_discover_tests(bondc_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# A test binary on the front end with its own ctest label and timeout.
function(bondc_labelled_tests target label timeout)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE bondc_frontend bondc::test_support GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE BONDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  bondc_target_warnings(${target})
  gtest_discover_tests(${target} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${label} TIMEOUT ${timeout})
endfunction()

# Soundness of the passivity verdict on 10^4 random graphs of known
# passivity (property/random_graph.h).
bondc_labelled_tests(bondc_property_tests property 300 property/random_graph.cpp property/passivity_property_test.cpp)
# Passivity of multibonds of the documented maximum dimension: bounded by
# the TIMEOUT, which the entry-by-entry expansion exceeded.
bondc_labelled_tests(bondc_scale_tests scale 60 scale/passivity_scale_test.cpp)

# Generated code of the bundled models, simulated with SUNDIALS; one more
# model (a hand-reduced reference) is generated at build time through
# bondc_generate(), as a user's project would.
add_executable(bondc_simulation_tests
  simulation/simulation_test.cpp
  simulation/generated_code_test.cpp
  simulation/robot_model_test.cpp)
bondc_generate(bondc_simulation_tests simulation/models/rigid_inertias_reduced.bg
                                      simulation/models/modulated_spring.bg
                                      simulation/models/iiwa_frame_probe.bg
                                      ../models/bondgraphs/robots/iiwa_free.bg
                                      ../models/bondgraphs/robots/planar_3r_swing.bg
                                      ../models/bondgraphs/robots/planar_3r_swing_slider.bg)
target_link_libraries(bondc_simulation_tests PRIVATE
  bondc::generated_models bondc::generated_robots bondc::simulate bondc::allocation_counter bondc::test_support
  GTest::gtest_main)
target_compile_definitions(bondc_simulation_tests PRIVATE BONDC_EXE="$<TARGET_FILE:bondc>"
                                                   BONDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bondc_target_warnings(bondc_simulation_tests)
gtest_discover_tests(bondc_simulation_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# Real-time safety checker (bondc-rtcheck): corpus, CLI, generated code.
add_subdirectory(rtcheck)

# The install test (label install, about 2 min at g++ -O2 on two shared
# cores): cmake --install into a temporary prefix, the installed bondc run on
# a scenario outside the repository, tests/install built against the prefix
# with find_package(bondc) outside the repository, its output compared with
# the same program built here with the same compiler and flags, and the
# integration examples (examples/integration/) run. Not in a sanitizer
# build: the installed kernels would be instrumented and the outside
# project is not, and the packaging does not depend on how the tree is
# instrumented.
if(NOT BONDC_SANITIZE AND NOT BONDC_FUZZ)
  add_executable(install_probe install/probe.cpp)
  set_target_properties(install_probe PROPERTIES CXX_STANDARD 17)
  bondc_generate(install_probe install/oscillator.bg CONTROLLERS install/arm_hold.bg install/arm_gravity.bg
                 install/arm6_hold.bg)
  bondc_target_warnings(install_probe)
  string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
  add_test(NAME install_find_package
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install -DREFERENCE=$<TARGET_FILE:install_probe>
            -DGENERATOR=${CMAKE_GENERATOR} -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM} -DCXX=${CMAKE_CXX_COMPILER}
            -DBUILD_TYPE=${CMAKE_BUILD_TYPE} "-DCXX_BASE_FLAGS=${CMAKE_CXX_FLAGS}"
            "-DCXX_FLAGS=${CMAKE_CXX_FLAGS_${build_type}}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.cmake)
  set_tests_properties(install_find_package PROPERTIES LABELS install TIMEOUT 900)
endif()
