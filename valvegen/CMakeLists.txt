# hv_valvegen: valve mesh, design/reference equilibria, free edge, IBAMR output (valvegen-spec.md).
# valvegen: the command-line generator.
file(GLOB HV_VALVEGEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM HV_VALVEGEN_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
add_library(hv_valvegen STATIC ${HV_VALVEGEN_SOURCES})
target_include_directories(hv_valvegen PUBLIC ${HV_SOURCE_ROOT})
target_link_libraries(hv_valvegen PUBLIC hv_common Eigen3::Eigen Ceres::ceres spdlog::spdlog fmt::fmt
  ${HV_ASSIMP_TARGET} PkgConfig::IPOPT)

# Boost.Math for the free edge's root; UMFPACK (SuiteSparse) for the Newton linear solves.
target_link_libraries(hv_valvegen PUBLIC Boost::headers SuiteSparse::UMFPACK)
target_compile_definitions(hv_valvegen PRIVATE HV_HAVE_UMFPACK)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
  add_executable(valvegen main.cc)
  target_link_libraries(valvegen PRIVATE hv_valvegen CLI11::CLI11)
endif()
