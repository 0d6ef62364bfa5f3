# The bundled controllers' generated code, as committed (tests/ checks that
# it is not stale): one header each, depending only on Eigen and the runtime
# headers. `cmake --build BUILD --target bondc_regenerate_controllers`
# rewrites it from models/bondgraphs/controllers/.
add_library(bondc_generated_controllers INTERFACE)
add_library(bondc::generated_controllers ALIAS bondc_generated_controllers)
target_include_directories(bondc_generated_controllers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bondc_generated_controllers INTERFACE bondc::runtime)

bondc_regenerate_target(bondc_regenerate_controllers models/bondgraphs/controllers generated/controllers)
