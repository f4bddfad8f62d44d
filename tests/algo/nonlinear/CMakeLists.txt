# Tests of the nonlinear algorithm (NEWOPT4, Section 4).
mcc_add_gtest(test_nonlinear_data SOURCES test_nonlinear_data.cpp)
mcc_add_gtest(test_riccati_network SOURCES test_riccati_network.cpp)
