# A project outside the bondc tree, as a user writes it: bondc found as an
# installed package, a plant and controllers generated at build time into
# one library, a program of them and the integration examples of
# docs/integration.md (examples/integration/). tests/CMakeLists.txt builds
# probe.cpp in the tree as well, and the test install_find_package
# (run_install_test.cmake) compares the two programs' output and runs the
# examples.
cmake_minimum_required(VERSION 3.25)
project(bondc_install_test LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(bondc 0.1 REQUIRED)

add_library(generated STATIC)
bondc_generate(generated oscillator.bg
               CONTROLLERS arm_hold.bg arm_gravity.bg arm6_hold.bg panda_hold.bg iiwa_fri_hold.bg)

add_executable(probe probe.cpp)
target_link_libraries(probe PRIVATE generated)

# The examples count heap allocations with the tests' counter.
set(examples ${CMAKE_CURRENT_SOURCE_DIR}/../../examples/integration)
set(support ${CMAKE_CURRENT_SOURCE_DIR}/../support)
foreach(example IN ITEMS franka_torque_callback fri_client_command ros2_control_update)
  add_executable(${example} ${examples}/${example}.cpp ${support}/allocation_counter.cpp)
  target_include_directories(${example} PRIVATE ${support})
  target_link_libraries(${example} PRIVATE generated)
  # The project's warnings (cmake/BondcWarnings.cmake), which the installed
  # package does not export.
  target_compile_options(${example} PRIVATE -Wall -Wextra -Werror -Wpedantic -Wshadow -Wnon-virtual-dtor
                         -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wdouble-promotion -Wformat=2)
endforeach()
