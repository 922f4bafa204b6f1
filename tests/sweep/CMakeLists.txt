# The sweep's bookkeeping (mk/pipeline.mk, tools/sweep/) on stub stages.
add_test(NAME sweep_bookkeeping_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_bookkeeping_test.sh)
set_tests_properties(sweep_bookkeeping_test PROPERTIES LABELS "unit;sweep" TIMEOUT 300
  ENVIRONMENT "HV_PYTHON=${HV_PYTHON};HV_SOURCE_ROOT=${HV_SOURCE_ROOT}")
