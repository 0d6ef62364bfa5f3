# Generated iiwa14 kinematics/dynamics against Orocos KDL and Simbody.
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)

add_executable(bench_robot robot_bench.cpp)
target_include_directories(bench_robot SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(bench_robot PRIVATE
  bondc_robot bondc_simbody_plant bondc::generated_robots ${orocos_kdl_LIBRARIES}
  benchmark::benchmark)
bondc_target_warnings(bench_robot)
# Run from the source root (the benchmark loads models/robots/iiwa14.urdf).
