# Every dependency found the CMake way; all are Debian packages (tools/install-deps.sh).
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Ceres REQUIRED)
# Boost.Math (header-only): the free edge's bracketed root (valvegen/free_edge.cc, TOMS 748).
find_package(Boost 1.65 REQUIRED)
# SuiteSparse: UMFPACK for the Newton path's sparse LU (valvegen/newton_solver.cc); CHOLMOD is
# Ceres' sparse Cholesky and arrives with Ceres (cmake/FindSuiteSparse.cmake).
find_package(SuiteSparse REQUIRED COMPONENTS UMFPACK)
find_package(CGAL REQUIRED)
find_package(assimp REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)
# zlib: the VTK XML writer's compression (common/vtk_xml.cc) and valvemetrics' reader.
find_package(ZLIB REQUIRED)

find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
# FFTW's OpenMP library ships no pkg-config file.
find_library(FFTW3_OMP_LIBRARY NAMES fftw3_omp REQUIRED HINTS ${FFTW3_LIBRARY_DIRS})
add_library(hv_fftw INTERFACE)
target_link_libraries(hv_fftw INTERFACE ${FFTW3_OMP_LIBRARY} PkgConfig::FFTW3 OpenMP::OpenMP_CXX)

# yaml-cpp's Debian config exports "yaml-cpp" (older) or "yaml-cpp::yaml-cpp" (newer).
if(TARGET yaml-cpp::yaml-cpp)
  set(HV_YAML_TARGET yaml-cpp::yaml-cpp)
else()
  set(HV_YAML_TARGET yaml-cpp)
endif()
if(TARGET assimp::assimp)
  set(HV_ASSIMP_TARGET assimp::assimp)
else()
  set(HV_ASSIMP_TARGET assimp)
endif()
