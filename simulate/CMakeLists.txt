# bondc_simulate: SUNDIALS CVODE/IDA driver for generated models (any
# bondc_model_abi table), used by `bondc simulate` and by the tests.
find_package(SUNDIALS REQUIRED)

add_library(bondc_simulate STATIC src/simulator.cpp)
add_library(bondc::simulate ALIAS bondc_simulate)
target_include_directories(bondc_simulate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bondc_simulate
  PUBLIC bondc::runtime
  PRIVATE SUNDIALS::cvodes_shared SUNDIALS::idas_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared
          SUNDIALS::sunnonlinsolfixedpoint_shared)
bondc_target_warnings(bondc_simulate)
