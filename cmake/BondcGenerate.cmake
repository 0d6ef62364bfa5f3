# bondc_generate(TARGET [FILE...] [CONTROLLERS FILE...] [OUTPUT_DIR DIR]
#                [BONDC EXECUTABLE])
#
# Generates C++ for each .bg file at build time (`bondc generate FILE -o DIR`,
# as protobuf_generate does for .proto files) and compiles it into TARGET.
# A model FILE (a plant: no controller elements) gives DIR/<stem>.h and
# DIR/<stem>.cpp, which is added to TARGET's sources. A controller (listed
# after CONTROLLERS) gives DIR/<stem>.h and DIR/<stem>.cpp too, and the
# files its robot and joint count share with other controllers
# (DIR/bondc_robot_<robot>.*, DIR/bondc_kernels_<n>*.*): their names are
# known only once bondc has read the model, so each controller's command also
# writes a list of them (--shared-sources) and one source of TARGET,
# <binary dir>/bondc_generate/TARGET/shared_sources.cpp, includes every list:
# each shared file is compiled once (the files are include-guarded), however
# many controllers of TARGET use it, and no two commands declare the same
# output. Use one bondc_generate() per DIR. The build must know which
# controller files a command writes before bondc has read the model, hence
# the keyword; a file listed as the wrong kind fails with a message that
# says so (`bondc generate --expect`). DIR is added to TARGET's include path
# and bondc::runtime_headers (the runtime headers and Eigen) to its usage;
# the kernels the controllers use are compiled in TARGET with its flags (so
# also for its -march). DIR defaults to
# ${CMAKE_CURRENT_BINARY_DIR}/bondc_generated; BONDC defaults to the bondc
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
  set(support_dir ${CMAKE_CURRENT_BINARY_DIR}/bondc_generate/${target})
  set(shared_lists "")
  foreach(kind IN ITEMS model controller)
    foreach(file IN LISTS ${kind}_files)
      get_filename_component(abs ${file} ABSOLUTE)
      get_filename_component(stem ${file} NAME_WE)
      set(outputs ${ARG_OUTPUT_DIR}/${stem}.h ${ARG_OUTPUT_DIR}/${stem}.cpp)
      set(shared "")
      if(kind STREQUAL "controller")
        set(list ${support_dir}/${stem}_shared_sources.inc)
        list(APPEND outputs ${list})
        set(shared --shared-sources ${list})
        string(APPEND shared_lists "#include \"${list}\"\n")
      endif()
      add_custom_command(
        OUTPUT ${outputs}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${ARG_OUTPUT_DIR} ${support_dir}
        COMMAND ${ARG_BONDC} generate --expect ${kind} ${shared} ${abs} -o ${ARG_OUTPUT_DIR}
        DEPENDS ${abs} ${depends}
        COMMENT "bondc: generating the ${kind} ${stem}"
        VERBATIM)
      target_sources(${target} PRIVATE ${outputs})
    endforeach()
  endforeach()
  if(shared_lists)
    # Rewritten only when the list of controllers changes.
    file(CONFIGURE OUTPUT ${support_dir}/shared_sources.cpp
         CONTENT "// The robot and kernel sources the controllers of ${target} share, each once (bondc_generate()).\n${shared_lists}")
    target_sources(${target} PRIVATE ${support_dir}/shared_sources.cpp)
  endif()
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${ARG_OUTPUT_DIR}>)
  if(TARGET bondc::runtime_headers)
    target_link_libraries(${target} PUBLIC bondc::runtime_headers)
  endif()
endfunction()
