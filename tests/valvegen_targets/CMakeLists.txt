# Design-to-targets tests (issue 8; prefix valvegen_targets_). Ipopt is linked here as well as in
# hv_valvegen (the outer solve's objects need it).
set(HV_TARGETS_LIBS hv_valvegen PkgConfig::IPOPT)
hv_add_gtest(valvegen_targets_schema SOURCES schema_test.cc LIBS ${HV_TARGETS_LIBS} LABELS unit valvegen)
hv_add_gtest(valvegen_targets_recovery SOURCES recovery_test.cc LIBS ${HV_TARGETS_LIBS} LABELS unit valvegen)
# The eight target files at N = 96 (default set) and N = 384 (slow).
hv_add_gtest(valvegen_targets_files SOURCES files_test.cc LIBS ${HV_TARGETS_LIBS} LABELS unit valvegen)
hv_add_gtest(valvegen_targets_files_384 SOURCES files_test.cc LIBS ${HV_TARGETS_LIBS} LABELS slow valvegen
  TIMEOUT 3600)
target_compile_definitions(valvegen_targets_files_384 PRIVATE HV_TARGETS_N=384)
if(TARGET valvegen)
  hv_add_gtest(valvegen_targets_unreachable SOURCES unreachable_test.cc LIBS ${HV_TARGETS_LIBS}
    LABELS unit valvegen)
  target_compile_definitions(valvegen_targets_unreachable PRIVATE VALVEGEN_EXE="$<TARGET_FILE:valvegen>")
  add_dependencies(valvegen_targets_unreachable valvegen)
endif()
