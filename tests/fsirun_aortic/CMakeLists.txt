# Tests of the aortic-case building blocks (fsirun/aortic/). hv_fsirun globs fsirun/aortic/*.cc;
# where it does not exist (a configure of only common/ + the aortic parts), the same sources
# are compiled into hv_fsirun_aortic here.
if(TARGET hv_fsirun)
  set(HV_AORTIC_LIB hv_fsirun)
  # fsirun/aortic/vessel.cc reads surfaces through assimp (common/surface_mesh.h);
  # fsirun/CMakeLists.txt (not ours) does not link it, so add it to hv_fsirun here.
  # side_of_mesh_mask.cc uses CGAL (header-only plus gmp/mpfr).
  target_link_libraries(hv_fsirun PUBLIC ${HV_ASSIMP_TARGET} CGAL::CGAL)
else()
  file(GLOB HV_AORTIC_SOURCES CONFIGURE_DEPENDS ${HV_SOURCE_ROOT}/fsirun/aortic/*.cc)
  add_library(hv_fsirun_aortic STATIC ${HV_AORTIC_SOURCES})
  target_include_directories(hv_fsirun_aortic PUBLIC ${HV_SOURCE_ROOT})
  target_link_libraries(hv_fsirun_aortic PUBLIC hv_common hv_fftw ${HV_ASSIMP_TARGET} CGAL::CGAL
    Eigen3::Eigen OpenMP::OpenMP_CXX)
  set(HV_AORTIC_LIB hv_fsirun_aortic)
endif()

file(GLOB hv_aortic_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
if(NOT TARGET hv_fsirun)
  # needs the fluid solver
  list(FILTER hv_aortic_tests EXCLUDE REGEX ".*/damped_wall_leak_test\\.cc$")
endif()
foreach(src ${hv_aortic_tests})
  get_filename_component(stem ${src} NAME_WE)
  hv_add_gtest(fsirun_aortic_${stem} SOURCES ${src} LIBS ${HV_AORTIC_LIB} LABELS unit fsirun_aortic)
  target_compile_definitions(fsirun_aortic_${stem} PRIVATE HV_SOURCE_ROOT_FALLBACK="${HV_SOURCE_ROOT}")
endforeach()
# The leak measurement runs the fluid solver 7 times (about 12 s on one core); it is in the
# default set: it is the check that a damped (penalized) wall holds pressure.
