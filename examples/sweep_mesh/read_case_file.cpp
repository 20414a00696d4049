// SPDX-License-Identifier: GPL-3.0-or-later
// A single-volume case file into a Sweep_case: the parsed description through the sweep's
// own checks and the structured cap's corners, compiled once per kernel.
#include "read_case_file.h"

#include "Case_file_parser.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <memory>

namespace Sweep_mesher_3 {
namespace internal {

template <class Kernel>
Sweep_case<Kernel> make_case_from_file(const Case_file_parser& parser, Case_file_data& f, const std::string& at) {
  std::shared_ptr<const Profile_sweep_map> map;
  try {
    map = std::make_shared<const Profile_sweep_map>(f.sweep);
  } catch (const Sweep_error& e) {
    parser.fail_in(at, e.what());
  }
  if (f.structured_cap) {
    // Corners default to the nodes at the outer loop's four piece starts (the source's, for a
    // loop blended by arc length); given ones must be the indices of distinct loop nodes in
    // counter-clockwise order.
    const std::string corners = f.mesher_pointer + "/structured/corners";
    const std::size_t nodes = map->loop_nodes(0, Sweep_end::source).size();
    if (!f.corners_given) {
      const auto& starts = map->piece_start_nodes(0, Sweep_end::source);
      if (starts.size() != 4)
        parser.fail(corners, "missing; the outer loop has " + std::to_string(starts.size()) +
                                 " pieces, so there are no four piece corners to take");
      std::copy(starts.begin(), starts.end(), f.cap_corners.begin());
    }
    std::size_t descents = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      if (f.cap_corners[i] >= nodes)
        parser.fail(corners + "/" + std::to_string(i), "the outer loop has " + std::to_string(nodes) +
                                                           " nodes, got index " + std::to_string(f.cap_corners[i]));
      if (f.cap_corners[(i + 1) % 4] == f.cap_corners[i]) parser.fail(corners, "the corners must be distinct nodes");
      if (f.cap_corners[(i + 1) % 4] < f.cap_corners[i]) ++descents;
    }
    if (descents != 1) parser.fail(corners, "the corners must follow the outer loop counter-clockwise");
  }
  try {
    Sweep_case<Kernel> c{f.header.name, f.header.about, make_sweep_volume<Kernel>(map)};
    c.structured_cap = f.structured_cap;
    c.cap_corners = f.cap_corners;
    c.element_size = f.element_size;
    c.edge_nodes = f.header.edge_nodes;
    c.paper_hexes = f.header.paper_hexes;
    return c;
  } catch (const Sweep_error& e) {
    parser.fail_in(at, e.what());
  }
}

} // namespace internal

template <class Kernel>
Sweep_case<Kernel> parse_case(const nlohmann::json& case_json, const std::string& source_name) {
  const internal::Case_file_parser parser(source_name);
  internal::Case_file_data f = parser.parse(case_json);
  return internal::make_case_from_file<Kernel>(parser, f, "");
}

template <class Kernel>
Sweep_case<Kernel> read_case_file(const std::string& path) {
  return parse_case<Kernel>(internal::read_json_file(path), path);
}

#define SWEEP_MESH_INSTANTIATE(K)                                                                                    \
  template Sweep_case<K> internal::make_case_from_file<K>(const internal::Case_file_parser&,                         \
                                                          internal::Case_file_data&, const std::string&);            \
  template Sweep_case<K> parse_case<K>(const nlohmann::json&, const std::string&);                                    \
  template Sweep_case<K> read_case_file<K>(const std::string&);
SWEEP_MESH_INSTANTIATE(CGAL::Epick)
SWEEP_MESH_INSTANTIATE(CGAL::Epeck)
#undef SWEEP_MESH_INSTANTIATE

} // namespace Sweep_mesher_3
