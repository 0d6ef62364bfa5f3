# Helpers shared by the test binaries of every folder.
add_library(bondc_allocation_counter OBJECT allocation_counter.cpp)
add_library(bondc::allocation_counter ALIAS bondc_allocation_counter)
target_include_directories(bondc_allocation_counter INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
bondc_target_warnings(bondc_allocation_counter)
