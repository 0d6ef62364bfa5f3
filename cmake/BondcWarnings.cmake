# Warnings are errors in bondc's own code, for g++ and clang++ alike.
# bondc_target_warnings(TARGET) applies them to one target, so that
# third-party headers (included as SYSTEM) stay out of scope.
function(bondc_target_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Werror -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Wold-style-cast -Wcast-align -Woverloaded-virtual
    -Wdouble-promotion -Wformat=2
    -Wimplicit-fallthrough
    # GCC 12 at -O3 (Release) reports -Wrestrict on std::string
    # concatenation inside libstdc++ (GCC bug 105329, a false positive):
    # kept visible, not fatal.
    $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_GREATER_EQUAL:$<CXX_COMPILER_VERSION>,12>>:-Wno-error=restrict>)
endfunction()
