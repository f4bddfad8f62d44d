# The optimal motion cueing algorithm (Section 3: WASHOPT3, OFIL3, INTEG3).
target_sources(mcc_algo PRIVATE optimal_cueing.cpp)
