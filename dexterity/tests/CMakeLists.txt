# Dexterity tests: numeric kinematics and CRBA against the generated headers,
# the checks of issue 7 (appendix A.2, frame invariance, task consistency,
# singular configurations), the input files, and the `bondc analyze` CLI.
# They run from the source root so that paths in messages are relative.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(dexterity_tests
  kinematics_test.cpp
  mobility_test.cpp
  task_hierarchy_test.cpp
  files_test.cpp
  analyze_cli_test.cpp
)
target_link_libraries(dexterity_tests PRIVATE bondc_dexterity bondc::generated_robots
                      GTest::gtest GTest::gtest_main)
target_include_directories(dexterity_tests PRIVATE ${PROJECT_SOURCE_DIR}/validation/tests)
target_compile_definitions(dexterity_tests PRIVATE
  BONDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BONDC_EXE="$<TARGET_FILE:bondc>")
add_dependencies(dexterity_tests bondc)
bondc_target_warnings(dexterity_tests)
# Listed when CTest runs, not after the link: the process loads GiNaC (through
# the front end), whose CLN leaks in a static initialiser, and only the test
# run has scripts/lsan.supp in its environment under ASan.
gtest_discover_tests(dexterity_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS dexterity TIMEOUT 120 DISCOVERY_TIMEOUT 60)
