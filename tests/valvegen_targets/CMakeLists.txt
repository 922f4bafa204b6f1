# Design-to-targets tests (issue 8; prefix valvegen_targets_). Ipopt is linked here because the
# outer solve's objects in hv_valvegen need it.
set(HV_TARGETS_LIBS hv_valvegen PkgConfig::IPOPT)
hv_add_gtest(valvegen_targets_schema SOURCES schema_test.cc LIBS ${HV_TARGETS_LIBS} LABELS unit valvegen)
hv_add_gtest(valvegen_targets_recovery SOURCES recovery_test.cc LIBS ${HV_TARGETS_LIBS} LABELS unit valvegen)
