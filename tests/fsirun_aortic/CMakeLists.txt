# Tests of the aortic-case building blocks (fsirun/aortic/). They link hv_fsirun_aortic, a
# library of fsirun/aortic/*.cc alone, so they build and run while the fluid solver and the
# IB step in hv_fsirun are still in progress. The same sources are globbed into hv_fsirun.
file(GLOB HV_AORTIC_SOURCES CONFIGURE_DEPENDS ${HV_SOURCE_ROOT}/fsirun/aortic/*.cc)
add_library(hv_fsirun_aortic STATIC ${HV_AORTIC_SOURCES})
target_include_directories(hv_fsirun_aortic PUBLIC ${HV_SOURCE_ROOT})
target_link_libraries(hv_fsirun_aortic PUBLIC hv_common hv_fftw ${HV_ASSIMP_TARGET}
  Eigen3::Eigen OpenMP::OpenMP_CXX)
# fsirun/aortic/vessel.cc reads surfaces through assimp; hv_fsirun (fsirun/CMakeLists.txt,
# not ours) does not link it yet, so add it here until it does.
if(TARGET hv_fsirun)
  target_link_libraries(hv_fsirun PUBLIC ${HV_ASSIMP_TARGET})
endif()

file(GLOB hv_aortic_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${hv_aortic_tests})
  get_filename_component(stem ${src} NAME_WE)
  hv_add_gtest(fsirun_aortic_${stem} SOURCES ${src} LIBS hv_fsirun_aortic LABELS unit fsirun_aortic)
  target_compile_definitions(fsirun_aortic_${stem} PRIVATE HV_SOURCE_ROOT_FALLBACK="${HV_SOURCE_ROOT}")
endforeach()
