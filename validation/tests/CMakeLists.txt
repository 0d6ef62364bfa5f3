# Robot tests: URDF import, generated code against Simbody, finite-difference
# Jacobians, energy conservation, the PD controller in the loop, real-time
# properties and up-to-date generated headers. They run from the source root
# so that paths in messages are the repository-relative ones.
find_package(GTest REQUIRED)
include(GoogleTest)
add_compile_options(${BONDC_COLD_CODE_OPTIONS})  # -O0 in the sanitizer build

set(robot_test_dir ${CMAKE_CURRENT_SOURCE_DIR}/../..)

function(bondc_robot_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  bondc_target_warnings(${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${robot_test_dir}
                       PROPERTIES LABELS robot TIMEOUT 60)
endfunction()

bondc_robot_test(robot_urdf_test SOURCES urdf_loader_test.cpp LIBS bondc_robot)
# The numeric cross-checks (see BONDC_NUMERIC_UNIT_TESTS in the top
# CMakeLists.txt): the generated robot against Simbody, finite
# differences and analytic cases, the Simbody plant, the bond graph on
# CVODE, and allocation counts.
if(BONDC_NUMERIC_UNIT_TESTS)
  # A test-only robot with prismatic joints, general axes and rotated inertias,
  # generated at build time (as users of bondc-robotgen would).
  set(mixed_header ${CMAKE_CURRENT_BINARY_DIR}/generated/robots/mixed_joints.h)
  add_custom_command(OUTPUT ${mixed_header}
    COMMAND bondc-robotgen validation/tests/data/mixed_joints.urdf --frame gripper
            --frame tcp=gripper@0.05,0,0.02,0.1,0.2,0.3 -o ${mixed_header}
    DEPENDS bondc-robotgen ${CMAKE_CURRENT_SOURCE_DIR}/data/mixed_joints.urdf
    WORKING_DIRECTORY ${robot_test_dir}
    COMMENT "Generating mixed_joints.h"
    VERBATIM)
  add_custom_target(robot_test_generated_headers DEPENDS ${mixed_header})
  bondc_robot_test(robot_cross_validation_test SOURCES cross_validation_test.cpp
                   LIBS bondc_simbody_plant bondc::generated_robots)
  add_dependencies(robot_cross_validation_test robot_test_generated_headers)
  target_include_directories(robot_cross_validation_test PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
  bondc_robot_test(robot_analytic_test SOURCES analytic_test.cpp LIBS bondc::generated_robots)
  bondc_robot_test(robot_jacobian_fd_test SOURCES jacobian_fd_test.cpp
                   LIBS bondc::generated_robots)
  add_dependencies(robot_jacobian_fd_test robot_test_generated_headers)
  target_include_directories(robot_jacobian_fd_test PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
  bondc_robot_test(robot_simulation_test SOURCES simulation_test.cpp
                   LIBS bondc_simbody_plant bondc_robot bondc::generated_robots)
  find_package(SUNDIALS REQUIRED)
  # The iiwa's bond graph, compiled by bondc at build time, on bondc's CVODE
  # simulator against Simbody. SUNDIALS comes first on the link line: Simbody's
  # libSimTKmath exports N_Vector functions of an old SUNDIALS (its CPodes), and
  # the dynamic linker binds each symbol to the first library that defines it;
  # with Simbody first, SUNDIALS 6 gets Simbody's N_VClone and its linear solver
  # setup fails ("LS must be non-NULL").
  bondc_robot_test(robot_cvode_free_motion_test SOURCES cvode_free_motion_test.cpp
                   LIBS SUNDIALS::cvodes_shared bondc::simulate bondc_simbody_plant bondc::generated_robots
                        bondc::test_support)
  bondc_generate(robot_cvode_free_motion_test
    ${PROJECT_SOURCE_DIR}/models/bondgraphs/robots/iiwa_free.bg
    ${PROJECT_SOURCE_DIR}/models/bondgraphs/robots/iiwa_free_undamped.bg)
  # No gtest_main here: the binary replaces the global operator new.
  add_executable(robot_no_allocation_test no_allocation_test.cpp)
  target_link_libraries(robot_no_allocation_test PRIVATE bondc::generated_robots bondc::allocation_counter GTest::gtest)
  bondc_target_warnings(robot_no_allocation_test)
  gtest_discover_tests(robot_no_allocation_test PROPERTIES LABELS robot)
endif()

# The checked-in generated headers must match what the generator writes now.
foreach(robot IN ITEMS iiwa14 planar_3r planar_2link)
  add_test(NAME robotgen_up_to_date_${robot}
    COMMAND ${CMAKE_COMMAND}
      -DGENERATOR=$<TARGET_FILE:bondc-robotgen>
      -DURDF=${BONDC_ROBOTGEN_${robot}_URDF}
      "-DARGS=${BONDC_ROBOTGEN_${robot}_ARGS}"
      -DCHECKED_IN=generated/robots/${robot}.h
      -DFRESH=${CMAKE_CURRENT_BINARY_DIR}/robotgen/${robot}.h
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated.cmake
    WORKING_DIRECTORY ${robot_test_dir})
  set_tests_properties(robotgen_up_to_date_${robot} PROPERTIES LABELS robot)
endforeach()

# The tool reports an unknown frame with the model file and the frame name.
add_test(NAME robotgen_unknown_frame
  COMMAND bondc-robotgen models/robots/iiwa14.urdf -o ${CMAKE_CURRENT_BINARY_DIR}/unused.h
          --frame no_such_link
  WORKING_DIRECTORY ${robot_test_dir})
set_tests_properties(robotgen_unknown_frame PROPERTIES LABELS robot
  PASS_REGULAR_EXPRESSION
  "^models/robots/iiwa14\\.urdf: error: unknown link or frame 'no_such_link' in robot 'iiwa14'\n$")

# The experiments of issue 6: device, brakes, observer, trajectories,
# metrics, shortened runs.
bondc_robot_test(robot_experiments_test SOURCES experiments_test.cpp
                 LIBS bondc_experiments)

# The experiments at full length give docs/experiments.md's tables (about
# 35 s at -O2, several times that under the sanitizers), and the registry
# is used only for the code it holds. The g++ build checks the numbers;
# the sanitizer build runs the shortened experiments above.
if(BONDC_NUMERIC_UNIT_TESTS)
  add_executable(robot_experiment_tables_test experiment_tables_test.cpp)
  target_link_libraries(robot_experiment_tables_test PRIVATE bondc_experiments GTest::gtest GTest::gtest_main)
  bondc_target_warnings(robot_experiment_tables_test)
  gtest_discover_tests(robot_experiment_tables_test WORKING_DIRECTORY ${robot_test_dir}
                       PROPERTIES LABELS robot TIMEOUT 900)
endif()

# bondc-experiment: a shortened run writes its files; unknown names are
# usage errors.
add_test(NAME experiment_cli_short_run
  COMMAND bondc-experiment ch3-line --duration 0.05 --no-plots --quiet
          --out ${CMAKE_CURRENT_BINARY_DIR}/experiment_cli
  WORKING_DIRECTORY ${robot_test_dir})
set_tests_properties(experiment_cli_short_run PROPERTIES LABELS robot
  PASS_REGULAR_EXPRESSION "RMSE \\(eq\\. 3\\.53\\).*wrote .*experiment_cli/ \\(summary\\.md, manifest\\.csv, CSV\\)\n$")
add_test(NAME experiment_cli_unknown
  COMMAND bondc-experiment ch5-nothing
  WORKING_DIRECTORY ${robot_test_dir})
set_tests_properties(experiment_cli_unknown PROPERTIES LABELS robot
  PASS_REGULAR_EXPRESSION "^bondc-experiment: error: unknown experiment 'ch5-nothing'")

# The generated controllers: against the hand-written superposition,
# telemetry, torque limits, non-finite inputs (in every build: the safe
# outputs are what the sanitizers should see).
bondc_robot_test(robot_controller_test SOURCES controller_test.cpp
                 LIBS bondc_experiments bondc::generated_controllers)
if(BONDC_NUMERIC_UNIT_TESTS)
  # The nullspace and shaping controllers against the textbook formulas.
  bondc_robot_test(robot_controller_numeric_test SOURCES nullspace_controller_test.cpp shaping_controller_test.cpp
                   LIBS bondc_experiments bondc::generated_controllers)
  # No heap allocation in step() of the experiments' and the generated
  # controllers (no gtest_main: the binaries replace the global operator
  # new).
  add_executable(robot_experiments_no_allocation_test experiments_no_allocation_test.cpp)
  target_link_libraries(robot_experiments_no_allocation_test PRIVATE bondc_experiments
                        bondc::allocation_counter GTest::gtest)
  bondc_target_warnings(robot_experiments_no_allocation_test)
  gtest_discover_tests(robot_experiments_no_allocation_test PROPERTIES LABELS robot)
  add_executable(robot_controller_no_allocation_test controller_no_allocation_test.cpp)
  target_link_libraries(robot_controller_no_allocation_test PRIVATE bondc::generated_controllers
                        bondc::allocation_counter GTest::gtest)
  bondc_target_warnings(robot_controller_no_allocation_test)
  gtest_discover_tests(robot_controller_no_allocation_test PROPERTIES LABELS robot)
endif()
