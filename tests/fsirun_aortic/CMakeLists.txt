# Tests of the aortic-case building blocks (fsirun/aortic/).
set(HV_AORTIC_LIB hv_fsirun)
file(GLOB hv_aortic_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${hv_aortic_tests})
  get_filename_component(stem ${src} NAME_WE)
  hv_add_gtest(fsirun_aortic_${stem} SOURCES ${src} LIBS ${HV_AORTIC_LIB} LABELS unit fsirun_aortic)
  target_compile_definitions(fsirun_aortic_${stem} PRIVATE HV_SOURCE_ROOT_FALLBACK="${HV_SOURCE_ROOT}")
endforeach()
# The leak measurement runs the fluid solver 7 times (about 12 s on one core); it is in the
# default set: it is the check that a damped (penalized) wall holds pressure.
