# Checks of the golden reference itself (no C++ side needed):
#  - seedcheck: restored excitatory vectors follow the listing's pattern, unpacked matrices are
#    symmetric, the zero pose maps to the rounded-LENEUT legs and back;
#  - for each own maneuver and both algorithms: seed-replay runs, is deterministic (two runs
#    byte-identical), and its single-precision output tracks the same listing run in double
#    precision (seed-replay-dp) within 1e-6 + 1 % of each column's peak (a sanity bound: the
#    printed table is the rounding floor that golden-compare --floor adds to the tolerances);
#  - bad input (wrong header, mode 4, non-numeric, missing column) is rejected with status 2.
#   cmake -DSEED=.. -DSEED_DP=.. -DCHECK=.. -DGEN=.. -DCOMPARE=.. -DWORK=dir -P run_seed_checks.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

execute_process(COMMAND ${CHECK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "seedcheck failed")
endif()

foreach(m pitch-doublet surge-step takeoff-roll lateral-mix)
  execute_process(COMMAND ${GEN} ${m} OUTPUT_FILE ${WORK}/${m}.csv RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "golden-maneuvers ${m} failed")
  endif()
  foreach(algo optimal nonlinear)
    set(base ${WORK}/${m}.${algo})
    foreach(run a b)
      execute_process(COMMAND ${SEED} --algo ${algo} INPUT_FILE ${WORK}/${m}.csv
                      OUTPUT_FILE ${base}.${run}.csv RESULT_VARIABLE rc ERROR_VARIABLE err)
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR "seed-replay --algo ${algo} < ${m} failed (${rc}): ${err}")
      endif()
    endforeach()
    file(SHA256 ${base}.a.csv ha)
    file(SHA256 ${base}.b.csv hb)
    if(NOT ha STREQUAL hb)
      message(FATAL_ERROR "seed-replay is not deterministic on ${m} ${algo}")
    endif()
    execute_process(COMMAND ${SEED_DP} --algo ${algo} INPUT_FILE ${WORK}/${m}.csv
                    OUTPUT_FILE ${base}.dp.csv RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "seed-replay-dp --algo ${algo} < ${m} failed (${rc}): ${err}")
    endif()
    set(sanity)
    foreach(g pos att vel rate acc legs limited pose)
      list(APPEND sanity --tol ${g}=1e-6,1e-2,0)
    endforeach()
    execute_process(COMMAND ${COMPARE} ${base}.dp.csv ${base}.a.csv ${sanity}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    message("== ${m} ${algo}: single vs double precision listing\n${out}${err}")
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "single-precision listing differs from double beyond tolerance: "
                          "${m} ${algo}")
    endif()
  endforeach()
endforeach()

# Bad input is rejected with status 2 and a message naming the line.
set(hdr "t,mode,ax,ay,az,p,q,r,phi,theta,psi,on_ground,ground_speed,w_gust")
set(case_header "t,mode,ax\n0,1,0\n")
set(case_mode "${hdr}\n0,4,0,0,0,0,0,0,0,0,0,0,0,0\n")
set(case_text "${hdr}\n0,1,0,abc,0,0,0,0,0,0,0,0,0,0\n")
set(case_cols "${hdr}\n0,1,0,0,0,0,0,0,0,0,0,0,0\n")
set(case_empty "${hdr}\n0,1,0,,0,0,0,0,0,0,0,0,0,0\n")
set(case_nan "${hdr}\n0,1,0,nan,0,0,0,0,0,0,0,0,0,0\n")
foreach(c header mode text cols empty nan)
  file(WRITE ${WORK}/bad_${c}.csv "${case_${c}}")
  execute_process(COMMAND ${SEED} --algo optimal INPUT_FILE ${WORK}/bad_${c}.csv
                  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "line [12]")
    message(FATAL_ERROR "bad input '${c}' not rejected as expected (rc ${rc}): ${err}")
  endif()
  message("bad input ${c}: rejected: ${err}")
endforeach()
