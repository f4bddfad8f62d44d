# Golden reference: the seed's own FORTRAN listing (Section 8), transcribed into fixed-form
# FORTRAN 77 with only the documented OCR/listing errata repaired (each marked
# `C MCC-ERRATUM:`), run by a host program `seed-replay` on the replay CSV, and compared
# column by column with the C++ port (`mcc-replay`). See docs/golden.md.
#
# Built only when a Fortran compiler is found (Debian: gfortran).

include(CheckLanguage)
check_language(Fortran)
if(NOT CMAKE_Fortran_COMPILER)
  message(STATUS "golden: no Fortran compiler found: the seed reference and the golden tests are "
                 "not built (apt-get install gfortran)")
  return()
endif()
enable_language(Fortran)

set(SEED_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fortran)

# The listing relies on static storage (SAVE semantics, DATA-initialised locals such as INVPLF's
# warm start and JACKDRVR's braking state): -fno-automatic. -std=legacy accepts the F77 idioms
# (arithmetic IF, shared DO terminations, DATA among executable statements). Fixed -O2, whatever
# the build type, so the reference and the peer timings are those of "gfortran -O2". -w: the
# listing's implicit REAL->INTEGER DATA of the dead adaptive-algorithm constants and its
# unused variables would otherwise warn; mcc_warnings is deliberately not applied here.
set(SEED_FFLAGS -O2 -std=legacy -fno-automatic -w)

set(SEED_ROUTINES
    gainopt3 gainopt4 integ3 integ4 invplf jackdrvr liba newopt4 nfilr nfilx nfily nfilz ofil3
    resetc2 simq state4 vmult washopt3 winit2 winit4 wtrim3)
set(SEED_SOURCES)
foreach(r IN LISTS SEED_ROUTINES)
  list(APPEND SEED_SOURCES ${SEED_DIR}/${r}.f)
endforeach()

function(mcc_seed_library name)
  cmake_parse_arguments(L "" "" "SOURCES;OPTIONS" ${ARGN})
  add_library(${name} STATIC ${L_SOURCES})
  target_include_directories(${name} PRIVATE ${SEED_DIR})
  target_compile_options(${name} PRIVATE ${SEED_FFLAGS} ${L_OPTIONS})
  # The listing is plain FORTRAN 77: no C preprocessor over it (its '//' and quotes are text).
  set_target_properties(${name} PROPERTIES Fortran_PREPROCESS OFF)
endfunction()

# 1. The listing as printed: 3 excitatory-vector presentations per step (DO L=1,3).
mcc_seed_library(mcc_seed_listing SOURCES ${SEED_SOURCES})

# 2. "All presentations": the same sources with the presentation loop of each NFIL* widened to
#    the channel's n (NFILX/NFILY 11, NFILZ 6, NFILR 5), generated at configure time by a plain
#    text replacement of `DO L=1,3` (the only change).
set(SEED_ALL_SOURCES)
foreach(r IN LISTS SEED_ROUTINES)
  set(src ${SEED_DIR}/${r}.f)
  if(r MATCHES "^nfil(x|y|z|r)$")
    set(n_x 11)
    set(n_y 11)
    set(n_z 6)
    set(n_r 5)
    set(n ${n_${CMAKE_MATCH_1}})
    file(READ ${src} text)
    string(REPLACE "DO L=1,3" "DO L=1,${n}" text_all "${text}")
    if(text_all STREQUAL text)
      message(FATAL_ERROR "golden: 'DO L=1,3' not found in ${src}")
    endif()
    set(out ${CMAKE_CURRENT_BINARY_DIR}/all/${r}.f)
    file(WRITE ${out}.tmp "${text_all}")
    configure_file(${out}.tmp ${out} COPYONLY)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${src})
    list(APPEND SEED_ALL_SOURCES ${out})
  else()
    list(APPEND SEED_ALL_SOURCES ${src})
  endif()
endforeach()
mcc_seed_library(mcc_seed_listing_all SOURCES ${SEED_ALL_SOURCES})

