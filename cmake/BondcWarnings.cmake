# Warnings are errors in bondc's own code, for g++ and clang++ alike.
# bondc_target_warnings(TARGET) applies them to one target, so that
# third-party headers (included as SYSTEM) stay out of scope.
function(bondc_target_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Werror -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Wold-style-cast -Wcast-align -Woverloaded-virtual
    -Wdouble-promotion -Wformat=2
    -Wimplicit-fallthrough)
endfunction()
