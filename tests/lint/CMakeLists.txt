# Lint: formatting of every tracked C++ file (label lint).
find_program(MCC_CLANG_FORMAT NAMES clang-format clang-format-14)
find_program(MCC_GIT git)
if(MCC_CLANG_FORMAT AND MCC_GIT AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  add_test(NAME lint.clang_format
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${MCC_CLANG_FORMAT}
                   -DGIT=${MCC_GIT} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
  set_tests_properties(lint.clang_format PROPERTIES LABELS lint)
else()
  message(STATUS "lint.clang_format not registered (needs clang-format, git and a git checkout)")
endif()
