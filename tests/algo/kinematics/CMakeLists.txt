# Tests of algo/kinematics (issue 3): JACKDRVR legs, the seed braking limiter, INVPLF.
mcc_add_gtest(test_kinematics
  SOURCES test_leg_extensions.cpp test_invplf.cpp test_seed_braking.cpp test_platform_kinematics.cpp
  LIBS mcc_boards mcc_test_alloc_counter)
mcc_add_gtest(test_envelope_limiter SOURCES envelope_limiter_test.cpp LIBS mcc_test_alloc_counter)
mcc_add_gtest(test_envelope_liftoff SOURCES envelope_liftoff_test.cpp LIBS mcc_boards mcc_maneuvers)
