# Bounded reading of input files (support/read_file.h), shared by the front
# end and the URDF loader of bondc_robot.
add_library(bondc_read_file STATIC support/read_file.cpp)
target_include_directories(bondc_read_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
bondc_target_warnings(bondc_read_file)

# Running the plot scripts of share/bondc (support/plot_script.h), for
# bondc analyze, bondc experiment and bondc run.
add_library(bondc_plot_script STATIC support/plot_script.cpp)
target_include_directories(bondc_plot_script PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
bondc_target_warnings(bondc_plot_script)

# The bondc compiler: one library with every stage (linked by the driver,
# the tests, the benchmarks and the fuzzer) and the command-line tool.
add_library(bondc_frontend STATIC
  support/source_manager.cpp
  support/diagnostics.cpp
  support/units.cpp
  support/spelling.cpp
  support/huge_pages.cpp
  parse/lexer.cpp
  parse/parser.cpp
  parse/module_loader.cpp
  ir/expr.cpp
  ir/graph.cpp
  ir/elaborate.cpp
  ir/robot_element.cpp
  analysis/unit_check.cpp
  analysis/causality.cpp
  symbolic/symbols.cpp
  symbolic/lower.cpp
  symbolic/canonical.cpp
  symbolic/sparse_matrix.cpp
  equations/equations.cpp
  passivity/interval.cpp
  passivity/bounds.cpp
  passivity/psd.cpp
  passivity/witness.cpp
  passivity/modulation.cpp
  passivity/report.cpp
  passivity/context.cpp
  passivity/structure.cpp
  passivity/controller.cpp
  passivity/source.cpp
  passivity/storage.cpp
  passivity/resistor.cpp
  passivity/verify.cpp
  codegen/cpp_expr_writer.cpp
  codegen/controller_codegen.cpp
  codegen/controller_abi_wrapper.cpp
  codegen/model_codegen.cpp
  codegen/params_struct.cpp
  codegen/robot_embedding.cpp
  codegen/shared_robot.cpp
  codegen/kernel_files.cpp
  emit/json.cpp
  emit/causality_report.cpp
  emit/dot_writer.cpp
  emit/equations_report.cpp
  emit/passivity_report.cpp
  driver/pipeline.cpp
)
target_include_directories(bondc_frontend PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# GiNaC differentiates energies and laws symbolically (docs/design.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
# Robot elements load their URDF at elaboration (compiler/robot).
target_link_libraries(bondc_frontend PUBLIC PkgConfig::GINAC bondc::robot bondc_read_file)
bondc_target_warnings(bondc_frontend)

# analyze_command.cpp: `bondc analyze`, on the dexterity library (dexterity/).
# Generated code compiled at run time into cached shared objects (bondc
# simulate, bondc run), with Eigen's headers and the runtime's, which it
# finds from the executable's location (support/install_layout.h).
add_library(bondc_shared_object STATIC driver/model_cache.cpp driver/shared_object.cpp)
target_include_directories(bondc_shared_object PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
get_target_property(eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
target_compile_definitions(bondc_shared_object PRIVATE BONDC_EIGEN_INCLUDE="${eigen_include}")
target_link_libraries(bondc_shared_object PUBLIC bondc_read_file ${CMAKE_DL_LIBS})
bondc_target_warnings(bondc_shared_object)

add_executable(bondc driver/main.cpp driver/analyze_command.cpp driver/simulate_command.cpp)
target_link_libraries(bondc PRIVATE bondc_frontend bondc_dexterity bondc::simulate bondc_shared_object
                      bondc_plot_script)
bondc_target_warnings(bondc)
install(TARGETS bondc EXPORT bondcTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# URDF import and robot code generation (bondc-robotgen).
add_subdirectory(robot)

# The real-time safety checker (bondc-rtcheck), on Clang's libtooling.
add_subdirectory(rtcheck)
