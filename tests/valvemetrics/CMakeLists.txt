# valvemetrics_*: synthetic inputs with known answers (fsi-spec.md §5, validation.md).
hv_add_gtest(valvemetrics_core_test
  SOURCES flow_volumes_test.cc lumen_plane_slice_test.cc orifice_area_test.cc
          leaflet_morphology_test.cc vtk_reader_test.cc
  LIBS hv_valvemetrics_core LABELS unit valvemetrics)

if(TARGET valvemetrics)
  hv_add_gtest(valvemetrics_cli_test
    SOURCES valvemetrics_cli_test.cc synthetic_run.cc vtk_contract_test.cc
    LIBS hv_valvemetrics_core hv_common LABELS unit valvemetrics TIMEOUT 300)
  add_dependencies(valvemetrics_cli_test valvemetrics)
endif()

if(TARGET hv_valvemetrics)
  hv_add_gtest(valvemetrics_report_test
    SOURCES report_test.cc
    LIBS hv_valvemetrics LABELS unit valvemetrics TIMEOUT 300)
endif()

# The Makefile pipeline (mk/pipeline.mk) with stub stage executables: rules, demo target,
# no recomputation when nothing changed.
add_test(NAME valvemetrics_pipeline_make_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline_make_test.sh)
set_tests_properties(valvemetrics_pipeline_make_test PROPERTIES LABELS "unit;valvemetrics" TIMEOUT 300
  ENVIRONMENT "HV_PYTHON=${HV_PYTHON};HV_SOURCE_ROOT=${HV_SOURCE_ROOT};HV_BINARY_ROOT=${CMAKE_BINARY_DIR}")

# Against the real generator's output (needs the valvegen executable of this build). Labelled slow
# (out of `make test`) because it depends on another stage's executable, not on its speed.
if(TARGET valvegen)
  hv_add_gtest(valvemetrics_generated_valve_test
    SOURCES generated_valve_test.cc
    LIBS hv_valvemetrics_core hv_common LABELS slow valvemetrics integration TIMEOUT 300)
  add_dependencies(valvemetrics_generated_valve_test valvegen)
endif()
