# Google Benchmark programs. Figures go to docs/benchmarks.md.
find_package(benchmark REQUIRED)

add_executable(bench_frontend frontend_bench.cpp)
target_link_libraries(bench_frontend PRIVATE bondc_frontend benchmark::benchmark)
bondc_target_warnings(bench_frontend)

if(TARGET bondc_robot AND TARGET bondc_simbody_plant)
  add_subdirectory(robot)
endif()

if(TARGET bondc_experiments)
  add_executable(bench_experiments experiments/experiments_bench.cpp)
  target_link_libraries(bench_experiments PRIVATE bondc_experiments benchmark::benchmark)
  bondc_target_warnings(bench_experiments)
endif()

if(TARGET bondc_closedloop)
  add_executable(bench_closedloop closedloop/closedloop_bench.cpp)
  target_link_libraries(bench_closedloop PRIVATE bondc_closedloop benchmark::benchmark)
  bondc_target_warnings(bench_closedloop)
endif()

if(TARGET bondc_runtime)
  add_subdirectory(control)
endif()

if(TARGET bondc_generated_controllers)
  add_subdirectory(controllers)
endif()

if(TARGET bondc-rtcheck)
  add_subdirectory(rtcheck)
endif()

if(TARGET bondc_generated_models AND TARGET bondc_simulate)
  add_executable(bench_models models/model_bench.cpp)
  target_link_libraries(bench_models PRIVATE bondc::generated_models bondc::generated_robots bondc::simulate
                                             benchmark::benchmark)
  bondc_generate(bench_models ${PROJECT_SOURCE_DIR}/models/bondgraphs/robots/iiwa_free.bg)
  bondc_target_warnings(bench_models)
endif()
