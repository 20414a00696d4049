# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(sweep_mesh sweep_mesh.cpp)
sweep_mesher_3_program(sweep_mesh)
target_link_libraries(sweep_mesh PRIVATE Sweep_mesher_3::Sweep_mesher_3)
install(TARGETS sweep_mesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Small programs, one idea each; each runs as a test so that none rots.
file(GLOB example_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/example_*.cpp)
foreach(source ${example_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  sweep_mesher_3_program(${name})
  target_link_libraries(${name} PRIVATE Sweep_mesher_3::Sweep_mesher_3)
  if(SWEEP_MESHER_3_BUILD_TESTS)
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endforeach()

# The README shows example_quick_start.cpp: the two must not drift apart.
if(SWEEP_MESHER_3_BUILD_TESTS)
  add_test(NAME readme_example_is_compiled
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_example.cmake)
endif()
