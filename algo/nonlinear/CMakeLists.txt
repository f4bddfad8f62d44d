# Nonlinear motion cueing algorithm (NEWOPT4, Section 4): headers in
# include/mcc/algo/nonlinear/, the sequencing and INTEG4 here.
target_sources(mcc_algo PRIVATE nonlinear_cueing.cpp)
