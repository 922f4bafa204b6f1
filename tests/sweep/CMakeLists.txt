# The sweep's bookkeeping (mk/pipeline.mk, tools/sweep/) on stub stages.
add_test(NAME sweep_bookkeeping_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_bookkeeping_test.sh)
set_tests_properties(sweep_bookkeeping_test PROPERTIES LABELS "unit;sweep" TIMEOUT 300
  ENVIRONMENT "HV_PYTHON=${HV_PYTHON};HV_SOURCE_ROOT=${HV_SOURCE_ROOT}")
# The Slurm submission, FSI leg and status tools on stand-ins for sbatch/squeue/scontrol/sacct.
add_test(NAME slurm_tools_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_tools_test.sh)
set_tests_properties(slurm_tools_test PROPERTIES LABELS "unit;sweep" TIMEOUT 300
  ENVIRONMENT "HV_PYTHON=${HV_PYTHON};HV_SOURCE_ROOT=${HV_SOURCE_ROOT}")
# results/<res>/ over collections from several sittings (tools/sweep/collect_results.py).
add_test(NAME collect_results_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/collect_results_test.sh)
set_tests_properties(collect_results_test PROPERTIES LABELS "unit;sweep" TIMEOUT 60
  ENVIRONMENT "HV_PYTHON=${HV_PYTHON};HV_SOURCE_ROOT=${HV_SOURCE_ROOT}")
