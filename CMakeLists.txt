cmake_minimum_required(VERSION 3.18)
project(heartvalve VERSION 0.1.0 LANGUAGES CXX C)

# Release by default: the solvers are the product, and Debug is 10-50x slower.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(HvDependencies)
include(HvVersion)
include(HvTesting)

add_compile_options(-Wall -Wextra)

# The repository root is the include root: #include "common/params.h", "fsirun/grid.h", ...
set(HV_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
set(HV_PYTHON /usr/bin/python3 CACHE FILEPATH "Debian's python3 (has vtk, numpy, matplotlib)")

add_subdirectory(common)
foreach(part valvegen fsirun tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

enable_testing()
add_subdirectory(tests)
