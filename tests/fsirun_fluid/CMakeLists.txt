# Fluid-solver tests (issue 5): known answers from validation.md.
set(HV_FLUID_TEST_LIBS hv_fsirun)
hv_add_gtest(fsirun_fluid_pressure SOURCES pressure_transform_test.cc LIBS ${HV_FLUID_TEST_LIBS} LABELS unit TIMEOUT 120)
hv_add_gtest(fsirun_fluid_divergence SOURCES divergence_test.cc LIBS ${HV_FLUID_TEST_LIBS} LABELS unit TIMEOUT 120)
hv_add_gtest(fsirun_fluid_taylor_green SOURCES taylor_green_test.cc LIBS ${HV_FLUID_TEST_LIBS} LABELS unit TIMEOUT 300)
hv_add_gtest(fsirun_fluid_taylor_green_fine SOURCES taylor_green_fine_test.cc LIBS ${HV_FLUID_TEST_LIBS} LABELS slow TIMEOUT 1200)
hv_add_gtest(fsirun_fluid_manufactured SOURCES manufactured_test.cc LIBS ${HV_FLUID_TEST_LIBS} LABELS unit TIMEOUT 300)
hv_add_gtest(fsirun_fluid_manufactured_fine SOURCES manufactured_fine_test.cc LIBS ${HV_FLUID_TEST_LIBS} LABELS slow TIMEOUT 1200)
