# The closed-loop runner (`bondc run SCENARIO`, bondc-run): a scenario file
# (TOML) names a controller model; the runner compiles it through the
# per-user cache, builds the Simbody plant from the model's URDF with the
# scenario's environment, runs them together and writes CSV, summary.md
# and plots, and checks the scenario's criteria. C++20; the plant is
# reached through validation/simbody_plant.h only.
find_package(tomlplusplus 3 REQUIRED)
add_library(bondc_closedloop STATIC
  src/quantity.cpp
  src/toml_reader.cpp
  src/scenario_loader.cpp
  src/controller_library.cpp
  src/environment.cpp
  src/engine.cpp
  src/controlled_energy.cpp
  src/report.cpp
  src/run_setup.cpp)
target_include_directories(bondc_closedloop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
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
