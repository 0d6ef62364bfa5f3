# Controller kernels (runtime/include/bondc/control) on the generated iiwa.
find_package(benchmark REQUIRED)

add_executable(bench_control control_bench.cpp)
target_include_directories(bench_control PRIVATE
  ${PROJECT_SOURCE_DIR}/generated ${PROJECT_SOURCE_DIR}/runtime/tests/control)
target_link_libraries(bench_control PRIVATE bondc::runtime benchmark::benchmark)
bondc_target_warnings(bench_control)
