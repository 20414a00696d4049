# SPDX-License-Identifier: GPL-3.0-or-later
# Builds TARGET in BINARY_DIR, which must fail with exactly one error, whose text holds MESSAGE.
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY_DIR} --target ${TARGET}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(rc EQUAL 0)
  message(FATAL_ERROR "${TARGET} compiled, but must not")
endif()
string(FIND "${all}" "${MESSAGE}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${TARGET}: the compiler did not say \"${MESSAGE}\":\n${all}")
endif()
string(REGEX MATCHALL "error:" errors "${all}")
list(LENGTH errors count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "${TARGET}: ${count} errors, one expected:\n${all}")
endif()
