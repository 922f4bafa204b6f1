# valvemetrics: the paper's metrics of one run directory (fsi-spec.md §5).
#   hv_valvemetrics_core  numerics and readers (series.csv, VTK XML, plane slices, CGAL alpha
#                         shape, leaflet morphology); needs no hv_common implementation
#   hv_valvemetrics       the run-directory driver: config, run_info.yaml, manifest, metrics.yaml
#   valvemetrics          the executable (main.cc)
add_library(hv_valvemetrics_core STATIC
  series_csv.cc flow_volumes.cc frame_windows.cc vtk_reader.cc lumen_plane_slice.cc
  orifice_area.cc leaflet_morphology.cc)
target_include_directories(hv_valvemetrics_core PUBLIC ${HV_SOURCE_ROOT})
target_link_libraries(hv_valvemetrics_core PUBLIC Eigen3::Eigen CGAL::CGAL ZLIB::ZLIB)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/run_metrics.cc)
  add_library(hv_valvemetrics STATIC metrics_config.cc run_info.cc run_metrics.cc metrics_yaml.cc)
  target_link_libraries(hv_valvemetrics PUBLIC hv_valvemetrics_core hv_common)
  add_executable(valvemetrics main.cc)
  target_link_libraries(valvemetrics PRIVATE hv_valvemetrics CLI11::CLI11)
endif()
