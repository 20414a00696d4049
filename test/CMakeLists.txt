# SPDX-License-Identifier: GPL-3.0-or-later
find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(GoogleTest)

# Debian's python3 sees python3-vtk9 and python3-meshio; a python3 earlier on PATH may not.
find_program(SWEEP_MESHER_3_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(SWEEP_MESHER_3_GMSH NAMES gmsh)
# The solvers test_solvers runs; a missing one fails its test, saying so.
find_program(SWEEP_MESHER_3_CCX NAMES ccx)
find_program(SWEEP_MESHER_3_GMSHTOFOAM NAMES gmshToFoam)
# OpenFOAM's tools need WM_PROJECT_DIR (etc/controlDict); Debian's openfoam keeps it here.
find_path(SWEEP_MESHER_3_OPENFOAM_DIR NAMES etc/controlDict HINTS ENV WM_PROJECT_DIR PATHS /usr/share/openfoam)

# One executable per test_*.cpp: few translation units, since CGAL compiles slowly. The tests
# of the case files, the built-in cases and the tool link the tool's library; test_cad*.cpp
# need the CAD component (OpenCASCADE).
set(tests_of_the_tool test_assembly test_assembly_file test_bad_inputs test_case_file test_cases
    test_extreme_inputs test_profile_sweep test_smoothing)
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  if(name MATCHES "^test_cad" AND NOT SWEEP_MESHER_3_HAS_CAD)
    continue()
  endif()
  add_executable(${name} ${source})
  sweep_mesher_3_program(${name})
  target_link_libraries(${name} PRIVATE Sweep_mesher_3::Sweep_mesher_3 nlohmann_json::nlohmann_json
                        GTest::gtest GTest::gtest_main)
  if(name IN_LIST tests_of_the_tool)
    target_link_libraries(${name} PRIVATE sweep_mesh_app)
  endif()
  if(name MATCHES "^test_cad")
    target_link_libraries(${name} PRIVATE Sweep_mesher_3::CAD)
  endif()
  target_compile_definitions(${name} PRIVATE
    SWEEP_MESHER_3_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SWEEP_MESHER_3_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SWEEP_MESHER_3_PYTHON3="${SWEEP_MESHER_3_PYTHON3}"
    SWEEP_MESHER_3_GMSH="${SWEEP_MESHER_3_GMSH}"
    SWEEP_MESHER_3_CCX="${SWEEP_MESHER_3_CCX}"
    SWEEP_MESHER_3_GMSHTOFOAM="${SWEEP_MESHER_3_GMSHTOFOAM}"
    SWEEP_MESHER_3_OPENFOAM_DIR="${SWEEP_MESHER_3_OPENFOAM_DIR}"
    SWEEP_MESHER_3_TOOL="$<TARGET_FILE:sweep_mesh>")
  add_dependencies(${name} sweep_mesh)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endforeach()
# The Exodus II writer's tests: without the library they fail, saying so.
if(TARGET Sweep_mesher_3::Exodus)
  target_link_libraries(test_io PRIVATE Sweep_mesher_3::Exodus)
  target_link_libraries(test_solvers PRIVATE Sweep_mesher_3::Exodus)
  target_link_libraries(test_quadratic PRIVATE Sweep_mesher_3::Exodus)
endif()

# BRepMesh tessellates the CAD solids that test_cad_triangle_solids meshes as triangle meshes.
if(TARGET test_cad_triangle_solids)
  target_link_libraries(test_cad_triangle_solids PRIVATE TKMesh)
endif()

# The installed package works for a consumer project: install into a scratch prefix, then
# configure and build test/consumer against it with find_package(Sweep_mesher_3).
add_test(NAME consumer_project_finds_installed_package
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)

# Named parameters and traits that must not compile, each with one error that names the
# problem (test/compile_errors/check_compile_error.cmake).
foreach(case IN ITEMS
        "wrong_enum_value|parameters::method() takes a Sweep_mesher_3::Sweep_method value"
        "string_for_enum|parameters::edge_nodes() takes a Sweep_mesher_3::Edge_nodes value"
        "traits_without_orientation_3|SweepTraits_3: the traits class has no functor type Orientation_3")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 message)
  add_executable(compile_error_${name} EXCLUDE_FROM_ALL compile_errors/${name}.cpp)
  sweep_mesher_3_program(compile_error_${name})
  target_link_libraries(compile_error_${name} PRIVATE Sweep_mesher_3::Sweep_mesher_3)
  add_test(NAME compile_error_${name}
    COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PROJECT_BINARY_DIR} -DTARGET=compile_error_${name}
      "-DMESSAGE=${message}" -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_errors/check_compile_error.cmake)
  # One build at a time in the build tree.
  set_tests_properties(compile_error_${name} PROPERTIES RESOURCE_LOCK build_tree)
endforeach()
if(SWEEP_MESHER_3_HAS_CAD)
  add_test(NAME consumer_project_finds_installed_cad_component
    COMMAND ${CMAKE_COMMAND}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_cad
      -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer_cad
      -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
endif()
