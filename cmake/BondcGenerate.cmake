# bondc_generate(TARGET [FILE...] [CONTROLLERS FILE...] [OUTPUT_DIR DIR]
#                [BONDC EXECUTABLE])
#
# Generates C++ for each .bg file at build time (`bondc generate FILE -o DIR`,
# as protobuf_generate does for .proto files) and compiles it into TARGET.
# A model FILE (a plant: no controller elements) gives DIR/<stem>.h and
# DIR/<stem>.cpp, which is added to TARGET's sources; a controller (listed
# after CONTROLLERS) gives the header DIR/<stem>.h only. The build must know
# which files a command writes before bondc has read the model, hence the
# keyword; a file listed as the wrong kind fails with a message that says
# so (`bondc generate --expect`). DIR is added to TARGET's include path and bondc::runtime (the
# runtime headers, the precompiled kernels, Eigen) to its usage. DIR defaults
# to ${CMAKE_CURRENT_BINARY_DIR}/bondc_generated; BONDC defaults to the bondc
# target of this build, else to the installed bondc::bondc of
# find_package(bondc), else to a `bondc` found on PATH. A model regenerates
# when its file (or bondc) changes; files it imports are not tracked.
function(bondc_generate target)
  cmake_parse_arguments(ARG "" "OUTPUT_DIR;BONDC" "CONTROLLERS" ${ARGN})
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/bondc_generated)
  endif()
  set(depends "")
  if(NOT ARG_BONDC)
    if(TARGET bondc)
      set(ARG_BONDC $<TARGET_FILE:bondc>)
      set(depends bondc)
    elseif(TARGET bondc::bondc)
      set(ARG_BONDC $<TARGET_FILE:bondc::bondc>)
      set(depends $<TARGET_FILE:bondc::bondc>)
    else()
      find_program(BONDC_EXECUTABLE bondc REQUIRED)
      set(ARG_BONDC ${BONDC_EXECUTABLE})
    endif()
  endif()
  if(NOT ARG_UNPARSED_ARGUMENTS AND NOT ARG_CONTROLLERS)
    message(FATAL_ERROR "bondc_generate(${target}): no .bg files given")
  endif()
  set(model_files ${ARG_UNPARSED_ARGUMENTS})
  set(controller_files ${ARG_CONTROLLERS})
  foreach(kind IN ITEMS model controller)
    foreach(file IN LISTS ${kind}_files)
      get_filename_component(abs ${file} ABSOLUTE)
      get_filename_component(stem ${file} NAME_WE)
      set(outputs ${ARG_OUTPUT_DIR}/${stem}.h)
      if(kind STREQUAL "model")
        list(APPEND outputs ${ARG_OUTPUT_DIR}/${stem}.cpp)
      endif()
      add_custom_command(
        OUTPUT ${outputs}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${ARG_OUTPUT_DIR}
        COMMAND ${ARG_BONDC} generate --expect ${kind} ${abs} -o ${ARG_OUTPUT_DIR}
        DEPENDS ${abs} ${depends}
        COMMENT "bondc: generating the ${kind} ${stem}"
        VERBATIM)
      target_sources(${target} PRIVATE ${outputs})
    endforeach()
  endforeach()
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${ARG_OUTPUT_DIR}>)
  if(TARGET bondc::runtime)
    target_link_libraries(${target} PUBLIC bondc::runtime)
  endif()
endfunction()
