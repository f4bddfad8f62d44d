# The comparator must reject a mutant of the listing (one deliberate slip) against the
# reference, with the same tolerances the C++ comparison uses.
#   cmake -DALGO=.. -DMANEUVER=.. -DSEED=seed-replay -DSEED_DP=seed-replay-dp -DMUTANT=..
#         -DGEN=golden-maneuvers -DCOMPARE=golden-compare -DWORK=dir -P run_mutant.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${GEN} ${MANEUVER} OUTPUT_FILE ${WORK}/input.csv RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "golden-maneuvers ${MANEUVER} failed")
endif()
foreach(pair "seed;${SEED}" "seed_dp;${SEED_DP}" "mutant;${MUTANT}")
  list(GET pair 0 name)
  list(GET pair 1 exe)
  execute_process(COMMAND ${exe} --algo ${ALGO} INPUT_FILE ${WORK}/input.csv
                  OUTPUT_FILE ${WORK}/${name}.csv RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${exe} --algo ${ALGO} failed (${rc}): ${err}")
  endif()
endforeach()
execute_process(COMMAND ${COMPARE} ${WORK}/seed.csv ${WORK}/mutant.csv --floor ${WORK}/seed_dp.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "the comparator did not reject the mutant (exit ${rc}, expected 1)")
endif()
message("mutant rejected, as it must be")
