# mcc_algo: pure single-precision computation. No I/O, no OS, no heap in the step functions.
# Each concern folder adds its own sources with target_sources().
add_library(mcc_algo STATIC)
target_include_directories(mcc_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mcc_algo PUBLIC Eigen3::Eigen PRIVATE mcc_warnings)
# Deterministic float math: no -ffast-math, no FMA contraction differences between builds.
target_compile_options(mcc_algo PUBLIC -ffp-contract=off)

add_subdirectory(common)
add_subdirectory(optimal)
add_subdirectory(nonlinear)
add_subdirectory(kinematics)
