# bondc_regenerate_target(NAME MODELS_DIR OUTPUT_DIR [FLAGS...])
#
# A target NAME that rewrites OUTPUT_DIR (relative to the source root) from
# every .bg file in MODELS_DIR with the bondc of this build (`bondc generate
# FLAGS...`): the committed generated code, which a test compares with what
# bondc writes.
function(bondc_regenerate_target name models_dir output_dir)
  file(GLOB models CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${models_dir}/*.bg)
  set(regenerate "")
  foreach(model IN LISTS models)
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${model})
    list(APPEND regenerate COMMAND $<TARGET_FILE:bondc> generate ${ARGN} ${rel} -o ${output_dir})
  endforeach()
  add_custom_target(${name} ${regenerate}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DEPENDS bondc
    COMMENT "Regenerating ${output_dir} from ${models_dir}"
    VERBATIM)
endfunction()
