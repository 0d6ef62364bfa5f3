# bondc-rtcheck: the real-time safety checker on Clang 14's libtooling.
# The analysis core is plain C++ (unit-tested without Clang); libclang-cpp
# and LLVM are linked into the executable only.
add_library(bondc_rtcheck_core STATIC
  category.cpp
  call_graph.cpp
  analysis.cpp
  rules.cpp
  entry_pattern.cpp
  suppression.cpp
  options.cpp
  report.cpp)
target_include_directories(bondc_rtcheck_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
bondc_target_warnings(bondc_rtcheck_core)

find_package(Clang REQUIRED CONFIG PATHS /usr/lib/llvm-14/lib/cmake/clang NO_DEFAULT_PATH)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Clang's resource directory (stddef.h, intrinsics), for the LLVM found.
set(BONDC_RTCHECK_RESOURCE_DIR ${LLVM_LIBRARY_DIR}/clang/${LLVM_PACKAGE_VERSION})
if(NOT EXISTS ${BONDC_RTCHECK_RESOURCE_DIR}/include/stddef.h)
  message(FATAL_ERROR "no Clang resource directory at ${BONDC_RTCHECK_RESOURCE_DIR}")
endif()
get_target_property(eigen_include_dirs Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET eigen_include_dirs 0 eigen_include_dir)

add_executable(bondc-rtcheck main.cpp tool.cpp graph_builder.cpp)
target_include_directories(bondc-rtcheck SYSTEM PRIVATE ${CLANG_INCLUDE_DIRS} ${LLVM_INCLUDE_DIRS})
target_link_libraries(bondc-rtcheck PRIVATE bondc_rtcheck_core clang-cpp LLVM)
target_compile_definitions(bondc-rtcheck PRIVATE
  BONDC_RTCHECK_RESOURCE_DIR="${BONDC_RTCHECK_RESOURCE_DIR}"
  BONDC_RTCHECK_EIGEN_DIR="${eigen_include_dir}")
# Next to bondc, which runs it for `bondc rtcheck`.
set_target_properties(bondc-rtcheck PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/compiler
                                               EXPORT_NAME rtcheck)
install(TARGETS bondc-rtcheck EXPORT bondcTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
bondc_target_warnings(bondc-rtcheck)
# g++ 12 reports a null `this` in LLVM's ExternalASTSource.h once it has
# inlined it into tool.cpp at -O2 (a false positive in a system header,
# reported after inlining, so -isystem does not hide it).
target_compile_options(bondc-rtcheck PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-nonnull>)
