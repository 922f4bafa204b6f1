# The sweep on a real single-node Slurm (Debian's slurm-wlm and munge, started by the test on
# loopback): requeue at the time limit, resume bit for bit, a failing case not requeued.
# About two minutes; RUN_SERIAL so the time-limit legs do not share the cores with other tests.
if(TARGET fsirun AND TARGET aortagen)
  add_test(NAME cluster_sweep_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster_sweep_test.sh)
  set_tests_properties(cluster_sweep_test PROPERTIES LABELS "cluster;sweep" TIMEOUT 600 RUN_SERIAL TRUE
    ENVIRONMENT "HV_PYTHON=${HV_PYTHON};HV_SOURCE_ROOT=${HV_SOURCE_ROOT};HV_BINARY_ROOT=${CMAKE_BINARY_DIR}")
endif()
