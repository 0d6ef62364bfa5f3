# bondc::runtime: header-only real-time support (spatial algebra) used by
# generated code. Fixed-size Eigen only, noexcept, no heap allocation.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(bondc_runtime_headers INTERFACE)
target_include_directories(bondc_runtime_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bondc_runtime_headers INTERFACE Eigen3::Eigen)
target_compile_features(bondc_runtime_headers INTERFACE cxx_std_17)

# The kernels with an eigen-decomposition, instantiated once for the iiwa's
# sizes. Every target of this tree links them and sees the headers' explicit
# instantiation declarations (BONDC_PRECOMPILED_KERNELS); a file that includes
# a generated controller then compiles none of them itself (g++ -O2: 42 s for
# a file with the shaping controller, 13 s with the declarations). Outside
# the tree the headers stay header-only: without the macro nothing changes.
add_library(bondc_runtime_kernels STATIC src/control/precompiled_kernels.cpp)
target_link_libraries(bondc_runtime_kernels PUBLIC bondc_runtime_headers)
target_compile_definitions(bondc_runtime_kernels PUBLIC BONDC_PRECOMPILED_KERNELS)
bondc_target_warnings(bondc_runtime_kernels)

add_library(bondc_runtime INTERFACE)
add_library(bondc::runtime ALIAS bondc_runtime)
target_link_libraries(bondc_runtime INTERFACE bondc_runtime_kernels)

# The headers under the build tree's include/ as they are under an installed
# prefix's, so that bondc and bondc-rtcheck find them at <bin>/../include in
# both (compiler/support/install_layout.h).
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/include)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/include/bondc ${PROJECT_BINARY_DIR}/include/bondc SYMBOLIC)

if(BONDC_BUILD_TESTS)
  add_subdirectory(tests)
endif()
