# bondc::runtime: header-only real-time support (spatial algebra) used by
# generated code. Fixed-size Eigen only, noexcept, no heap allocation.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(bondc_runtime INTERFACE)
add_library(bondc::runtime ALIAS bondc_runtime)
target_include_directories(bondc_runtime INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bondc_runtime INTERFACE Eigen3::Eigen)
target_compile_features(bondc_runtime INTERFACE cxx_std_17)

if(BONDC_BUILD_TESTS)
  add_subdirectory(tests)
endif()
