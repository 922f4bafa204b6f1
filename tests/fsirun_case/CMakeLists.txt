# End-to-end tests of the aortic run (fsirun/run/fsi_run.h): restart bit-identity, SIGKILL
# resume, damaged checkpoints refused, run guards. They run the fsirun executable on a tiny
# aortic case (16 x 16 x 32 cells, the straight vessel made by aortagen into a temp folder).
if(TARGET fsirun AND TARGET aortagen AND TARGET valvegen)
  hv_add_gtest(fsirun_case_restart_test SOURCES restart_test.cc LIBS hv_fsirun LABELS unit fsirun_case TIMEOUT 300)
  add_dependencies(fsirun_case_restart_test fsirun aortagen)
  hv_add_gtest(fsirun_case_guards_test SOURCES guards_test.cc LIBS hv_fsirun LABELS unit fsirun_case TIMEOUT 300)
  add_dependencies(fsirun_case_guards_test fsirun aortagen)
  hv_add_gtest(fsirun_case_run_folder_test SOURCES run_folder_test.cc LIBS hv_fsirun LABELS unit fsirun_case TIMEOUT 300)
  add_dependencies(fsirun_case_run_folder_test fsirun aortagen)
  hv_add_gtest(fsirun_case_random_kill_test SOURCES random_kill_test.cc LIBS hv_fsirun LABELS unit fsirun_case TIMEOUT 600)
  add_dependencies(fsirun_case_random_kill_test fsirun aortagen)
  # The longest valve closes on the demo grid (about 2 minutes on two cores).
  hv_add_gtest(fsirun_case_valve_closure_test SOURCES valve_closure_test.cc LIBS hv_fsirun LABELS unit fsirun_case TIMEOUT 900)
  add_dependencies(fsirun_case_valve_closure_test fsirun aortagen valvegen)
  # 1.1d and 1.57d through one demo cycle against recorded metrics (about 6 minutes): slow.
  hv_add_gtest(fsirun_case_valve_regression_test SOURCES valve_regression_test.cc LIBS hv_fsirun LABELS slow fsirun_case TIMEOUT 1800)
  add_dependencies(fsirun_case_valve_regression_test fsirun aortagen valvegen valvemetrics)
endif()
# fsirun --export-ibamr (fsirun/run/ibamr_export.h): the deck read back key by key.
if(TARGET fsirun AND TARGET aortagen)
  hv_add_gtest(fsirun_case_ibamr_export_test SOURCES ibamr_export_test.cc LIBS hv_fsirun LABELS unit fsirun_case TIMEOUT 300)
  add_dependencies(fsirun_case_ibamr_export_test fsirun aortagen)
endif()
# A box-only run writes its structures' frames; the enclosed volume of a closed sphere, read back
# from them, against resolution (32^3 and 64^3).
if(TARGET fsirun AND TARGET hv_valvemetrics_core)
  hv_add_gtest(fsirun_case_sphere_volume_test SOURCES sphere_volume_test.cc
               LIBS hv_fsirun hv_valvemetrics_core LABELS unit fsirun_case TIMEOUT 600)
  add_dependencies(fsirun_case_sphere_volume_test fsirun)
endif()
