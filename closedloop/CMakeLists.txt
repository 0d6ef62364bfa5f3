# The closed-loop runner (`bondc run SCENARIO`, bondc-run): a scenario file
# (TOML) names a controller model; the runner compiles it through the
# per-user cache, builds the plant (Simbody from the model's URDF with the
# scenario's environment, or the robot's own bond graph, compiled like a
# controller, on CVODE), runs them together and writes CSV, summary.md and
# plots, and checks the scenario's criteria. C++20; Simbody is reached
# through validation/simbody_plant.h only.
find_package(tomlplusplus 3 REQUIRED)
find_package(SUNDIALS REQUIRED)
add_library(bondc_closedloop STATIC
  src/quantity.cpp
  src/toml_reader.cpp
  src/scenario_loader.cpp
  src/controller_library.cpp
  src/environment.cpp
  src/engine.cpp
  src/controlled_energy.cpp
  src/plant_model.cpp
  src/cvode_plant.cpp
  src/report.cpp
  src/run_setup.cpp)
target_include_directories(bondc_closedloop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# SUNDIALS comes first on the link line (of every program linking this):
# Simbody's libSimTKmath exports N_Vector functions of an old SUNDIALS (its
# CPodes), and the dynamic linker binds each symbol to the first library
# that defines it (validation/tests/CMakeLists.txt, the CVODE free motion).
target_link_libraries(bondc_closedloop PRIVATE SUNDIALS::cvodes_shared SUNDIALS::nvecserial_shared
                      SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)
target_link_libraries(bondc_closedloop
  PUBLIC bondc_loop_parts bondc_frontend bondc_shared_object tomlplusplus::tomlplusplus
  PRIVATE bondc_plot_script)
bondc_target_warnings(bondc_closedloop)

add_executable(bondc-run tools/run_main.cpp)
target_link_libraries(bondc-run PRIVATE bondc_closedloop)
# Next to bondc, which runs it for `bondc run`, and which it shares the
# runtime headers' location with (support/install_layout.h).
set_target_properties(bondc-run PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/compiler)
bondc_target_warnings(bondc-run)
install(TARGETS bondc-run RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(BONDC_BUILD_TESTS)
  add_subdirectory(tests)
endif()