# 3. The same listing in double precision (-fdefault-real-8): not a reference, a yardstick.
#    |single - double| measures the rounding floor that the tolerances are built on.
mcc_seed_library(mcc_seed_listing_dp SOURCES ${SEED_SOURCES} OPTIONS -fdefault-real-8
                 -fdefault-double-8)
mcc_seed_library(mcc_seed_listing_all_dp SOURCES ${SEED_ALL_SOURCES} OPTIONS -fdefault-real-8
                 -fdefault-double-8)

function(mcc_seed_replay name lib)
  cmake_parse_arguments(E "" "" "OPTIONS" ${ARGN})
  add_executable(${name} ${SEED_DIR}/seedreplay.f)
  target_include_directories(${name} PRIVATE ${SEED_DIR})
  target_compile_options(${name} PRIVATE ${SEED_FFLAGS} ${E_OPTIONS})
  target_link_libraries(${name} PRIVATE ${lib})
  set_target_properties(${name} PROPERTIES LINKER_LANGUAGE Fortran Fortran_PREPROCESS OFF)
endfunction()

mcc_seed_replay(seed-replay mcc_seed_listing)
mcc_seed_replay(seed-replay-all mcc_seed_listing_all)
mcc_seed_replay(seed-replay-dp mcc_seed_listing_dp OPTIONS -fdefault-real-8 -fdefault-double-8)
mcc_seed_replay(seed-replay-all-dp mcc_seed_listing_all_dp OPTIONS -fdefault-real-8
                -fdefault-double-8)

# Structural checks of the transcription (run by golden.seed.self_checks).
add_executable(seed-check ${SEED_DIR}/seedcheck.f)
target_include_directories(seed-check PRIVATE ${SEED_DIR})
target_compile_options(seed-check PRIVATE ${SEED_FFLAGS})
set_target_properties(seed-check PROPERTIES Fortran_PREPROCESS OFF)
target_link_libraries(seed-check PRIVATE mcc_seed_listing)

# Peer timings of the listing (docs/golden.md "Peer timings"); not a test.
add_executable(seed-timing ${SEED_DIR}/seedtiming.f)
target_include_directories(seed-timing PRIVATE ${SEED_DIR})
target_compile_options(seed-timing PRIVATE ${SEED_FFLAGS})
set_target_properties(seed-timing PROPERTIES Fortran_PREPROCESS OFF)
target_link_libraries(seed-timing PRIVATE mcc_seed_listing)
add_executable(seed-timing-all ${SEED_DIR}/seedtiming.f)
target_include_directories(seed-timing-all PRIVATE ${SEED_DIR})
target_compile_options(seed-timing-all PRIVATE ${SEED_FFLAGS})
set_target_properties(seed-timing-all PROPERTIES Fortran_PREPROCESS OFF)
target_link_libraries(seed-timing-all PRIVATE mcc_seed_listing_all)

# Host-side helpers (C++).
add_executable(golden-compare golden_compare.cpp)
target_link_libraries(golden-compare PRIVATE mcc_warnings)
add_executable(golden-maneuvers golden_maneuvers.cpp)
target_link_libraries(golden-maneuvers PRIVATE mcc_warnings)

