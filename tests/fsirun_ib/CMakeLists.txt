# Immersed-boundary tests (fsirun/ib/). Until the fsirun library exists, the IB sources are
# compiled into a local library so the kernel/transfer/force tests need no fluid solver.
if(TARGET hv_fsirun)
  set(HV_IB_LIB hv_fsirun)
else()
  file(GLOB HV_IB_SOURCES CONFIGURE_DEPENDS ${HV_SOURCE_ROOT}/fsirun/ib/*.cc)
  add_library(hv_fsirun_ib_local STATIC ${HV_IB_SOURCES})
  target_include_directories(hv_fsirun_ib_local PUBLIC ${HV_SOURCE_ROOT})
  target_link_libraries(hv_fsirun_ib_local PUBLIC hv_common Eigen3::Eigen OpenMP::OpenMP_CXX)
  set(HV_IB_LIB hv_fsirun_ib_local)
endif()

hv_add_gtest(fsirun_ib_kernels SOURCES kernels_test.cc LIBS ${HV_IB_LIB} LABELS unit TIMEOUT 60)
hv_add_gtest(fsirun_ib_transfer SOURCES spread_interpolate_test.cc LIBS ${HV_IB_LIB} LABELS unit TIMEOUT 120)
hv_add_gtest(fsirun_ib_forces SOURCES lagrangian_forces_test.cc LIBS ${HV_IB_LIB} LABELS unit TIMEOUT 60)
hv_add_gtest(fsirun_ib_method SOURCES ib_method_test.cc LIBS ${HV_IB_LIB} LABELS unit TIMEOUT 120)

# Lagrangian cost per marker-step on the coarse workload (make bench).
hv_add_benchmark(bench_fsirun_ib SOURCES ib_benchmark.cc LIBS ${HV_IB_LIB} hv_common OpenMP::OpenMP_CXX)
hv_add_gtest(fsirun_ib_membrane SOURCES membrane_test.cc LIBS ${HV_IB_LIB} LABELS unit TIMEOUT 300)
# The finer ellipse pair (h = 1/32, 1/64), outside `make test`.
add_test(NAME fsirun_ib_membrane_slow COMMAND fsirun_ib_membrane --gtest_also_run_disabled_tests
         --gtest_filter=*DISABLED_*)
set_tests_properties(fsirun_ib_membrane_slow PROPERTIES LABELS slow TIMEOUT 1200
  ENVIRONMENT "OMP_NUM_THREADS=2")
