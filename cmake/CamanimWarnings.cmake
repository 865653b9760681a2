# Warnings are a property of camanim's own targets, never global flags.
add_library(camanim_warnings INTERFACE)
target_compile_options(camanim_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>)
