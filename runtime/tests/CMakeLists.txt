find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(runtime_spatial_test spatial_test.cpp)
target_link_libraries(runtime_spatial_test PRIVATE bondc::runtime GTest::gtest GTest::gtest_main)
bondc_target_warnings(runtime_spatial_test)
gtest_discover_tests(runtime_spatial_test PROPERTIES LABELS robot)
