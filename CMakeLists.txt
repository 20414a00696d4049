# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
project(Sweep_mesher_3 VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SWEEP_MESHER_3_BUILD_TESTS "Build the test suite" ON)
option(SWEEP_MESHER_3_BUILD_EXAMPLES "Build the sweep_mesh tool and the examples" ON)
option(SWEEP_MESHER_3_BUILD_BENCHMARKS "Build the benchmarks" OFF)
option(SWEEP_MESHER_3_INSTALL_PRECOMPILED
       "Build and install Sweep_mesher_3::precompiled, the pipeline compiled for Epick and Epeck" OFF)

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Header-only library: an INTERFACE target that carries its dependencies. The application
# code (the tool, its case files, the built-in cases) lives in examples/sweep_mesh.
add_library(Sweep_mesher_3 INTERFACE)
add_library(Sweep_mesher_3::Sweep_mesher_3 ALIAS Sweep_mesher_3)
target_include_directories(Sweep_mesher_3 INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(Sweep_mesher_3 INTERFACE cxx_std_17)
target_link_libraries(Sweep_mesher_3 INTERFACE CGAL::CGAL Eigen3::Eigen Threads::Threads)

# Exodus II output (IO/write_exodus.h) needs the Exodus library and netCDF (Debian:
# libexodusii-dev): an optional target, so that the core needs neither. Linking it also lets
# write_hex_mesh() write .exo and .e.
find_path(SWEEP_MESHER_3_EXODUS_INCLUDE_DIR exodusII.h)
find_library(SWEEP_MESHER_3_EXODUS_LIBRARY NAMES exoIIv2c exodus)
find_library(SWEEP_MESHER_3_NETCDF_LIBRARY NAMES netcdf)
set(exodus_export)
if(SWEEP_MESHER_3_EXODUS_INCLUDE_DIR AND SWEEP_MESHER_3_EXODUS_LIBRARY AND SWEEP_MESHER_3_NETCDF_LIBRARY)
  add_library(Sweep_mesher_3_Exodus INTERFACE)
  add_library(Sweep_mesher_3::Exodus ALIAS Sweep_mesher_3_Exodus)
  set_target_properties(Sweep_mesher_3_Exodus PROPERTIES EXPORT_NAME Exodus)
  target_include_directories(Sweep_mesher_3_Exodus INTERFACE ${SWEEP_MESHER_3_EXODUS_INCLUDE_DIR})
  target_link_libraries(Sweep_mesher_3_Exodus INTERFACE Sweep_mesher_3
    ${SWEEP_MESHER_3_EXODUS_LIBRARY} ${SWEEP_MESHER_3_NETCDF_LIBRARY})
  target_compile_definitions(Sweep_mesher_3_Exodus INTERFACE SWEEP_MESHER_3_WITH_EXODUS)
  set(exodus_export Sweep_mesher_3_Exodus)
  message(STATUS "Exodus II writer: ${SWEEP_MESHER_3_EXODUS_LIBRARY}")
else()
  message(STATUS "Exodus II writer: not available (no exodusII.h, Exodus or netCDF library)")
endif()

install(DIRECTORY include/Sweep_mesher_3 DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Sweep_mesher_3 ${exodus_export} EXPORT Sweep_mesher_3Targets)
set(SWEEP_MESHER_3_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Sweep_mesher_3)
install(EXPORT Sweep_mesher_3Targets NAMESPACE Sweep_mesher_3:: DESTINATION ${SWEEP_MESHER_3_CMAKE_DIR})
configure_package_config_file(cmake/Sweep_mesher_3Config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Sweep_mesher_3Config.cmake
  INSTALL_DESTINATION ${SWEEP_MESHER_3_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Sweep_mesher_3ConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Sweep_mesher_3Config.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/Sweep_mesher_3ConfigVersion.cmake
  DESTINATION ${SWEEP_MESHER_3_CMAKE_DIR})

# The pipeline compiled once for Epick and Epeck (src/, include/Sweep_mesher_3/precompiled.h):
# the project's own programs link it and include its declarations through a precompiled
# header, so that none of their translation units parses CGAL or instantiates the pipeline
# again. Users may link it too, or stay header-only.
if(SWEEP_MESHER_3_BUILD_TESTS OR SWEEP_MESHER_3_BUILD_EXAMPLES OR SWEEP_MESHER_3_BUILD_BENCHMARKS
   OR SWEEP_MESHER_3_INSTALL_PRECOMPILED)
  add_library(Sweep_mesher_3_precompiled STATIC src/precompiled_epick.cpp src/precompiled_epeck.cpp)
  add_library(Sweep_mesher_3::precompiled ALIAS Sweep_mesher_3_precompiled)
  set_target_properties(Sweep_mesher_3_precompiled PROPERTIES EXPORT_NAME precompiled)
  target_link_libraries(Sweep_mesher_3_precompiled PUBLIC Sweep_mesher_3)
  target_precompile_headers(Sweep_mesher_3_precompiled PRIVATE <Sweep_mesher_3/precompiled.h>)
endif()
# A program of the project's own: linked with the compiled pipeline, its declarations and the
# package's headers from the shared precompiled header.
function(sweep_mesher_3_program target)
  target_link_libraries(${target} PRIVATE Sweep_mesher_3_precompiled)
  target_precompile_headers(${target} REUSE_FROM Sweep_mesher_3_precompiled)
endfunction()
if(SWEEP_MESHER_3_INSTALL_PRECOMPILED)
  install(TARGETS Sweep_mesher_3_precompiled EXPORT Sweep_mesher_3PrecompiledTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT Sweep_mesher_3PrecompiledTargets NAMESPACE Sweep_mesher_3:: DESTINATION ${SWEEP_MESHER_3_CMAKE_DIR})
endif()

# The optional CAD component (include/Sweep_mesher_3/CAD/): STEP and BREP solids through
# OpenCASCADE 7.6. Its imported targets carry no include directory, and link only with libtbb.
option(SWEEP_MESHER_3_WITH_CAD "Build the CAD component when OpenCASCADE is found" ON)
set(SWEEP_MESHER_3_HAS_CAD OFF)
if(SWEEP_MESHER_3_WITH_CAD)
  # Its version file accepts only the exact version asked for: ask for none, check after.
  # OpenCASCADE_FOUND is false when a data-exchange target refers to a visualization one we do
  # not ask for: the targets we link tell.
  find_package(OpenCASCADE CONFIG QUIET
    COMPONENTS FoundationClasses ModelingData ModelingAlgorithms DataExchange)
  if(TARGET TKSTEP AND TARGET TKOffset
     AND "${OpenCASCADE_MAJOR_VERSION}.${OpenCASCADE_MINOR_VERSION}" VERSION_GREATER_EQUAL 7.6)
    set(SWEEP_MESHER_3_HAS_CAD ON)
    add_library(Sweep_mesher_3_CAD INTERFACE)
    add_library(Sweep_mesher_3::CAD ALIAS Sweep_mesher_3_CAD)
    set_target_properties(Sweep_mesher_3_CAD PROPERTIES EXPORT_NAME CAD)
    target_include_directories(Sweep_mesher_3_CAD SYSTEM INTERFACE $<BUILD_INTERFACE:${OpenCASCADE_INCLUDE_DIR}>)
    target_link_libraries(Sweep_mesher_3_CAD INTERFACE Sweep_mesher_3
      TKSTEP TKXSBase TKBool TKBO TKPrim TKOffset TKShHealing TKTopAlgo TKGeomAlgo
      TKBRep TKGeomBase TKG3d TKG2d TKMath TKernel)
    install(TARGETS Sweep_mesher_3_CAD EXPORT Sweep_mesher_3CADTargets)
    install(EXPORT Sweep_mesher_3CADTargets NAMESPACE Sweep_mesher_3:: DESTINATION ${SWEEP_MESHER_3_CMAKE_DIR})
    message(STATUS "CAD component: OpenCASCADE ${OpenCASCADE_MAJOR_VERSION}.${OpenCASCADE_MINOR_VERSION}.${OpenCASCADE_MAINTENANCE_VERSION}")
  else()
    message(STATUS "CAD component off: OpenCASCADE 7.6 (libocct-*-dev, libtbb-dev) not found")
  endif()
endif()

if(SWEEP_MESHER_3_BUILD_TESTS)
  enable_testing()
endif()
if(SWEEP_MESHER_3_BUILD_EXAMPLES OR SWEEP_MESHER_3_BUILD_TESTS OR SWEEP_MESHER_3_BUILD_BENCHMARKS)
  add_subdirectory(examples)  # the tool: the tests and some benchmarks link its library
endif()
if(SWEEP_MESHER_3_BUILD_TESTS)
  add_subdirectory(test)
endif()
if(SWEEP_MESHER_3_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
