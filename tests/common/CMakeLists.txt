# Every tests/common/*_test.cc is one GoogleTest executable against hv_common.
file(GLOB hv_common_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${hv_common_tests})
  get_filename_component(stem ${src} NAME_WE)
  hv_add_gtest(common_${stem} SOURCES ${src} LIBS hv_common LABELS unit common)
endforeach()
