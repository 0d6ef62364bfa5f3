# bondc_robot: URDF import into a read-only RobotModel and the generator of
# specialised kinematics/dynamics headers; bondc-robotgen is its command line.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)

add_library(bondc_robot STATIC
  src/robot_model.cpp
  src/urdf_loader.cpp
  src/urdf_document.cpp
  src/tape.cpp
  src/codegen.cpp)
add_library(bondc::robot ALIAS bondc_robot)
target_include_directories(bondc_robot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bondc_robot
  PUBLIC bondc::runtime Eigen3::Eigen
  PRIVATE bondc_read_file urdfdom::urdfdom_model ${console_bridge_LIBRARIES} tinyxml)
target_include_directories(bondc_robot SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
bondc_target_warnings(bondc_robot)

add_executable(bondc-robotgen tools/robotgen_main.cpp)
target_link_libraries(bondc-robotgen PRIVATE bondc_robot)
bondc_target_warnings(bondc-robotgen)
