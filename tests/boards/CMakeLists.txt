# Tests of boards/ (issue 3): built-in data, registry, validator, TOML loader.
mcc_add_gtest(test_boards SOURCES test_boards.cpp test_board_file.cpp LIBS mcc_boards)
target_compile_definitions(test_boards PRIVATE
  MCC_TEST_BOARDS_DIR="${MCC_BOARDS_DIR}"
  MCC_TEST_EXPECTED_DEFAULT_BOARD="${MCC_BOARD}")
