# bondc::runtime: header-only real-time support (spatial algebra) used by
# generated code. Fixed-size Eigen only, noexcept, no heap allocation.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(bondc_runtime_headers INTERFACE)
target_include_directories(bondc_runtime_headers INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(bondc_runtime_headers INTERFACE Eigen3::Eigen)
target_compile_features(bondc_runtime_headers INTERFACE cxx_std_17)
add_library(bondc::runtime_headers ALIAS bondc_runtime_headers)

# The kernels with an eigen-decomposition, instantiated once for the iiwa's
# sizes. Every target of this tree links them and sees the headers' explicit
# instantiation declarations (BONDC_PRECOMPILED_KERNELS); a file that includes
# a generated controller then compiles none of them itself (g++ -O2: 42 s for
# a file with the shaping controller, 13 s with the declarations). Outside
# the tree the headers stay header-only: without the macro nothing changes.
add_library(bondc_runtime_kernels STATIC src/control/precompiled_kernels.cpp)
target_link_libraries(bondc_runtime_kernels PUBLIC bondc_runtime_headers)
target_compile_definitions(bondc_runtime_kernels PUBLIC BONDC_PRECOMPILED_KERNELS)
# Position independent, so that a user may link it into a shared library (a
# controller plugin).
set_target_properties(bondc_runtime_kernels PROPERTIES POSITION_INDEPENDENT_CODE ON)
bondc_target_warnings(bondc_runtime_kernels)
add_library(bondc::kernels ALIAS bondc_runtime_kernels)

add_library(bondc_runtime INTERFACE)
add_library(bondc::runtime ALIAS bondc_runtime)
target_link_libraries(bondc_runtime INTERFACE bondc_runtime_kernels)

# The build tree's include/ is a link to these headers, as an installed
# prefix's include/ holds them, so that bondc and bondc-rtcheck find them at
# <bin>/../include in both (compiler/support/install_layout.h).
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include SYMBOLIC)

# Installed (docs/design.md, "Packaging"): the headers, and the kernels
# compiled for the compiler's default ISA (the Eigen fixed-size types they
# pass by reference have the layout of that ISA; see docs/integration.md).
set_target_properties(bondc_runtime_headers PROPERTIES EXPORT_NAME runtime_headers)
set_target_properties(bondc_runtime_kernels PROPERTIES EXPORT_NAME kernels)
set_target_properties(bondc_runtime PROPERTIES EXPORT_NAME runtime)
install(TARGETS bondc_runtime_headers bondc_runtime_kernels bondc_runtime EXPORT bondcTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/bondc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

if(BONDC_BUILD_TESTS AND BONDC_NUMERIC_UNIT_TESTS)  # see the top CMakeLists.txt
  add_subdirectory(tests)
endif()
