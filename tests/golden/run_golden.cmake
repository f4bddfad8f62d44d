# One golden comparison: run the seed's FORTRAN listing (seed-replay) and the C++ port
# (mcc-replay) on the same replay input and compare every shared output column.
#   cmake -DALGO=optimal|nonlinear|nonlinear_all -DSOURCE=builtin|own -DMANEUVER=NAME
#         -DSEED=seed-replay -DSEED_DP=seed-replay-dp -DCPP=mcc-replay-or-empty
#         -DGEN=golden-maneuvers
#         -DCOMPARE=golden-compare -DWORK=dir [-DRESET_TAIL_S=seconds]
#         [-DTOL=GROUP=ABS,REL[,K]|GROUP=...] -P run_golden.cmake
# Prints "GOLDEN-SKIP: why" (the test's SKIP_REGULAR_EXPRESSION) when the C++ side, the
# maneuver or the algorithm is not available yet; fails on any other error or difference.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

if(ALGO STREQUAL "nonlinear_all")
  set(seed_algo nonlinear)
  set(cpp_args --algo nonlinear --presentations all)
else()
  set(seed_algo ${ALGO})
  set(cpp_args --algo ${ALGO})
endif()

# 1. input
if(SOURCE STREQUAL "builtin")
  if(NOT CPP)
    message("GOLDEN-SKIP: mcc-replay is not built yet (tools/replay)")
    return()
  endif()
  execute_process(COMMAND ${CPP} --list-maneuvers OUTPUT_VARIABLE list RESULT_VARIABLE rc
                  ERROR_VARIABLE err)
  string(REGEX MATCH "(^|[ \t\r\n,])${MANEUVER}([ \t\r\n,:]|$)" listed "${list}")
  if(NOT rc EQUAL 0 OR NOT listed)
    message("GOLDEN-SKIP: mcc-replay does not list maneuver '${MANEUVER}' (yet)")
    return()
  endif()
  execute_process(COMMAND ${CPP} --maneuver ${MANEUVER} OUTPUT_FILE ${WORK}/input.csv
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "mcc-replay --maneuver ${MANEUVER} failed (${rc}): ${err}")
  endif()
else()
  execute_process(COMMAND ${GEN} ${MANEUVER} OUTPUT_FILE ${WORK}/input.csv RESULT_VARIABLE rc
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "golden-maneuvers ${MANEUVER} failed (${rc}): ${err}")
  endif()
endif()

# 1b. RESET_TAIL_S: append that many seconds of RESET (RESETC2's braked branch after a braked
#     OPERATE; golden-maneuvers --append-reset)
if(DEFINED RESET_TAIL_S)
  file(RENAME ${WORK}/input.csv ${WORK}/input_operate.csv)
  execute_process(COMMAND ${GEN} --append-reset ${RESET_TAIL_S} INPUT_FILE ${WORK}/input_operate.csv
                  OUTPUT_FILE ${WORK}/input.csv RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "golden-maneuvers --append-reset ${RESET_TAIL_S} failed (${rc}): ${err}")
  endif()
endif()

# 2. the reference
execute_process(COMMAND ${SEED} --algo ${seed_algo} INPUT_FILE ${WORK}/input.csv
                OUTPUT_FILE ${WORK}/seed.csv RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "seed-replay --algo ${seed_algo} failed (${rc}): ${err}")
endif()
if(err)
  message("seed-replay stderr: ${err}")
endif()

# 2b. the same listing in double precision: the rounding floor of the reference (see
#     golden-compare --floor)
execute_process(COMMAND ${SEED_DP} --algo ${seed_algo} INPUT_FILE ${WORK}/input.csv
                OUTPUT_FILE ${WORK}/seed_dp.csv RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "seed-replay-dp --algo ${seed_algo} failed (${rc}): ${err}")
endif()

# 3. the C++ port
if(NOT CPP)
  message("GOLDEN-SKIP: reference ran (${WORK}/seed.csv); mcc-replay is not built yet")
  return()
endif()
execute_process(COMMAND ${CPP} ${cpp_args} INPUT_FILE ${WORK}/input.csv
                OUTPUT_FILE ${WORK}/cpp.csv RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  string(TOLOWER "${err}" err_lc)
  if(err_lc MATCHES "(unknown|unsupported|not (yet )?(implemented|available)|invalid).*(algo|presentations)"
     OR err_lc MATCHES "(algo|presentations).*(unknown|unsupported|not (yet )?(implemented|available)|invalid)")
    message("GOLDEN-SKIP: mcc-replay ${cpp_args} not available yet: ${err}")
    return()
  endif()
  message(FATAL_ERROR "mcc-replay ${cpp_args} failed (${rc}): ${err}")
endif()

# 4. compare (TOL: per-test tolerance overrides, '|'-separated golden-compare --tol specs)
set(tol_args)
if(DEFINED TOL)
  string(REPLACE "|" ";" tol_list "${TOL}")
  foreach(t IN LISTS tol_list)
    list(APPEND tol_args --tol ${t})
  endforeach()
endif()
execute_process(COMMAND ${COMPARE} ${WORK}/seed.csv ${WORK}/cpp.csv --floor ${WORK}/seed_dp.csv
                        ${tol_args}
                RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "golden comparison ${ALGO} ${SOURCE}/${MANEUVER} failed (files in ${WORK})")
endif()
