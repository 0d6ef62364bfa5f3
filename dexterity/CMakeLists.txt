# bondc_dexterity: dexterity and task-conflict analysis of a RobotModel loaded
# at run time (chapter 2 and sec. 3.3-3.4.2 of the dissertation): numeric
# kinematics and CRBA, the mobility tensor, joint-coordinate charts, task
# hierarchies, and the joint-coordinates and tasks files. Used by
# `bondc analyze` and, later, by the impedance-shaping controllers.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(bondc_dexterity STATIC
  src/kinematics.cpp
  src/mass_matrix.cpp
  src/rank.cpp
  src/mobility.cpp
  src/joint_coordinates.cpp
  src/line_lexer.cpp
  src/joint_coordinates_file.cpp
  src/task_hierarchy.cpp
  src/tasks_file.cpp
  src/configuration_analysis.cpp
  src/report.cpp
  src/trajectory_file.cpp)
add_library(bondc::dexterity ALIAS bondc_dexterity)
target_include_directories(bondc_dexterity PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# support/ (source manager, diagnostics, spelling) comes from the front end.
target_link_libraries(bondc_dexterity PUBLIC bondc_robot bondc_frontend Eigen3::Eigen)
target_compile_options(bondc_dexterity PRIVATE ${BONDC_COLD_CODE_OPTIONS})  # see the top CMakeLists.txt
bondc_target_warnings(bondc_dexterity)
# The plot script of `bondc analyze --trajectory`, which bondc runs from
# <bin>/../share/bondc (support/install_layout.h): installed there, and
# linked there in the build tree.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/bondc)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/scripts/plot_dexterity.py ${PROJECT_BINARY_DIR}/share/bondc/plot_dexterity.py
     SYMBOLIC)
install(FILES ${PROJECT_SOURCE_DIR}/scripts/plot_dexterity.py DESTINATION ${CMAKE_INSTALL_DATADIR}/bondc)

if(BONDC_BUILD_TESTS AND BONDC_NUMERIC_UNIT_TESTS)  # see the top CMakeLists.txt
  add_subdirectory(tests)
endif()
