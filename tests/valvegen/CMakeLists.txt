# valvegen tests (prefix valvegen_). Unit tests run in `make test`; label slow for N = 384.
hv_add_gtest(valvegen_jacobian SOURCES jacobian_test.cc LIBS hv_valvegen LABELS unit valvegen)
hv_add_gtest(valvegen_loaded_solve SOURCES loaded_solve_test.cc LIBS hv_valvegen LABELS unit valvegen)
hv_add_gtest(valvegen_ceres SOURCES solver_compare_test.cc LIBS hv_valvegen LABELS unit valvegen)
hv_add_gtest(valvegen_continuation SOURCES continuation_test.cc LIBS hv_valvegen LABELS unit valvegen)
hv_add_gtest(valvegen_free_edge SOURCES free_edge_test.cc LIBS hv_valvegen LABELS unit valvegen)
hv_add_gtest(valvegen_cli SOURCES cli_test.cc LIBS hv_valvegen LABELS unit valvegen)
target_compile_definitions(valvegen_cli PRIVATE VALVEGEN_EXE="$<TARGET_FILE:valvegen>"
  SOURCE_ROOT_FALLBACK="${HV_SOURCE_ROOT}")
add_dependencies(valvegen_cli valvegen)
hv_add_gtest(valvegen_output SOURCES output_test.cc LIBS hv_valvegen ${HV_ASSIMP_TARGET} LABELS unit valvegen)
target_compile_definitions(valvegen_output PRIVATE VALVEGEN_EXE="$<TARGET_FILE:valvegen>"
  SOURCE_ROOT_FALLBACK="${HV_SOURCE_ROOT}")
add_dependencies(valvegen_output valvegen)
hv_add_gtest(valvegen_paper_table SOURCES paper_table_test.cc LIBS hv_valvegen LABELS slow valvegen TIMEOUT 1800)

# `make bench` runs it (tools/run-benchmarks.sh runs every bench_* executable).
hv_add_benchmark(bench_valvegen_loaded SOURCES bench_loaded_solve.cc LIBS hv_valvegen)

# Ceres vs Newton wall time of the loaded solve in alternating pairs (not a test; see its header).
add_executable(valvegen_loaded_timing loaded_solver_timing.cc)
target_link_libraries(valvegen_loaded_timing PRIVATE hv_valvegen CLI11::CLI11)
target_include_directories(valvegen_loaded_timing PRIVATE ${HV_SOURCE_ROOT})
target_compile_definitions(valvegen_loaded_timing PRIVATE SOURCE_ROOT="${HV_SOURCE_ROOT}")

# Every params/valves case gives the same valve with Ceres (the default) and with Newton: vertices
# to 1e-9 cm, the summary to its printed digits (38 valvegen runs at N = 96).
add_test(NAME valvegen_same_valve
  COMMAND ${HV_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/same_valve_check.py $<TARGET_FILE:valvegen>)
set_tests_properties(valvegen_same_valve PROPERTIES LABELS "slow;valvegen" TIMEOUT 1800
  ENVIRONMENT "OMP_NUM_THREADS=1")
