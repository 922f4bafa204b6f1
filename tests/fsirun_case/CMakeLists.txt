# End-to-end tests of the aortic run (fsirun/aortic_run.cc): restart bit-identity, SIGKILL
# resume, damaged checkpoints refused, run guards. They run the fsirun executable on a tiny
# aortic case (16 x 16 x 32 cells, the straight vessel made by aortagen into a temp folder).
if(TARGET fsirun AND TARGET aortagen)
  hv_add_gtest(fsirun_case_restart_test SOURCES restart_test.cc LIBS hv_fsirun LABELS unit fsirun_case TIMEOUT 300)
  add_dependencies(fsirun_case_restart_test fsirun aortagen)
  hv_add_gtest(fsirun_case_guards_test SOURCES guards_test.cc LIBS hv_fsirun LABELS unit fsirun_case TIMEOUT 300)
  add_dependencies(fsirun_case_guards_test fsirun aortagen)
  hv_add_gtest(fsirun_case_run_folder_test SOURCES run_folder_test.cc LIBS hv_fsirun LABELS unit fsirun_case TIMEOUT 300)
  add_dependencies(fsirun_case_run_folder_test fsirun aortagen)
endif()
