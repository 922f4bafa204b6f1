# hv_common: code both stages use (parameters, structure files, VTK output, atomic writes,
# logging/progress, geometry helpers, the vessel manifest and triangle surfaces through assimp).
file(GLOB HV_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
configure_file(version.cc.in ${CMAKE_CURRENT_BINARY_DIR}/version.cc @ONLY)
add_library(hv_common STATIC ${HV_COMMON_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/version.cc)
target_include_directories(hv_common PUBLIC ${HV_SOURCE_ROOT})
target_link_libraries(hv_common PUBLIC Eigen3::Eigen ${HV_YAML_TARGET} spdlog::spdlog fmt::fmt
  ${HV_ASSIMP_TARGET}
  OpenSSL::Crypto OpenMP::OpenMP_CXX ZLIB::ZLIB)
