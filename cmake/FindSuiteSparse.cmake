# FindSuiteSparse: the SuiteSparse libraries valvegen uses directly, as imported targets.
# Debian 12's SuiteSparse 5 ships no CMake package, so the headers and libraries are looked up.
#
#   find_package(SuiteSparse REQUIRED COMPONENTS UMFPACK)
#
# Components: UMFPACK (sparse LU of the Newton path), CHOLMOD (Ceres' sparse Cholesky).
# Defines SuiteSparse::<COMPONENT> and SuiteSparse_<COMPONENT>_FOUND.
include(FindPackageHandleStandardArgs)

set(_hv_ss_header_UMFPACK umfpack.h)
set(_hv_ss_header_CHOLMOD cholmod.h)
set(_hv_ss_required_vars)
foreach(comp IN LISTS SuiteSparse_FIND_COMPONENTS)
  string(TOLOWER ${comp} lib)
  find_path(SuiteSparse_${comp}_INCLUDE_DIR ${_hv_ss_header_${comp}} PATH_SUFFIXES suitesparse)
  find_library(SuiteSparse_${comp}_LIBRARY ${lib})
  if(SuiteSparse_${comp}_INCLUDE_DIR AND SuiteSparse_${comp}_LIBRARY)
    set(SuiteSparse_${comp}_FOUND TRUE)
    if(NOT TARGET SuiteSparse::${comp})
      add_library(SuiteSparse::${comp} UNKNOWN IMPORTED)
      set_target_properties(SuiteSparse::${comp} PROPERTIES
        IMPORTED_LOCATION ${SuiteSparse_${comp}_LIBRARY}
        INTERFACE_INCLUDE_DIRECTORIES ${SuiteSparse_${comp}_INCLUDE_DIR})
    endif()
  endif()
  mark_as_advanced(SuiteSparse_${comp}_INCLUDE_DIR SuiteSparse_${comp}_LIBRARY)
endforeach()

find_package_handle_standard_args(SuiteSparse HANDLE_COMPONENTS
  REQUIRED_VARS SuiteSparse_FIND_COMPONENTS)
