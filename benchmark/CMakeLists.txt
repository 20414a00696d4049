# SPDX-License-Identifier: GPL-3.0-or-later
# One executable per bench_*.cpp; each prints its own table of timings and ratios. Google
# Benchmark is linked when installed, for the benchmarks that use it (none needs its main).
find_package(benchmark QUIET)
find_package(nlohmann_json 3 REQUIRED)
# Those that take a built-in case or read a case file link the tool's library.
set(benchmarks_of_builtin_cases bench_boundary bench_extrusion)
# bench_cad*.cpp need the CAD component (OpenCASCADE) and run the gmsh binary.
find_program(SWEEP_MESHER_3_GMSH NAMES gmsh)
file(GLOB benchmark_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${benchmark_sources})
  get_filename_component(name ${source} NAME_WE)
  if(name MATCHES "^bench_cad" AND NOT (SWEEP_MESHER_3_HAS_CAD AND SWEEP_MESHER_3_GMSH))
    continue()
  endif()
  add_executable(${name} ${source})
  sweep_mesher_3_program(${name})
  target_link_libraries(${name} PRIVATE Sweep_mesher_3::Sweep_mesher_3)
  if(name IN_LIST benchmarks_of_builtin_cases)
    target_link_libraries(${name} PRIVATE sweep_mesh_app)
  endif()
  if(name MATCHES "^bench_cad")
    target_link_libraries(${name} PRIVATE Sweep_mesher_3::CAD)
    target_compile_definitions(${name} PRIVATE SWEEP_MESHER_3_GMSH="${SWEEP_MESHER_3_GMSH}")
  endif()
  if(benchmark_FOUND)
    target_link_libraries(${name} PRIVATE benchmark::benchmark)
  endif()
endforeach()

# The non-affine study (doc/non_affine.md, scripts/non-affine-table): a program that prints
# tables, not a timing benchmark.
add_executable(study_non_affine ${CMAKE_CURRENT_SOURCE_DIR}/study_non_affine.cpp)
sweep_mesher_3_program(study_non_affine)
target_link_libraries(study_non_affine PRIVATE Sweep_mesher_3::Sweep_mesher_3 nlohmann_json::nlohmann_json)
