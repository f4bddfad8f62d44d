add_subdirectory(common)
add_subdirectory(optimal)
add_subdirectory(nonlinear)
add_subdirectory(kinematics)
