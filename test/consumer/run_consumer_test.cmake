# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the package into WORK_DIR/prefix, then configures, builds and runs the consumer
# project in CONSUMER_DIR (test/consumer by default); for test/consumer, also checks that the
# package does not bring nlohmann_json (the tool's dependency, not the library's), and installs
# as the README says, from a plain configure with nothing built.
file(REMOVE_RECURSE ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGV}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${WORK_DIR}/prefix)
if(NOT CONSUMER_DIR)
  set(CONSUMER_DIR ${SOURCE_DIR}/test/consumer)
endif()
run(${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/build
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
execute_process(COMMAND ${WORK_DIR}/build/consumer WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the consumer failed (${rc})")
endif()
if(NOT CONSUMER_DIR STREQUAL "${SOURCE_DIR}/test/consumer")
  return()
endif()

# Neither the installed headers and CMake files nor the consumer's configuration name it.
file(GLOB_RECURSE installed ${WORK_DIR}/prefix/include/* ${WORK_DIR}/prefix/lib*/cmake/*)
foreach(file IN LISTS installed)
  file(STRINGS ${file} lines REGEX "nlohmann")
  if(lines)
    message(FATAL_ERROR "${file} names nlohmann_json: ${lines}")
  endif()
endforeach()
file(STRINGS ${WORK_DIR}/build/CMakeCache.txt found REGEX "^nlohmann_json_DIR:")
if(found)
  message(FATAL_ERROR "the consumer found nlohmann_json through the package: ${found}")
endif()

# The README's install: a plain configure, no build. The library is installed, the unbuilt
# tool is not (and is no error).
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/plain -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --install ${WORK_DIR}/plain --prefix ${WORK_DIR}/plain_prefix)
file(GLOB_RECURSE config ${WORK_DIR}/plain_prefix/*/Sweep_mesher_3Config.cmake)
if(NOT config OR NOT EXISTS ${WORK_DIR}/plain_prefix/include/Sweep_mesher_3/sweep.h)
  message(FATAL_ERROR "the install after a plain configure lacks the headers or the package configuration")
endif()
if(EXISTS ${WORK_DIR}/plain_prefix/bin/sweep_mesh)
  message(FATAL_ERROR "the install after a plain configure installed a sweep_mesh that was not built")
endif()
# The built tree installed the tool, which runs from the prefix.
run(${WORK_DIR}/prefix/bin/sweep_mesh --list-cases)
