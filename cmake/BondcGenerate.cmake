# bondc_generate(TARGET FILE... [OUTPUT_DIR DIR] [BONDC EXECUTABLE])
#
# Generates C++ for each .bg FILE at build time (`bondc generate FILE -o DIR`,
# as protobuf_generate does for .proto files) and compiles it into TARGET:
# DIR/<stem>.cpp is added to its sources, DIR to its include path, and the
# runtime headers (bondc/sim/model_abi.h) and Eigen to its usage. DIR defaults
# to ${CMAKE_CURRENT_BINARY_DIR}/bondc_generated; BONDC defaults to the bondc
# target of this build, else to a `bondc` found on PATH. A model regenerates
# when its file (or bondc) changes; files it imports are not tracked.
function(bondc_generate target)
  cmake_parse_arguments(ARG "" "OUTPUT_DIR;BONDC" "" ${ARGN})
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/bondc_generated)
  endif()
  set(depends "")
  if(NOT ARG_BONDC)
    if(TARGET bondc)
      set(ARG_BONDC $<TARGET_FILE:bondc>)
      set(depends bondc)
    else()
      find_program(BONDC_EXECUTABLE bondc REQUIRED)
      set(ARG_BONDC ${BONDC_EXECUTABLE})
    endif()
  endif()
  if(NOT ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "bondc_generate(${target}): no .bg files given")
  endif()
  foreach(file IN LISTS ARG_UNPARSED_ARGUMENTS)
    get_filename_component(abs ${file} ABSOLUTE)
    get_filename_component(stem ${file} NAME_WE)
    set(outputs ${ARG_OUTPUT_DIR}/${stem}.h ${ARG_OUTPUT_DIR}/${stem}.cpp)
    add_custom_command(
      OUTPUT ${outputs}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${ARG_OUTPUT_DIR}
      COMMAND ${ARG_BONDC} generate ${abs} -o ${ARG_OUTPUT_DIR}
      DEPENDS ${abs} ${depends}
      COMMENT "bondc: generating ${stem}.h and ${stem}.cpp"
      VERBATIM)
    target_sources(${target} PRIVATE ${outputs})
  endforeach()
  target_include_directories(${target} PUBLIC ${ARG_OUTPUT_DIR})
  if(TARGET bondc::runtime)
    target_link_libraries(${target} PUBLIC bondc::runtime)
  endif()
endfunction()

# bondc_regenerate_target(NAME MODELS_DIR OUTPUT_DIR)
#
# A target NAME that rewrites OUTPUT_DIR (relative to the source root) from
# every .bg file in MODELS_DIR with the bondc of this build: the committed
# generated code, which a test compares with what bondc writes.
function(bondc_regenerate_target name models_dir output_dir)
  file(GLOB models CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${models_dir}/*.bg)
  set(regenerate "")
  foreach(model IN LISTS models)
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${model})
    list(APPEND regenerate COMMAND $<TARGET_FILE:bondc> generate ${rel} -o ${output_dir})
  endforeach()
  add_custom_target(${name} ${regenerate}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DEPENDS bondc
    COMMENT "Regenerating ${output_dir} from ${models_dir}"
    VERBATIM)
endfunction()
