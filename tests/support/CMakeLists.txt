# Helpers shared by the test binaries of every folder.
add_library(bondc_allocation_counter OBJECT allocation_counter.cpp)
add_library(bondc::allocation_counter ALIAS bondc_allocation_counter)
target_include_directories(bondc_allocation_counter INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
bondc_target_warnings(bondc_allocation_counter)

# Header-only helpers (simulated_rows.h): no object code, no global hooks.
add_library(bondc_test_support INTERFACE)
add_library(bondc::test_support ALIAS bondc_test_support)
target_include_directories(bondc_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
