# mcc_boards: platform descriptions as data (issue 3). Built-in boards are constexpr
# (include/mcc/boards/*.hpp); site boards are TOML files read with toml++ (Debian
# libtomlplusplus-dev, a compiled library: link tomlplusplus::tomlplusplus).
# Depends on mcc_algo for the INVPLF Jacobian check of the validator.

# The built-in boards (names as registry.cpp lists them) and the build's default.
set(MCC_BUILTIN_BOARDS langley-vms)
set(MCC_BOARD "langley-vms" CACHE STRING "Default motion platform board (one of: ${MCC_BUILTIN_BOARDS})")
set_property(CACHE MCC_BOARD PROPERTY STRINGS ${MCC_BUILTIN_BOARDS})
if(NOT MCC_BOARD IN_LIST MCC_BUILTIN_BOARDS)
  message(FATAL_ERROR "MCC_BOARD='${MCC_BOARD}' is not a built-in board (${MCC_BUILTIN_BOARDS}); "
                      "site boards are loaded at run time with --board-file PATH")
endif()

find_package(tomlplusplus 3 REQUIRED)

add_library(mcc_boards STATIC
  src/registry.cpp
  src/validate.cpp
  src/board_file.cpp
  src/algo_params.cpp)
target_include_directories(mcc_boards PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mcc_boards PUBLIC mcc_algo PRIVATE tomlplusplus::tomlplusplus mcc_warnings)
target_compile_definitions(mcc_boards PRIVATE MCC_DEFAULT_BOARD="${MCC_BOARD}")

# Where the shipped board files live (tests compare them with the built-in boards).
set(MCC_BOARDS_DIR ${CMAKE_CURRENT_SOURCE_DIR} PARENT_SCOPE)
