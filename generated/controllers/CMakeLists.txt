# The bundled controllers' generated code, as committed (tests/ checks that
# it is not stale): one header each, depending only on Eigen and the runtime
# headers. `cmake --build BUILD --target bondc_regenerate_controllers`
# rewrites it from models/bondgraphs/controllers/.
add_library(bondc_generated_controllers INTERFACE)
add_library(bondc::generated_controllers ALIAS bondc_generated_controllers)
target_include_directories(bondc_generated_controllers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bondc_generated_controllers INTERFACE bondc::runtime)

file(GLOB bundled_controllers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/models/bondgraphs/controllers/*.bg)
set(regenerate "")
foreach(model IN LISTS bundled_controllers)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${model})
  list(APPEND regenerate COMMAND $<TARGET_FILE:bondc> generate ${rel} -o generated/controllers)
endforeach()
add_custom_target(bondc_regenerate_controllers ${regenerate}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DEPENDS bondc
  COMMENT "Regenerating generated/controllers from models/bondgraphs/controllers"
  VERBATIM)
