# aortagen: geometry checks (library) and the command line (exit codes, nothing written).
if(TARGET hv_aortagen)
  hv_add_gtest(aortagen_geometry SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/aorta_geometry_test.cc
    LIBS hv_aortagen LABELS unit aortagen)
  hv_add_gtest(aortagen_cli SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/aortagen_cli_test.cc
    LIBS hv_aortagen LABELS unit aortagen)
  target_compile_definitions(aortagen_cli PRIVATE AORTAGEN_EXE="$<TARGET_FILE:aortagen>")
  add_dependencies(aortagen_cli aortagen)
endif()
