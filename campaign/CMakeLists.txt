# Campaigns (`bondc campaign CAMPAIGN`, bondc-campaign): one closed-loop
# scenario at many points, distributed over MPI ranks (OpenMPI from
# Debian; one process without a launcher). MPI is linked only by the tool
# and seen only by src/ranks.cpp; the rest is plain C++20 on closedloop/.
find_package(MPI REQUIRED COMPONENTS C)
add_library(bondc_campaign STATIC
  src/campaign_loader.cpp
  src/run_plan.cpp
  src/run_metrics.cpp
  src/results.cpp
  src/campaign_run.cpp)
target_include_directories(bondc_campaign PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bondc_campaign PUBLIC bondc_closedloop)
bondc_target_warnings(bondc_campaign)

add_executable(bondc-campaign tools/campaign_main.cpp src/ranks.cpp)
target_link_libraries(bondc-campaign PRIVATE bondc_campaign bondc_plot_script MPI::MPI_C)
# The C API only: mpi.h in C++ otherwise declares the removed C++ bindings.
target_compile_definitions(bondc-campaign PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
set_target_properties(bondc-campaign PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/compiler)
bondc_target_warnings(bondc-campaign)
install(TARGETS bondc-campaign RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

file(CREATE_LINK ${PROJECT_SOURCE_DIR}/scripts/plot_campaign.py
     ${PROJECT_BINARY_DIR}/share/bondc/plot_campaign.py SYMBOLIC)
install(FILES ${PROJECT_SOURCE_DIR}/scripts/plot_campaign.py DESTINATION ${CMAKE_INSTALL_DATADIR}/bondc)
# The bundled campaign, next to the experiments' scenario files it runs
# (validation/CMakeLists.txt installs those).
install(FILES ${PROJECT_SOURCE_DIR}/models/campaigns/ch4_safety.toml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bondc/models/campaigns)

if(BONDC_BUILD_TESTS)
  add_subdirectory(tests)
endif()
