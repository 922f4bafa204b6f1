# hv_fsirun: the fluid solver (fsirun/*.cc), the immersed-boundary method (fsirun/ib/*.cc) and
# the aortic case (fsirun/aortic/*.cc), globbed so files added by any of the three join; the
# executable `fsirun` is main.cc alone.
file(GLOB HV_FSIRUN_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/ib/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/aortic/*.cc)
list(FILTER HV_FSIRUN_SOURCES EXCLUDE REGEX ".*/fsirun/main\\.cc$")
add_library(hv_fsirun STATIC ${HV_FSIRUN_SOURCES})
target_include_directories(hv_fsirun PUBLIC ${HV_SOURCE_ROOT})
target_link_libraries(hv_fsirun PUBLIC hv_common hv_fftw Eigen3::Eigen OpenMP::OpenMP_CXX)

add_executable(fsirun ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
target_link_libraries(fsirun PRIVATE hv_fsirun CLI11::CLI11)
