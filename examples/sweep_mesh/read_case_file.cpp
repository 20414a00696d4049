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

// The cap quads of `f`'s source cap, from the segment counts alone: the structured grid's
// count, or the profile's area over the square of the element size (else of the mean segment).
double estimated_cap_quads(const Profile_sweep_map& map, const Case_file_data& f) {
  if (f.structured_cap) {
    if (f.corners_given)
      return double(f.cap_corners[1] - f.cap_corners[0]) * double(f.cap_corners[2] - f.cap_corners[1]);
    // The default corners are the source's piece starts (known already for a loop blended by
    // arc length, whose nodes come with its count).
    if (map.blended_by_arc_length(0)) {
      const auto& k = map.piece_start_nodes(0, Sweep_end::source);
      return k.size() == 4 ? double(k[1] - k[0]) * double(k[2] - k[1]) : 0.0;
    }
    return map.number_of_pieces(0) == 4 ? double(map.segments(0, 0)) * double(map.segments(0, 1)) : 0.0;
  }
  double area = 0, length = 0, segments = 0;
  for (std::size_t l = 0; l < map.number_of_loops(); ++l) {
    const Profile_loop& loop = map.loop(l, Sweep_end::source);
    area += loop.signed_area();
    for (std::size_t c = 0; c < loop.size(); ++c) {
      length += loop.pieces()[c].length();
      segments += double(map.segments(l, c));
    }
  }
  const double scale = map.scale(0), h = f.element_size > 0 ? f.element_size : scale * length / segments;
  return h > 0 ? std::abs(area) * scale * scale / (h * h) : 0.0;
}

// The JSON pointer of the field a Profile_sweep_error is about.
std::string pointer_of(const Profile_sweep_error& e, const Case_file_data& f) {
  using Part = Profile_sweep_part;
  const auto loop = [&](std::string profile) {
    if (e.loop() == Profile_sweep_error::whole_profile || (profile != f.at + "/profile" && profile != f.at + "/target_profile"))
      return profile;
    return profile + (e.loop() == 0 ? "/outer" : "/holes/" + std::to_string(e.loop() - 1));
  };
  switch (e.part()) {
  case Part::path: return f.at + "/path";
  case Part::twist: return f.at + "/twist";
  case Part::scale: return f.at + "/scale";
  case Part::blend: return f.at + "/blend";
  case Part::element_size: return f.element_size_pointer;
  case Part::source_profile: return loop(f.profile_pointer);
  case Part::target_profile: return loop(f.at + "/target_profile");
  case Part::source_cap: return f.cap_pointers[0].empty() ? f.at + "/caps" : f.cap_pointers[0];
  case Part::target_cap: return f.cap_pointers[1].empty() ? f.at + "/caps" : f.cap_pointers[1];
  }
  return f.at;
}

template <class Kernel>
Sweep_case<Kernel> make_case_from_file(const Case_file_parser& parser, Case_file_data& f, const std::string& at,
                                       const Case_size_guard& size_guard) {
  std::shared_ptr<const Profile_sweep_map> map;
  bool refused_by_guard = false;
  const auto guard = [&](const Profile_sweep_map& m) {
    if (!size_guard) return;
    refused_by_guard = true;
    size_guard(estimated_cap_quads(m, f), f.sweep.levels.layers());
    refused_by_guard = false;
  };
  try {
    map = std::make_shared<const Profile_sweep_map>(f.sweep, guard);
  } catch (const Profile_sweep_error& e) {
    if (refused_by_guard) throw;
    parser.fail(pointer_of(e, f), e.what());
  } catch (const Sweep_error& e) {
    if (refused_by_guard) throw;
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
    c.exact_volume = profile_sweep_volume(*map);
    return c;
  } catch (const Sweep_error& e) {
    parser.fail_in(at, e.what());
  }
}

} // namespace internal

template <class Kernel>
Sweep_case<Kernel> parse_case(const nlohmann::json& case_json, const std::string& source_name,
                              const Case_size_guard& size_guard) {
  const internal::Case_file_parser parser(source_name);
  internal::Case_file_data f = parser.parse(case_json);
  return internal::make_case_from_file<Kernel>(parser, f, "", size_guard);
}

template <class Kernel>
Sweep_case<Kernel> read_case_file(const std::string& path) {
  return parse_case<Kernel>(internal::read_json_file(path), path);
}

#define SWEEP_MESH_INSTANTIATE(K)                                                                                    \
  template Sweep_case<K> internal::make_case_from_file<K>(const internal::Case_file_parser&,                         \
                                                          internal::Case_file_data&, const std::string&,             \
                                                          const Case_size_guard&);                                   \
  template Sweep_case<K> parse_case<K>(const nlohmann::json&, const std::string&, const Case_size_guard&);            \
  template Sweep_case<K> read_case_file<K>(const std::string&);
SWEEP_MESH_INSTANTIATE(CGAL::Epick)
SWEEP_MESH_INSTANTIATE(CGAL::Epeck)
#undef SWEEP_MESH_INSTANTIATE

} // namespace Sweep_mesher_3
