# SPDX-License-Identifier: GPL-3.0-or-later
# The tool in its own folder; its binary directory is named apart so that the executable can
# sit at build/examples/sweep_mesh.
add_subdirectory(sweep_mesh tool)

# Small programs, one idea each; each runs as a test so that none rots. Those that take a
# built-in case link the tool's library.
set(examples_of_builtin_cases example_linear_cell_complex)
file(GLOB example_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/example_*.cpp)
# example_cad_*.cpp need the CAD component (OpenCASCADE).
foreach(source ${example_sources})
  get_filename_component(name ${source} NAME_WE)
  if(name MATCHES "^example_cad" AND NOT SWEEP_MESHER_3_HAS_CAD)
    continue()
  endif()
  add_executable(${name} ${source})
  sweep_mesher_3_program(${name})
  target_link_libraries(${name} PRIVATE Sweep_mesher_3::Sweep_mesher_3)
  if(name IN_LIST examples_of_builtin_cases)
    target_link_libraries(${name} PRIVATE sweep_mesh_app)
  endif()
  if(name MATCHES "^example_cad")
    target_link_libraries(${name} PRIVATE Sweep_mesher_3::CAD)
  endif()
  if(SWEEP_MESHER_3_BUILD_TESTS)
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endforeach()

# The README shows example_quick_start.cpp: the two must not drift apart.
if(SWEEP_MESHER_3_BUILD_TESTS)
  add_test(NAME readme_example_is_compiled
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_example.cmake)
endif()
