# hv_fsirun: the fluid solver (fsirun/fluid/), the immersed-boundary method (fsirun/ib/), the
# aortic case (fsirun/aortic/) and the run driver (fsirun/run/), globbed so files added to any
# of them join; the executable `fsirun` is main.cc alone.
file(GLOB HV_FSIRUN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fluid/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/ib/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/aortic/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/run/*.cc)
add_library(hv_fsirun STATIC ${HV_FSIRUN_SOURCES})
target_include_directories(hv_fsirun PUBLIC ${HV_SOURCE_ROOT})
# fsirun/aortic/: surfaces through assimp (common/surface_mesh.h), side-of-mesh mask through CGAL
target_link_libraries(hv_fsirun PUBLIC hv_common hv_fftw Eigen3::Eigen OpenMP::OpenMP_CXX
  ${HV_ASSIMP_TARGET} CGAL::CGAL)

add_executable(fsirun ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
target_link_libraries(fsirun PRIVATE hv_fsirun CLI11::CLI11)

# Floating-point options of the hot-loop files (their functions carry target clones picked at
# load time: AVX2 for the fluid rows, x86-64-v4 (AVX-512) and AVX2 for the IB transfer; for
# the fluid rows the AVX-512 clones measured slower; fluid/type4_transform.cc picks its AVX2 path at
# run time). -ffp-contract=off: no clone contracts to
# FMA, so every clone gives the default's numbers. fluid/viscous.cc, -fno-trapping-math: the damped
# faces' select (two divisions, one kept) becomes a vector blend; without it GCC keeps that
# row loop scalar. The values are unchanged (IEEE operations round the same; nothing reads
# floating-point exception flags).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/fluid/convection.cc
                            ${CMAKE_CURRENT_SOURCE_DIR}/fluid/type4_transform.cc ${CMAKE_CURRENT_SOURCE_DIR}/fluid/symmetric_packed.cc
                            PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
# ib/spread_interpolate.cc, -fno-math-errno: the IB_5 stencils' square roots become vsqrtpd
# (with errno GCC keeps each one scalar, with a test and a libm call for a negative
# argument); a square root rounds the same either way, and nothing reads errno.
# -fno-trapping-math: the batched floor() becomes one vrndscalepd instead of one per lane;
# floor is exact either way.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/ib/spread_interpolate.cc
                            PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno;-fno-trapping-math")
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/fluid/viscous.cc
                            PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-trapping-math")

# CGAL::CGAL (linked PUBLIC for fsirun/aortic/side_of_mesh_mask.cc, the one file that includes
# CGAL) adds -frounding-math to every source of hv_fsirun. It is for CGAL's interval
# arithmetic, which switches the rounding mode; nothing else here does. With it GCC keeps the
# square roots scalar (the IB_5 stencils: 8 vsqrtsd where one vsqrtpd does) and folds no
# inexact constant. The other sources are built with -fno-rounding-math: in the default
# rounding mode every operation rounds the same, so the numbers are unchanged.
set(hv_fsirun_default_rounding ${HV_FSIRUN_SOURCES})
list(FILTER hv_fsirun_default_rounding EXCLUDE REGEX ".*/fsirun/aortic/side_of_mesh_mask\\.cc$")
set_property(SOURCE ${hv_fsirun_default_rounding} APPEND PROPERTY COMPILE_OPTIONS "-fno-rounding-math")
