# A project outside the bondc tree, as a user writes it: bondc found as an
# installed package, a plant and a controller generated at build time.
# tests/CMakeLists.txt builds probe.cpp in the tree as well, and the test
# install_find_package (run_install_test.cmake) compares the two programs'
# output.
cmake_minimum_required(VERSION 3.25)
project(bondc_install_test LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(bondc 0.1 REQUIRED)

add_executable(probe probe.cpp)
bondc_generate(probe oscillator.bg CONTROLLERS arm_hold.bg arm_gravity.bg arm6_hold.bg)
