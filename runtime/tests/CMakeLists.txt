find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(runtime_spatial_test spatial_test.cpp)
target_link_libraries(runtime_spatial_test PRIVATE bondc::runtime GTest::gtest GTest::gtest_main)
bondc_target_warnings(runtime_spatial_test)
gtest_discover_tests(runtime_spatial_test PROPERTIES LABELS robot)

# The fixed-cost 3x3 symmetric eigensolver against Eigen's iterative one
# (10^6 matrices, about 1 s in Release).
add_executable(runtime_linalg_test linalg/symmetric_eigen3_test.cpp linalg/cholesky_test.cpp)
target_link_libraries(runtime_linalg_test PRIVATE bondc::runtime GTest::gtest GTest::gtest_main)
bondc_target_warnings(runtime_linalg_test)
gtest_discover_tests(runtime_linalg_test PROPERTIES LABELS robot)

# Test support compiled once instead of in every test file (g++ spends most of
# a test file's time on the Eigen instantiations it holds, more than linearly
# in their number; docs/benchmarks.md, "Build time"): the dynamic-size
# references (textbook.h) and Random::spd. The kernels with an
# eigen-decomposition come compiled from bondc_runtime_kernels.
add_library(bondc_control_test_support STATIC
  control/textbook.cpp
  control/random_inputs.cpp)
target_include_directories(bondc_control_test_support PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/control ${PROJECT_SOURCE_DIR}/generated)
target_link_libraries(bondc_control_test_support PUBLIC bondc::runtime)
bondc_target_warnings(bondc_control_test_support)

# Controller kernels (bondc/control): each against a direct evaluation of the
# dissertation's formulas on random inputs, some on the generated iiwa.
add_executable(runtime_control_test
  control/cartesian_impedance_test.cpp
  control/damping_design_test.cpp
  control/nullspace_projection_test.cpp
  control/dynamic_decoupling_test.cpp
  control/consistent_task_hierarchy_test.cpp
  control/impedance_shaping_test.cpp
  control/passivity_guards_test.cpp
  control/energy_budget_test.cpp)
target_link_libraries(runtime_control_test PRIVATE bondc_control_test_support GTest::gtest GTest::gtest_main)
bondc_target_warnings(runtime_control_test)
gtest_discover_tests(runtime_control_test PROPERTIES LABELS robot)

# No heap allocation in any controller kernel. No gtest_main: the binary
# replaces the global operator new (tests/support, added before runtime/).
add_executable(runtime_control_no_allocation_test control/no_allocation_test.cpp)
target_link_libraries(runtime_control_no_allocation_test PRIVATE
  bondc_control_test_support bondc::allocation_counter GTest::gtest)
bondc_target_warnings(runtime_control_no_allocation_test)
gtest_discover_tests(runtime_control_no_allocation_test PROPERTIES LABELS robot)
