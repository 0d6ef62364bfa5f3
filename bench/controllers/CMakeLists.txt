# The generated controllers' step() (generated/controllers).
add_executable(bench_controllers controller_bench.cpp)
target_link_libraries(bench_controllers PRIVATE bondc::generated_controllers benchmark::benchmark)
bondc_target_warnings(bench_controllers)
