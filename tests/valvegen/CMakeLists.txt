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

hv_add_benchmark(valvegen_bench_loaded SOURCES bench_loaded_solve.cc LIBS hv_valvegen)
