# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(sweep_mesh sweep_mesh.cpp)
target_link_libraries(sweep_mesh PRIVATE Sweep_mesher_3::Sweep_mesher_3)
install(TARGETS sweep_mesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Small programs, one idea each; each runs as a test so that none rots.
file(GLOB example_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/example_*.cpp)
# example_cad_*.cpp need the CAD component (OpenCASCADE).
foreach(source ${example_sources})
  get_filename_component(name ${source} NAME_WE)
  if(name MATCHES "^example_cad" AND NOT SWEEP_MESHER_3_HAS_CAD)
    continue()
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE Sweep_mesher_3::Sweep_mesher_3)
  if(name MATCHES "^example_cad")
    target_link_libraries(${name} PRIVATE Sweep_mesher_3::CAD)
  endif()
  if(SWEEP_MESHER_3_BUILD_TESTS)
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endforeach()
