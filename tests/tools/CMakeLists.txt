# Tests of the host-side tools: maneuvers, replay I/O (label unit) and the mcc-replay program
# (label cli).
mcc_add_gtest(mcc_tools_test
  SOURCES random_dryden_test.cpp maneuvers_test.cpp input_csv_test.cpp
  LIBS mcc_maneuvers mcc_replay_io mcc_test_alloc_counter)
