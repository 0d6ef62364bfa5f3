# The bundled controllers' generated code, as committed (tests/ checks that
# it is not stale): a header and a source each, the iiwa's kinematics and
# dynamics they share (bondc_robot_iiwa14.*) and the kernels for 7 joints,
# depending only on Eigen and the runtime headers, compiled once into this
# library (the kernel sources are empty here: bondc::runtime links the
# precompiled ones). `cmake --build BUILD --target
# bondc_regenerate_controllers` rewrites it from models/bondgraphs/controllers/.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The registry entries (<stem>_registry.cpp, bondc experiment's C
# interfaces) are a few lines each over the same headers: one translation
# unit for all of them (about 5 s each apart).
list(FILTER sources EXCLUDE REGEX "_registry\\.cpp$")
file(GLOB registry_entries CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_registry.cpp)
set(registry_unit "// Every registry entry of generated/controllers, one translation unit.\n")
foreach(entry IN LISTS registry_entries)
  get_filename_component(name ${entry} NAME)
  string(APPEND registry_unit "#include \"${name}\"\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/registry_entries.cpp CONTENT "${registry_unit}")
add_library(bondc_generated_controllers STATIC ${sources} ${CMAKE_CURRENT_BINARY_DIR}/registry_entries.cpp)
add_library(bondc::generated_controllers ALIAS bondc_generated_controllers)
target_include_directories(bondc_generated_controllers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bondc_generated_controllers PUBLIC bondc::runtime)
bondc_target_warnings(bondc_generated_controllers)

bondc_regenerate_target(bondc_regenerate_controllers models/bondgraphs/controllers generated/controllers
                        --registry-entry)

