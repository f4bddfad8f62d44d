# Project-wide warning policy: everything on, warnings are errors (the brief).
add_library(mcc_warnings INTERFACE)
target_compile_options(mcc_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wdouble-promotion
  -Wold-style-cast -Wnon-virtual-dtor -Woverloaded-virtual -Wnull-dereference
  -Wformat=2 -Wimplicit-fallthrough -Werror)
