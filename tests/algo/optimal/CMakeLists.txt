# Tests of the optimal motion cueing algorithm (Section 3; listings 8.3, 8.13, 8.18, 8.19).
mcc_add_gtest(test_optimal_filters SOURCES test_ofil3_filters.cpp test_optimal_params.cpp)
mcc_add_gtest(test_optimal_cueing SOURCES test_optimal_cueing.cpp)
mcc_add_gtest(test_optimal_alloc SOURCES test_optimal_alloc.cpp LIBS mcc_test_alloc_counter)
