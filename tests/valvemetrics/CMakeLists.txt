# valvemetrics_*: synthetic inputs with known answers (fsi-spec.md §5, validation.md).
hv_add_gtest(valvemetrics_core_test
  SOURCES flow_volumes_test.cc lumen_plane_slice_test.cc orifice_area_test.cc
          leaflet_morphology_test.cc vtk_reader_test.cc
  LIBS hv_valvemetrics_core LABELS unit valvemetrics)
