# Test support shared by the suites.
add_library(mcc_test_alloc_counter STATIC support/alloc_counter.cpp)
target_include_directories(mcc_test_alloc_counter PUBLIC support)
target_link_libraries(mcc_test_alloc_counter PRIVATE mcc_warnings)

# mcc_add_gtest(NAME SOURCES... [LABELS l...] [LIBS lib...])
function(mcc_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LABELS;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE mcc_algo mcc_warnings GTest::gtest GTest::gtest_main ${T_LIBS})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(algo)
