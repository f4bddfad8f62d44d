# Tests of algo/common: LIBA, GAINOPT scaling (Eq. 2.3, Table 5.2), turbulence (Eq. 2.8),
# touchdown fairing and the per-step constant conversions, RESETC2, WTRIM3.
mcc_add_gtest(test_common_blocks
  SOURCES test_liba.cpp test_input_scaling.cpp test_augmented_turbulence.cpp
          test_fairing_discrete_time.cpp test_reset_drive_trim.cpp)
