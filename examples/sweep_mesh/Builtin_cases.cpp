// SPDX-License-Identifier: GPL-3.0-or-later
// The built-in cases read from their embedded files, compiled once per kernel.
#include "Builtin_cases.h"

#include "Builtin_case_files.h"
#include "Case_file_parser.h"
#include "read_assembly_file.h"
#include "read_case_file.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace Sweep_mesher_3 {
namespace {

const internal::Builtin_case_file* find_case(const std::string& name) {
  for (std::size_t i = 0; i < internal::number_of_builtin_case_files; ++i)
    if (name == internal::builtin_case_files[i].name) return &internal::builtin_case_files[i];
  return nullptr;
}

// The name that starts the messages about a built-in case, as if it were read from the file.
std::string source_name(const std::string& name) { return "cases/" + name + ".json"; }

// A single-volume case, else an error that says where the assembly is read.
nlohmann::json single_volume_json(const std::string& name) {
  nlohmann::json j = builtin_case_json(name);
  if (is_assembly(j))
    throw Sweep_error(Error_code::invalid_argument,
                      "built-in case \"" + name + "\" is an assembly of sweep volumes; read it with builtin_assembly");
  return j;
}

} // namespace

std::vector<std::string> builtin_case_names() {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < internal::number_of_builtin_case_files; ++i)
    names.push_back(internal::builtin_case_files[i].name);
  return names;
}

nlohmann::json builtin_case_json(const std::string& name) {
  const internal::Builtin_case_file* file = find_case(name);
  if (!file) {
    std::string known;
    for (const auto& n : builtin_case_names()) known += (known.empty() ? "" : ", ") + n;
    throw Sweep_error(Error_code::invalid_argument,
                      "unknown built-in case \"" + name + "\"; the known cases are " + known);
  }
  return nlohmann::json::parse(file->json);
}

bool is_builtin_assembly(const std::string& name) { return find_case(name) && is_assembly(builtin_case_json(name)); }

template <class Kernel>
Sweep_case<Kernel> builtin_case(const std::string& name, const Case_size_guard& size_guard) {
  return parse_case<Kernel>(single_volume_json(name), source_name(name), size_guard);
}

template <class Kernel>
Assembly_case<Kernel> builtin_assembly(const std::string& name) {
  const nlohmann::json j = builtin_case_json(name);
  if (!is_assembly(j))
    throw Sweep_error(Error_code::invalid_argument,
                      "built-in case \"" + name + "\" is a single sweep volume; read it with builtin_case");
  return parse_assembly<Kernel>(j, source_name(name));
}

Profile_sweep_3 builtin_profile_sweep(const std::string& name) {
  return internal::Case_file_parser(source_name(name)).parse(single_volume_json(name)).sweep;
}

template Sweep_case<CGAL::Epick> builtin_case<CGAL::Epick>(const std::string&, const Case_size_guard&);
template Sweep_case<CGAL::Epeck> builtin_case<CGAL::Epeck>(const std::string&, const Case_size_guard&);
template Assembly_case<CGAL::Epick> builtin_assembly<CGAL::Epick>(const std::string&);

} // namespace Sweep_mesher_3
