# Platform kinematics: JACKDRVR leg extensions, the seed's braking limiter, INVPLF (issue 3).
target_sources(mcc_algo PRIVATE
  leg_extensions.cpp
  seed_braking_limiter.cpp
  invplf.cpp
  platform_kinematics.cpp)
target_sources(mcc_algo PRIVATE envelope_limiter.cpp)
