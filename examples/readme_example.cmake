# SPDX-License-Identifier: GPL-3.0-or-later
# The README's C++ block under "## The library" must be examples/example_quick_start.cpp after
# its two comment lines, so that the program the README shows is the one the tests compile and run.
file(READ ${SOURCE_DIR}/README.md readme)
string(FIND "${readme}" "## The library" at)
string(SUBSTRING "${readme}" ${at} -1 readme)
string(FIND "${readme}" "```cpp\n" begin)
math(EXPR begin "${begin} + 7")
string(SUBSTRING "${readme}" ${begin} -1 rest)
string(FIND "${rest}" "```" end)
string(SUBSTRING "${rest}" 0 ${end} block)
file(READ ${SOURCE_DIR}/examples/example_quick_start.cpp body)
foreach(line 1 2)  # drop the two comment lines
  string(FIND "${body}" "\n" eol)
  math(EXPR eol "${eol} + 1")
  string(SUBSTRING "${body}" ${eol} -1 body)
endforeach()
string(STRIP "${block}" block)
string(STRIP "${body}" body)
if(NOT block STREQUAL body)
  message(FATAL_ERROR "README.md's library example differs from examples/example_quick_start.cpp:\n--- README\n${block}\n--- example\n${body}")
endif()
