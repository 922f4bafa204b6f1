# aortagen: idealized aortic root + ascending aorta (STL through assimp, rings, vessel.yaml).
# The geometry is a small library so tests/aortagen can check it; the STL writer and the
# vessel.yaml writer are in hv_common (common/surface_mesh.h, common/vessel_manifest.h).
add_library(hv_aortagen STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/aorta_geometry.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/vessel_manifest_writer.cc)
target_include_directories(hv_aortagen PUBLIC ${HV_SOURCE_ROOT})
target_link_libraries(hv_aortagen PUBLIC hv_common ${HV_ASSIMP_TARGET} Eigen3::Eigen)

add_executable(aortagen ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
target_link_libraries(aortagen PRIVATE hv_aortagen CLI11::CLI11)
