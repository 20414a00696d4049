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

install(DIRECTORY include/Sweep_mesher_3 DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Sweep_mesher_3 EXPORT Sweep_mesher_3Targets)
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
