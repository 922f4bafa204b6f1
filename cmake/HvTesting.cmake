# hv_add_gtest(NAME SOURCES a.cc b.cc LIBS lib... [LABELS unit slow ...] [TIMEOUT s])
# One GoogleTest executable registered as one ctest test with the given labels.
# Label "slow" keeps a test out of `make test`.
function(hv_add_gtest name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${HV_SOURCE_ROOT})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "HV_PYTHON=${HV_PYTHON};HV_SOURCE_ROOT=${HV_SOURCE_ROOT};HV_BINARY_ROOT=${CMAKE_BINARY_DIR};OMP_NUM_THREADS=2")
endfunction()

# hv_add_benchmark(NAME SOURCES ... LIBS ...): a Google Benchmark executable, run by `make bench`.
function(hv_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${HV_SOURCE_ROOT})
  set_property(GLOBAL APPEND PROPERTY HV_BENCHMARKS ${name})
endfunction()
