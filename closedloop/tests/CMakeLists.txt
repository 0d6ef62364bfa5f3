# The closed-loop runner: its parts (no controller compiled), the golden
# diagnostics of bad scenario files, and the Panda scenarios end to end.
find_package(GTest REQUIRED)
include(GoogleTest)
add_compile_options(${BONDC_COLD_CODE_OPTIONS})  # -O0 in the sanitizer build

add_executable(closedloop_tests scenario_test.cpp scenario_golden_test.cpp)
target_link_libraries(closedloop_tests PRIVATE bondc_closedloop bondc::test_support GTest::gtest_main)
target_compile_definitions(closedloop_tests PRIVATE
  BONDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BONDC_RUN_EXE="$<TARGET_FILE:bondc-run>")
add_dependencies(closedloop_tests bondc-run)
bondc_target_warnings(closedloop_tests)
gtest_discover_tests(closedloop_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES LABELS closedloop DISCOVERY_TIMEOUT 60)

# Each run compiles its controller once per user cache (about 30 s at -O2;
# the robot's shared code once for all three). One at a time: a compile
# already uses every core, and two runs of one model would both compile it.
# One label (gtest_discover_tests flattens a list into the properties):
# ctest -L matches a regular expression, so -L closedloop and -L panda
# both select these.
add_executable(closedloop_panda_tests panda_closed_loop_test.cpp)
target_link_libraries(closedloop_panda_tests PRIVATE bondc_loop_parts bondc::test_support GTest::gtest_main)
target_compile_definitions(closedloop_panda_tests PRIVATE
  BONDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BONDC_EXE="$<TARGET_FILE:bondc>")
add_dependencies(closedloop_panda_tests bondc bondc-run)
bondc_target_warnings(closedloop_panda_tests)
gtest_discover_tests(closedloop_panda_tests PROPERTIES LABELS closedloop-panda TIMEOUT 600
                     RESOURCE_LOCK bondc_panda_controllers DISCOVERY_TIMEOUT 60)
