# Tests of the host-side tools: maneuvers, replay I/O (label unit) and the mcc-replay program
# (label cli).
mcc_add_gtest(mcc_tools_test
  SOURCES random_dryden_test.cpp maneuvers_test.cpp input_csv_test.cpp replay_run_test.cpp
  LIBS mcc_maneuvers mcc_replay_io mcc_test_alloc_counter)
# The runway maneuvers against the langley-vms board and the seed braking (issue 3).
mcc_add_gtest(mcc_tools_braking_test
  SOURCES braking_maneuvers_test.cpp
  LIBS mcc_maneuvers mcc_boards)

# ---- mcc-replay command-line tests (label cli) ----
set(MCC_REPLAY_CLI ${CMAKE_CURRENT_SOURCE_DIR}/cli/replay_cli.cmake)
set(MCC_REPLAY_DATA ${CMAKE_CURRENT_SOURCE_DIR}/cli/data)

function(mcc_replay_cli name)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/cli/${name})
  file(MAKE_DIRECTORY ${work})
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DREPLAY=$<TARGET_FILE:mcc-replay> -DWORK=${work} ${ARGN}
                   -P ${MCC_REPLAY_CLI})
  set_tests_properties(${name} PROPERTIES LABELS cli)
endfunction()

# Maneuver -> replay pipelines: header, one row per step, bit-identical twice.
mcc_replay_cli(cli.takeoff.optimal -DCASE=pipeline -DMANEUVER=takeoff -DALGO=optimal)
mcc_replay_cli(cli.takeoff.nonlinear_3 -DCASE=pipeline -DMANEUVER=takeoff -DALGO=nonlinear)
mcc_replay_cli(cli.takeoff.nonlinear_p3 -DCASE=pipeline -DMANEUVER=takeoff -DALGO=nonlinear
               -DPRESENTATIONS=3)
mcc_replay_cli(cli.takeoff.nonlinear_all -DCASE=pipeline -DMANEUVER=takeoff -DALGO=nonlinear
               -DPRESENTATIONS=all)
mcc_replay_cli(cli.landing.optimal -DCASE=pipeline -DMANEUVER=landing-turbulence -DALGO=optimal)
mcc_replay_cli(cli.surge_500hz.optimal -DCASE=pipeline -DMANEUVER=surge-step -DALGO=optimal
               -DDT=0.002)

# Bad input: exit 1, the line and column on stderr, nothing on stdout.
foreach(bad
    "empty|error: empty input"
    "wrong_header|error: line 1, column 3 \\(ax\\): wrong header"
    "short_row|error: line 3, column 14 \\(w_gust\\): malformed row: 13 fields"
    "non_numeric|error: line 4, column 7 \\(q\\): not a number: \"abc\""
    "non_finite|error: line 5, column 5 \\(az\\): not finite"
    "bad_mode|error: line 3, column 2 \\(mode\\): mode must be 1"
    "bad_on_ground|error: line 4, column 12 \\(on_ground\\): on_ground must be 0 or 1"
    "t_not_increasing|error: line 4, column 1 \\(t\\): t = 0.016 is not greater"
    "t_spacing|error: line 5, column 1 \\(t\\): time step 0.028 s .* by more than 1 %")
  string(REPLACE "|" ";" parts "${bad}")
  list(GET parts 0 file)
  list(GET parts 1 expect)
  mcc_replay_cli(cli.reject.${file} -DCASE=reject -DALGO=nonlinear
                 -DINPUT=${MCC_REPLAY_DATA}/${file}.csv "-DEXPECT=${expect}")
endforeach()
mcc_replay_cli(cli.reject.dt_mismatch -DCASE=reject -DALGO=optimal -DDT=0.002
               -DINPUT=${MCC_REPLAY_DATA}/valid_short.csv
               "-DEXPECT=line 3, column 1 \\(t\\): time step 0.016 s .* differs from --dt 0.00200000009 s")

# Options and messages.
mcc_replay_cli(cli.list -DCASE=args -DARGS=--list-maneuvers -DEXIT=0
               "-DEXPECT=rest.*pitch-doublet.*surge-step.*takeoff.*landing-turbulence.*aggressive-liftoff")
mcc_replay_cli(cli.no_mode -DCASE=args -DARGS= -DEXIT=2 "-DEXPECT=--algo, --maneuver, --list-maneuvers")
mcc_replay_cli(cli.bad_algo -DCASE=args "-DARGS=--algo,adaptive" -DEXIT=2 "-DEXPECT=adaptive")
mcc_replay_cli(cli.bad_maneuver -DCASE=args "-DARGS=--maneuver,barrel-roll" -DEXIT=2
               "-DEXPECT=barrel-roll")
mcc_replay_cli(cli.bad_presentations -DCASE=args "-DARGS=--algo,nonlinear,--presentations,0" -DEXIT=2
               "-DEXPECT=integer >= 1 or 'all'")
mcc_replay_cli(cli.presentations_optimal -DCASE=args "-DARGS=--algo,optimal,--presentations,3"
               -DEXIT=2 "-DEXPECT=--algo nonlinear only")
mcc_replay_cli(cli.bad_dt -DCASE=args "-DARGS=--maneuver,rest,--dt,0.5" -DEXIT=2 "-DEXPECT=--dt")
mcc_replay_cli(cli.warn_mode -DCASE=args "-DARGS=--algo,optimal" -DEXIT=0
               -DINPUT=${MCC_REPLAY_DATA}/starts_in_operate.csv
               "-DEXPECT=warning: line 2: the run starts in OPERATE")
