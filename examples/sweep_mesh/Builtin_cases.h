// SPDX-License-Identifier: GPL-3.0-or-later
// The built-in cases (doc/cases.md): the files of cases/, embedded into the tool when it is
// built, read by the case-file readers; so the binary needs no data directory.
#ifndef SWEEP_MESH_BUILTIN_CASES_H
#define SWEEP_MESH_BUILTIN_CASES_H

#include "Sweep_case.h"

#include <Sweep_mesher_3/Profile_sweep_3.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace Sweep_mesher_3 {

template <class Kernel>
struct Assembly_case;  // read_assembly_file.h

// Every built-in case, assemblies too, in the order --list-cases prints them; twisted_squares,
// the tool's default, first.
std::vector<std::string> builtin_case_names();

// The JSON of the built-in case `name` (cases/NAME.json). An unknown name:
// Sweep_error(invalid_argument) that lists the known names.
nlohmann::json builtin_case_json(const std::string& name);

// Whether `name` is a built-in assembly; false for a name that is not built in.
bool is_builtin_assembly(const std::string& name);

// A built-in single-volume case (sized by `size_guard`, as parse_case does), or a built-in
// assembly. An unknown name: as builtin_case_json; a case of the other kind:
// Sweep_error(invalid_argument) that names the function to call.
// builtin_case is defined for CGAL::Epick and CGAL::Epeck, builtin_assembly for CGAL::Epick
// (Builtin_cases.cpp), as the readers are.
template <class Kernel>
Sweep_case<Kernel> builtin_case(const std::string& name, const Case_size_guard& size_guard = {});
template <class Kernel>
Assembly_case<Kernel> builtin_assembly(const std::string& name);

// The profile sweep of a built-in single-volume case (its laws, profiles and path), for inspection.
Profile_sweep_3 builtin_profile_sweep(const std::string& name);

} // namespace Sweep_mesher_3

#endif
