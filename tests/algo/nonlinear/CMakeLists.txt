# Tests of the nonlinear algorithm (NEWOPT4, Section 4).
mcc_add_gtest(test_nonlinear_data SOURCES test_nonlinear_data.cpp)
mcc_add_gtest(test_riccati_network SOURCES test_riccati_network.cpp)
mcc_add_gtest(test_nonlinear_cueing SOURCES test_nonlinear_cueing.cpp)
mcc_add_gtest(test_nonlinear_alloc SOURCES test_nonlinear_alloc.cpp LIBS mcc_test_alloc_counter)
mcc_add_gtest(test_state_filters SOURCES test_state_filters.cpp)
