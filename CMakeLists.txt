cmake_minimum_required(VERSION 3.25)
# C is enabled because LLVM's CMake config (find_package(Clang)) needs it.
project(bondc VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(BONDC_SANITIZE "Build everything with AddressSanitizer and UBSan" OFF)
option(BONDC_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(BONDC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(BONDC_BUILD_TESTS "Build the GoogleTest suites" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(BondcWarnings)
include(BondcGenerate)
include(BondcRegenerate)

if(BONDC_SANITIZE OR BONDC_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# The sanitizer build (scripts/test.sh, step 2) runs the tests of code that
# handles memory and input: the compiler and its tools, the loaders, the
# simulators, the closed loop, campaigns, the generated controllers in the
# shortened experiments. The numeric tests compare fixed-size Eigen
# arithmetic with reference formulas or with Simbody: the header-only
# kernels (runtime/tests), the dexterity analysis (dexterity/tests), and
# validation/tests' cross-checks of the generated robot and controllers
# and its allocation counts. The same templates run under the sanitizers
# inside the generated controllers, and those tests were a third of the
# sanitizer build's compile time, so they build in the g++ build only.
# Code those tests barely run compiles at -O0 there (half the compile time
# of -O1 with UBSan): the test drivers themselves, and the dexterity
# analysis (one `bondc analyze` test); the code under test keeps -O1.
if(BONDC_SANITIZE OR BONDC_FUZZ)
  set(BONDC_NUMERIC_UNIT_TESTS OFF)
  set(BONDC_COLD_CODE_OPTIONS -O0)
else()
  set(BONDC_NUMERIC_UNIT_TESTS ON)
  set(BONDC_COLD_CODE_OPTIONS "")
endif()
if(BONDC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BONDC_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14")
  endif()
  # Coverage instrumentation only in what the fuzzer exercises (the front
  # end, tests/fuzz/CMakeLists.txt): on every file it cost a third of the
  # sanitizer build's time (docs/benchmarks.md, "Build time").
endif()

if(BONDC_BUILD_TESTS)
  enable_testing()  # before every subdirectory that registers tests
  add_subdirectory(tests/support)
endif()

add_subdirectory(compiler)
# Robot runtime, Simbody validation (issue 4) and dexterity analysis (issue 7)
# plug in when present.
foreach(dir runtime simulate generated/models generated/controllers validation closedloop campaign dexterity)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# `cmake --install`: the tools, the runtime and find_package(bondc).
include(BondcPackage)

if(BONDC_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(BONDC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(BONDC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
