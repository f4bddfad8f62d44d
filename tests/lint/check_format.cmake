# ctest driver: every tracked C++ file is formatted with the repo's .clang-format.
# -DSOURCE_DIR=... -DCLANG_FORMAT=... -DGIT=...
execute_process(COMMAND ${GIT} ls-files -- "*.cpp" "*.hpp"
                WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE files RESULT_VARIABLE rc
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "git ls-files failed (${rc}): not a git checkout?")
endif()
string(REPLACE "\n" ";" files "${files}")
list(LENGTH files n)
execute_process(COMMAND ${CLANG_FORMAT} --dry-run -Werror ${files}
                WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "clang-format: files need formatting (run clang-format -i):\n${err}")
endif()
message(STATUS "clang-format: ${n} files formatted")
