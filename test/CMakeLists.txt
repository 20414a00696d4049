# SPDX-License-Identifier: GPL-3.0-or-later
find_package(GTest REQUIRED)
include(GoogleTest)

# Debian's python3 sees python3-vtk9 and python3-meshio; a python3 earlier on PATH may not.
find_program(SWEEP_MESHER_3_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(SWEEP_MESHER_3_GMSH NAMES gmsh)

# One executable per test_*.cpp: few translation units, since CGAL compiles slowly.
# test_cad*.cpp need the CAD component (OpenCASCADE).
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  if(name MATCHES "^test_cad" AND NOT SWEEP_MESHER_3_HAS_CAD)
    continue()
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE Sweep_mesher_3::Sweep_mesher_3 GTest::gtest GTest::gtest_main)
  if(name MATCHES "^test_cad")
    target_link_libraries(${name} PRIVATE Sweep_mesher_3::CAD)
  endif()
  target_compile_definitions(${name} PRIVATE
    SWEEP_MESHER_3_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SWEEP_MESHER_3_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SWEEP_MESHER_3_PYTHON3="${SWEEP_MESHER_3_PYTHON3}"
    SWEEP_MESHER_3_GMSH="${SWEEP_MESHER_3_GMSH}"
    SWEEP_MESHER_3_TOOL="$<TARGET_FILE:sweep_mesh>")
  add_dependencies(${name} sweep_mesh)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endforeach()

# The installed package works for a consumer project: install into a scratch prefix, then
# configure and build test/consumer against it with find_package(Sweep_mesher_3).
add_test(NAME consumer_project_finds_installed_package
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
if(SWEEP_MESHER_3_HAS_CAD)
  add_test(NAME consumer_project_finds_installed_cad_component
    COMMAND ${CMAKE_COMMAND}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_cad
      -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer_cad
      -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
endif()
