# SPDX-License-Identifier: GPL-3.0-or-later
# The sweep_mesh tool: application code that uses the library as any program would. A static
# library holds the case-file readers, the built-in cases and the tool's parts (the tests
# link it too, so that each is compiled once), main.cpp the program. nlohmann_json is their
# dependency, not the installed package's.
find_package(nlohmann_json 3 REQUIRED)

# The built-in cases, in the order --list-cases prints them; the first is the default.
set(builtin_cases twisted_squares twisted_block nonplanar_caps omega omega_equidistant extrusion_1m
    graded_box mill_head elliptic concave_target pentagon_to_hexagon power_chain)
set(case_files "")
foreach(name IN LISTS builtin_cases)
  set(file ${PROJECT_SOURCE_DIR}/cases/${name}.json)
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "built-in case ${name}: no file ${file}")
  endif()
  list(APPEND case_files ${file})
endforeach()
file(GLOB shipped CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*.json)
foreach(file IN LISTS shipped)
  if(NOT file IN_LIST case_files)
    message(FATAL_ERROR "${file} is not a built-in case: add its name to builtin_cases in ${CMAKE_CURRENT_LIST_FILE}")
  endif()
endforeach()
# Embedded at build time: an edited case file is in the next build of the tool.
string(REPLACE ";" "|" case_file_list "${case_files}")
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/builtin_case_files.cpp)
add_custom_command(OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DCASE_FILES=${case_file_list} -DOUTPUT=${embedded}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_cases.cmake
  DEPENDS ${case_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_cases.cmake
  COMMENT "Embedding the built-in cases" VERBATIM)

add_library(sweep_mesh_app STATIC
  Builtin_cases.cpp Case_file_parser.cpp Sweep_case.cpp read_assembly_file.cpp read_case_file.cpp
  input.cpp options.cpp quality_gate.cpp report.cpp triangle_input.cpp writers.cpp ${embedded})
# Users of the library write #include <sweep_mesh/read_case_file.h>.
target_include_directories(sweep_mesh_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sweep_mesh_app PUBLIC Sweep_mesher_3::Sweep_mesher_3 nlohmann_json::nlohmann_json)
sweep_mesher_3_program(sweep_mesh_app)
# .exo and .e when the Exodus II library is there (scripts/install-dependencies installs it).
if(TARGET Sweep_mesher_3::Exodus)
  target_link_libraries(sweep_mesh_app PUBLIC Sweep_mesher_3::Exodus)
endif()

# STEP and BREP files when the CAD component is built (OpenCASCADE).
if(SWEEP_MESHER_3_HAS_CAD)
  target_sources(sweep_mesh_app PRIVATE cad_input.cpp)
  target_link_libraries(sweep_mesh_app PUBLIC Sweep_mesher_3::CAD)
  target_compile_definitions(sweep_mesh_app PRIVATE SWEEP_MESH_WITH_CAD)
endif()

add_executable(sweep_mesh main.cpp)
sweep_mesher_3_program(sweep_mesh)
target_link_libraries(sweep_mesh PRIVATE sweep_mesh_app)
# build/examples/sweep_mesh, where the README and the scripts run it.
set_target_properties(sweep_mesh PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/examples)
# Installed when built: `cmake --install` after a plain configure installs the library alone.
install(TARGETS sweep_mesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} OPTIONAL)
