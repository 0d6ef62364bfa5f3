# bondc-rtcheck on all generated code, wall time per run (issue 8: < 60 s).
add_executable(bench_rtcheck rtcheck_bench.cpp)
target_link_libraries(bench_rtcheck PRIVATE benchmark::benchmark)
target_compile_definitions(bench_rtcheck PRIVATE
  BONDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BONDC_RTCHECK_EXE="$<TARGET_FILE:bondc-rtcheck>"
  BONDC_CMAKE="${CMAKE_COMMAND}")
add_dependencies(bench_rtcheck bondc-rtcheck)
bondc_target_warnings(bench_rtcheck)
