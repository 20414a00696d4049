// SPDX-License-Identifier: GPL-3.0-or-later
// Case files (doc/case_file.md): a profile sweep and its meshing choices written as JSON, read
// into a Sweep_case. A bad file is a Sweep_error(parse_error) that names the JSON path of the
// field at fault and what was expected there.
#ifndef SWEEP_MESH_READ_CASE_FILE_H
#define SWEEP_MESH_READ_CASE_FILE_H

#include "Sweep_case.h"

#include <nlohmann/json.hpp>
#include <string>

namespace Sweep_mesher_3 {

// The case described by the JSON value `case_json`; `source_name` (a file name) starts every
// error message; `size_guard` (Sweep_case.h) may refuse it before its nodes are placed. Errors: Sweep_error(parse_error) "<source>: <JSON path>: <what is wrong>".
// Both functions are defined for CGAL::Epick and CGAL::Epeck (read_case_file.cpp).
template <class Kernel>
Sweep_case<Kernel> parse_case(const nlohmann::json& case_json, const std::string& source_name,
                              const Case_size_guard& size_guard = {});

// The case in the JSON file `path`. A file that cannot be read: Sweep_error(io_error); one
// that is not JSON: parse_error with nlohmann's line and column; a bad case: as parse_case.
template <class Kernel>
Sweep_case<Kernel> read_case_file(const std::string& path);

} // namespace Sweep_mesher_3

#endif
