# The parser fuzzer (clang only: -DBONDC_FUZZ=ON with CMAKE_CXX_COMPILER=clang++-14).
# Coverage guides the fuzzer through the front end it links.
target_compile_options(bondc_frontend PRIVATE -fsanitize=fuzzer-no-link)
add_executable(bondc_parser_fuzzer parser_fuzzer.cpp)
target_compile_options(bondc_parser_fuzzer PRIVATE -fsanitize=fuzzer-no-link)
target_link_libraries(bondc_parser_fuzzer PRIVATE bondc_frontend)
target_link_options(bondc_parser_fuzzer PRIVATE -fsanitize=fuzzer)
bondc_target_warnings(bondc_parser_fuzzer)

# The structure-aware fuzzer of the passes behind the parser: its input
# bytes choose a well-formed model.
add_executable(bondc_pipeline_fuzzer pipeline_fuzzer.cpp)
target_compile_options(bondc_pipeline_fuzzer PRIVATE -fsanitize=fuzzer-no-link)
target_link_libraries(bondc_pipeline_fuzzer PRIVATE bondc_frontend)
target_link_options(bondc_pipeline_fuzzer PRIVATE -fsanitize=fuzzer)
bondc_target_warnings(bondc_pipeline_fuzzer)
