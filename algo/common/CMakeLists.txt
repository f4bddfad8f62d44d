target_sources(mcc_algo PRIVATE common_checks.cpp)