# ---- tests (label golden) ----
set(GOLDEN_RUN ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.cmake)
set(GOLDEN_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
if(TARGET mcc-replay)
  set(GOLDEN_CPP $<TARGET_FILE:mcc-replay>)
else()
  set(GOLDEN_CPP "")
endif()

# Maneuvers: the replay tool's built-in ones (issue 2/3 names) and golden-maneuvers' own. A
# built-in name the replay tool does not (yet) list is reported as skipped.
set(GOLDEN_BUILTIN rest pitch-doublet surge-step takeoff landing-turbulence aggressive-liftoff)
set(GOLDEN_OWN pitch-doublet surge-step takeoff-roll lateral-mix)
set(GOLDEN_ALL_BUILTIN pitch-doublet takeoff landing-turbulence)

function(mcc_golden_test name)
  cmake_parse_arguments(G "" "ALGO;SOURCE;MANEUVER;SEED;SEED_DP;RESET_TAIL_S;TOL" "" ${ARGN})
  set(tail)
  if(G_RESET_TAIL_S)
    list(APPEND tail -DRESET_TAIL_S=${G_RESET_TAIL_S})
  endif()
  if(G_TOL)
    list(APPEND tail "-DTOL=${G_TOL}")
  endif()
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DALGO=${G_ALGO} -DSOURCE=${G_SOURCE} ${tail}
                   -DMANEUVER=${G_MANEUVER} -DSEED=${G_SEED} -DSEED_DP=${G_SEED_DP}
                   -DCPP=${GOLDEN_CPP}
                   -DGEN=$<TARGET_FILE:golden-maneuvers> -DCOMPARE=$<TARGET_FILE:golden-compare>
                   -DWORK=${GOLDEN_WORK}/${name} -P ${GOLDEN_RUN})
  set_tests_properties(${name} PROPERTIES LABELS golden SKIP_REGULAR_EXPRESSION "GOLDEN-SKIP:"
                                          TIMEOUT 300)
endfunction()

foreach(algo optimal nonlinear)
  foreach(m IN LISTS GOLDEN_OWN)
    mcc_golden_test(golden.${algo}.own.${m} ALGO ${algo} SOURCE own MANEUVER ${m}
                    SEED $<TARGET_FILE:seed-replay> SEED_DP $<TARGET_FILE:seed-replay-dp>)
  endforeach()
  foreach(m IN LISTS GOLDEN_BUILTIN)
    mcc_golden_test(golden.${algo}.builtin.${m} ALGO ${algo} SOURCE builtin MANEUVER ${m}
                    SEED $<TARGET_FILE:seed-replay> SEED_DP $<TARGET_FILE:seed-replay-dp>)
  endforeach()
endforeach()
# RESETC2's braked branch: the optimal algorithm ends aggressive-liftoff braked on langley-vms
# (FLAG2 = 1); 20 s of RESET follow, which start from the INVPLF pose and clear the limiter.
# From the first RESET step X..PSI = SSI, BETAS (the INVPLF pose) and RESETC2's drive to
# neutral starts from them, so the desired states carry the pose group's ABS (2e-5: INVPLF's
# stopping rule) instead of 1e-7; measured 2.5e-5 m (x), 4.0e-5 m (z, inside its floor term),
# 7.7e-6 rad (theta) on that step, equal to the sx, sz, stheta differences of the step before.
mcc_golden_test(golden.optimal.builtin.aggressive-liftoff-reset ALGO optimal SOURCE builtin
                MANEUVER aggressive-liftoff RESET_TAIL_S 20
                TOL "pos=2e-5,2e-6|att=2e-5,2e-6|vel=2e-5,2e-6|rate=2e-5,2e-6"
                SEED $<TARGET_FILE:seed-replay> SEED_DP $<TARGET_FILE:seed-replay-dp>)
# All presentations per step (nonlinear only).
foreach(m IN LISTS GOLDEN_OWN)
  mcc_golden_test(golden.nonlinear_all.own.${m} ALGO nonlinear_all SOURCE own MANEUVER ${m}
                  SEED $<TARGET_FILE:seed-replay-all>
                  SEED_DP $<TARGET_FILE:seed-replay-all-dp>)
endforeach()
foreach(m IN LISTS GOLDEN_ALL_BUILTIN)
  mcc_golden_test(golden.nonlinear_all.builtin.${m} ALGO nonlinear_all SOURCE builtin
                  MANEUVER ${m} SEED $<TARGET_FILE:seed-replay-all>
                  SEED_DP $<TARGET_FILE:seed-replay-all-dp>)
endforeach()

