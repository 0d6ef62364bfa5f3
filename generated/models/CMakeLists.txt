# The bundled models' generated code, as committed (tests/ checks that it is
# not stale). `cmake --build BUILD --target bondc_regenerate_models` rewrites
# it from models/bondgraphs/.
file(GLOB model_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bondc_generated_models STATIC ${model_sources})
add_library(bondc::generated_models ALIAS bondc_generated_models)
target_include_directories(bondc_generated_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bondc_generated_models PUBLIC bondc::runtime)
bondc_target_warnings(bondc_generated_models)

bondc_regenerate_target(bondc_regenerate_models models/bondgraphs generated/models)
