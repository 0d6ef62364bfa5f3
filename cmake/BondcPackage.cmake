# What `cmake --install BUILD --prefix P` puts under P, and the package that
# find_package(bondc) loads from it: bin/bondc and bin/bondc-rtcheck (which
# find P/include from their own location), include/bondc/ (the runtime
# headers), lib/libbondc_runtime_kernels.a, and lib/cmake/bondc/ with the
# exported targets bondc::runtime, bondc::kernels, bondc::bondc and
# bondc::rtcheck and bondc_generate(). Every path in the config is relative
# to P (configure_package_config_file), so the prefix may be moved.
include(CMakePackageConfigHelpers)
set(BONDC_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/bondc)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/bondcConfig.cmake.in
  ${PROJECT_BINARY_DIR}/bondcConfig.cmake
  INSTALL_DESTINATION ${BONDC_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/bondcConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(EXPORT bondcTargets NAMESPACE bondc:: DESTINATION ${BONDC_CMAKE_INSTALL_DIR})
install(FILES ${PROJECT_BINARY_DIR}/bondcConfig.cmake ${PROJECT_BINARY_DIR}/bondcConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/BondcGenerate.cmake
        DESTINATION ${BONDC_CMAKE_INSTALL_DIR})