# The comparator can fail: mutants of the listing (one deliberate slip each, generated at
# configure time by a text replacement) must be rejected against the reference. Each needs its
# own library and seed-replay; see docs/golden.md "What the comparison catches".
#   sign     K3Z's PZ(5,6) term with the wrong sign (STATE4), nonlinear, takeoff-roll
#   erratum  OFIL3 block C2's R2N6 back to the printed P2N6 in E1 (sign of 0.0008), optimal,
#            lateral-mix
#   digit    P1N3 56.8102 -> 56.8120 (3e-5 relative, WINIT2), optimal, pitch-doublet
set(GOLDEN_MUTANTS sign erratum digit)
set(mut_sign_file state4)
set(mut_sign_old "K3Z=BVZ(1)*PZ(1,6)+BVZ(2)*PZ(2,6)+PZ(5,6)")
set(mut_sign_new "K3Z=BVZ(1)*PZ(1,6)+BVZ(2)*PZ(2,6)-PZ(5,6)")
set(mut_sign_algo nonlinear)
set(mut_sign_maneuver takeoff-roll)
set(mut_erratum_file ofil3)
set(mut_erratum_old "(R2N2-R1D2*R2N6)*A2NO(2)")
set(mut_erratum_new "(R2N2-R1D2*P2N6)*A2NO(2)")
set(mut_erratum_algo optimal)
set(mut_erratum_maneuver lateral-mix)
set(mut_digit_file winit2)
set(mut_digit_old "56.8102,   43.5210")
set(mut_digit_new "56.8120,   43.5210")
set(mut_digit_algo optimal)
set(mut_digit_maneuver pitch-doublet)
foreach(mut IN LISTS GOLDEN_MUTANTS)
  set(mut_sources)
  foreach(r IN LISTS SEED_ROUTINES)
    if(r STREQUAL mut_${mut}_file)
      file(READ ${SEED_DIR}/${r}.f text)
      string(FIND "${text}" "${mut_${mut}_old}" at)
      if(at LESS 0)
        message(FATAL_ERROR "golden: mutant ${mut}: '${mut_${mut}_old}' not in ${r}.f")
      endif()
      string(REPLACE "${mut_${mut}_old}" "${mut_${mut}_new}" text "${text}")
      set(out ${CMAKE_CURRENT_BINARY_DIR}/mutant_${mut}/${r}.f)
      file(WRITE ${out}.tmp "${text}")
      configure_file(${out}.tmp ${out} COPYONLY)
      list(APPEND mut_sources ${out})
    else()
      list(APPEND mut_sources ${SEED_DIR}/${r}.f)
    endif()
  endforeach()
  mcc_seed_library(mcc_seed_mutant_${mut} SOURCES ${mut_sources})
  mcc_seed_replay(seed-replay-mutant-${mut} mcc_seed_mutant_${mut})
  add_test(NAME golden.comparator.rejects_${mut}
           COMMAND ${CMAKE_COMMAND} -DALGO=${mut_${mut}_algo} -DMANEUVER=${mut_${mut}_maneuver}
                   -DSEED=$<TARGET_FILE:seed-replay> -DSEED_DP=$<TARGET_FILE:seed-replay-dp>
                   -DMUTANT=$<TARGET_FILE:seed-replay-mutant-${mut}>
                   -DGEN=$<TARGET_FILE:golden-maneuvers> -DCOMPARE=$<TARGET_FILE:golden-compare>
                   -DWORK=${GOLDEN_WORK}/mutant_${mut} -P
                   ${CMAKE_CURRENT_SOURCE_DIR}/run_mutant.cmake)
  set_tests_properties(golden.comparator.rejects_${mut} PROPERTIES LABELS golden TIMEOUT 120)
endforeach()

# The reference itself: its errata-free transcription reproduces the listing's structure
# (checks that need no C++ side; see run_seed_checks.cmake).
add_test(NAME golden.seed.self_checks
         COMMAND ${CMAKE_COMMAND} -DSEED=$<TARGET_FILE:seed-replay>
                 -DSEED_DP=$<TARGET_FILE:seed-replay-dp> -DCHECK=$<TARGET_FILE:seed-check>
                 -DGEN=$<TARGET_FILE:golden-maneuvers>
                 -DCOMPARE=$<TARGET_FILE:golden-compare> -DWORK=${GOLDEN_WORK}/self_checks -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/run_seed_checks.cmake)
set_tests_properties(golden.seed.self_checks PROPERTIES LABELS golden TIMEOUT 300)
