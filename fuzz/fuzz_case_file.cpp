// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: parse_case on nlohmann::json::parse of arbitrary bytes. Bad input must end
// in Sweep_error or a nlohmann exception (not JSON), never in a crash or another exception.
#include <sweep_mesh/read_case_file.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(data, data + size);
  } catch (const nlohmann::json::exception&) {
    return 0;
  }
  try {
    (void)Sweep_mesher_3::parse_case<K>(j, "fuzz.json");
  } catch (const Sweep_mesher_3::Sweep_error&) {
  } catch (const nlohmann::json::exception&) {
  }
  return 0;
}
