# Robot validation: the Simbody plant of a URDF (independent of the generated
# code), the generated robot headers and their cross-validation tests.

# The robot library lives in compiler/robot; compiler/CMakeLists.txt adds it.
# Until it does, add it from here so the robot targets exist.
if(NOT TARGET bondc_robot)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../compiler/robot
                   ${CMAKE_CURRENT_BINARY_DIR}/compiler-robot)
endif()

set(BONDC_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)

# Generated robot headers, checked in under generated/robots. Each entry:
# name|urdf|generator arguments (separated by |).
set(BONDC_ROBOTS
  "iiwa14|models/robots/iiwa14.urdf|--frame|iiwa_link_ee|--frame|iiwa_link_4"
  "planar_3r|models/robots/planar_3r.urdf|--frame|tip"
  "planar_2link|models/robots/planar_2link.urdf|--frame|tool")

add_library(bondc_generated_robots INTERFACE)
add_library(bondc::generated_robots ALIAS bondc_generated_robots)
target_include_directories(bondc_generated_robots INTERFACE ${BONDC_SOURCE_ROOT}/generated)
target_link_libraries(bondc_generated_robots INTERFACE bondc::runtime)

# `cmake --build . --target bondc_regenerate_robots` rewrites the checked-in
# headers; the robotgen_up_to_date_* tests fail when they are stale.
set(regen_commands)
foreach(entry IN LISTS BONDC_ROBOTS)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 robot)
  list(GET parts 1 urdf)
  list(SUBLIST parts 2 -1 args)
  list(APPEND regen_commands COMMAND bondc-robotgen ${urdf} ${args} -o generated/robots/${robot}.h)
  set(BONDC_ROBOTGEN_${robot}_URDF ${urdf})
  set(BONDC_ROBOTGEN_${robot}_ARGS ${args})
endforeach()
add_custom_target(bondc_regenerate_robots ${regen_commands}
  WORKING_DIRECTORY ${BONDC_SOURCE_ROOT}
  COMMENT "Regenerating generated/robots/*.h"
  VERBATIM)

# The Simbody plant. Simbody's headers do not compile as C++20 (ambiguous
# operator==), so this target is C++17; Debian's Simbody is built without
# NDEBUG and defining it here breaks realizeTopology() of a 7-link chain, so
# -UNDEBUG cancels the build type's -DNDEBUG (the -O2 stays).
find_package(Simbody REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
add_library(bondc_simbody_plant STATIC
  simbody/src/simbody_plant.cpp
  simbody/src/simulation_log.cpp)
add_library(bondc::simbody_plant ALIAS bondc_simbody_plant)
set_target_properties(bondc_simbody_plant PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_compile_options(bondc_simbody_plant PRIVATE -UNDEBUG)
target_include_directories(bondc_simbody_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/simbody/include)
target_include_directories(bondc_simbody_plant SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(bondc_simbody_plant
  PUBLIC bondc::runtime Eigen3::Eigen
  PRIVATE SimTKsimbody SimTKmath SimTKcommon urdfdom::urdfdom_model ${console_bridge_LIBRARIES})
bondc_target_warnings(bondc_simbody_plant)

# What the experiments and the closed-loop runner (closedloop/) share: the
# collision device of sec. 4.2.1, the metrics, the CSV table. C++20, no
# Simbody header (they reach the plant through simbody_plant.h only).
add_library(bondc_loop_parts STATIC
  experiments/src/collision_device.cpp
  experiments/src/metrics.cpp
  experiments/src/table.cpp)
target_include_directories(bondc_loop_parts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/experiments/include)
target_link_libraries(bondc_loop_parts PUBLIC bondc_simbody_plant)
bondc_target_warnings(bondc_loop_parts)

# The registry of the controllers linked into bondc experiment: the in-tree
# generated ones (generated/controllers/<stem>_registry.cpp, listed here).
file(GLOB registry_entries CONFIGURE_DEPENDS ${BONDC_SOURCE_ROOT}/generated/controllers/*_registry.cpp)
set(BONDC_REGISTRY_DECLARATIONS "")
set(BONDC_REGISTRY_ENTRIES "")
foreach(entry IN LISTS registry_entries)
  get_filename_component(stem ${entry} NAME_WE)
  string(REGEX REPLACE "_registry$" "" stem ${stem})
  string(APPEND BONDC_REGISTRY_DECLARATIONS
         "extern const bondc::control::RegisteredController bondc_registered_${stem};\n")
  string(APPEND BONDC_REGISTRY_ENTRIES "      &bondc_registered_${stem},\n")
endforeach()
configure_file(experiments/src/in_tree_controllers.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/in_tree_controllers.cpp @ONLY)
add_library(bondc_controller_registry STATIC ${CMAKE_CURRENT_BINARY_DIR}/in_tree_controllers.cpp)
target_link_libraries(bondc_controller_registry PUBLIC bondc_closedloop bondc::generated_robots
                      bondc::generated_controllers)
bondc_target_warnings(bondc_controller_registry)

# The experiments of chapters 3 and 4: their scenario files
# (models/scenarios/ch*.toml) on the closed-loop engine, and their tables.
add_library(bondc_experiments STATIC experiments/src/experiments.cpp)
add_library(bondc::experiments ALIAS bondc_experiments)
target_link_libraries(bondc_experiments PUBLIC bondc_controller_registry PRIVATE bondc_plot_script)
bondc_target_warnings(bondc_experiments)
# The plot script, run from <bin>/../share/bondc (support/install_layout.h):
# installed there, and linked there in the build tree.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/bondc)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/scripts/plot_experiment.py
     ${PROJECT_BINARY_DIR}/share/bondc/plot_experiment.py SYMBOLIC)
install(FILES ${PROJECT_SOURCE_DIR}/scripts/plot_experiment.py DESTINATION ${CMAKE_INSTALL_DATADIR}/bondc)
# The experiments' scenario files, the URDF and the controller models they
# name, at the same relative paths under <bin>/../share/bondc/models: the
# source tree's models/ linked there in the build tree.
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/models ${PROJECT_BINARY_DIR}/share/bondc/models SYMBOLIC)
file(GLOB experiment_scenarios ${PROJECT_SOURCE_DIR}/models/scenarios/ch*.toml)
file(GLOB experiment_controllers ${PROJECT_SOURCE_DIR}/models/bondgraphs/controllers/ch[34]_*.bg)
install(FILES ${experiment_scenarios} DESTINATION ${CMAKE_INSTALL_DATADIR}/bondc/models/scenarios)
install(FILES ${experiment_controllers} DESTINATION ${CMAKE_INSTALL_DATADIR}/bondc/models/bondgraphs/controllers)
install(FILES ${PROJECT_SOURCE_DIR}/models/robots/iiwa14.urdf DESTINATION ${CMAKE_INSTALL_DATADIR}/bondc/models/robots)

# bondc-experiment: ch3-line, ch3-circle, ch4-collision (`bondc experiment`).
add_executable(bondc-experiment tools/experiment_main.cpp)
target_link_libraries(bondc-experiment PRIVATE bondc_experiments)
# Next to bondc, which runs it for `bondc experiment`.
set_target_properties(bondc-experiment PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/compiler)
bondc_target_warnings(bondc-experiment)
install(TARGETS bondc-experiment RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(BONDC_BUILD_TESTS)
  add_subdirectory(tests)
endif()
