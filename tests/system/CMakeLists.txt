# Cross-cutting tests: both cueing algorithms on the built-in maneuvers.
mcc_add_gtest(cueing_system_test SOURCES cueing_system_test.cpp LIBS mcc_maneuvers LABELS "unit;system")
