# Campaigns: the plan, the loader's diagnostics (golden files), the rows
# files; and end to end on the Panda, one rank against two MPI ranks, and a
# campaign killed midway and resumed.
find_package(GTest REQUIRED)
include(GoogleTest)
add_compile_options(${BONDC_COLD_CODE_OPTIONS})  # -O0 in the sanitizer build

add_executable(campaign_tests plan_test.cpp campaign_golden_test.cpp results_test.cpp)
target_link_libraries(campaign_tests PRIVATE bondc_campaign bondc::test_support GTest::gtest_main)
target_compile_definitions(campaign_tests PRIVATE BONDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           BONDC_CAMPAIGN_EXE="$<TARGET_FILE:bondc-campaign>")
add_dependencies(campaign_tests bondc-campaign)
bondc_target_warnings(campaign_tests)
gtest_discover_tests(campaign_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES LABELS campaign DISCOVERY_TIMEOUT 60)

# mpirun as root needs --allow-run-as-root; two ranks on a 2-core machine
# (or fewer) need --oversubscribe.
find_program(BONDC_MPIRUN NAMES mpirun mpiexec REQUIRED)
add_executable(campaign_run_tests campaign_run_test.cpp)
target_link_libraries(campaign_run_tests PRIVATE bondc_loop_parts bondc::test_support GTest::gtest_main)
target_compile_definitions(campaign_run_tests PRIVATE BONDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           BONDC_EXE="$<TARGET_FILE:bondc>" BONDC_MPIRUN="${BONDC_MPIRUN}")
add_dependencies(campaign_run_tests bondc bondc-campaign)
bondc_target_warnings(campaign_run_tests)
# The Panda energy budget's controller is compiled once per user cache,
# shared with the Panda scenarios' tests: one at a time.
gtest_discover_tests(campaign_run_tests PROPERTIES LABELS campaign-panda TIMEOUT 600
                     RESOURCE_LOCK bondc_panda_controllers DISCOVERY_TIMEOUT 60)
