// SPDX-License-Identifier: GPL-3.0-or-later
// What meshing a B-rep solid by a detected sweep yields, whichever model the B-rep comes from
// (an OpenCASCADE shape, a segmented triangle mesh): the sweep volume with the faces its nodes
// lie on, the options, the per-solid report and its text and JSON, the hexes' exact volume.
#ifndef SWEEP_MESHER_3_BREP_SWEEP_RESULT_H
#define SWEEP_MESHER_3_BREP_SWEEP_RESULT_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/Sweep_volume_3.h>
#include <Sweep_mesher_3/boundary_check.h>
#include <Sweep_mesher_3/quality.h>
#include <Sweep_mesher_3/sweep_detection.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace Sweep_mesher_3 {

using Cad_kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// The sweep volume of a detected sweep of a B-rep solid (an OpenCASCADE one or a triangle
// mesh's) and what its builder found besides: the source cap's mesher, which face of the
// model holds every boundary node, and whether the target's u is mirrored.
template <class Kernel>
struct Brep_sweep_volume {
  Sweep_volume_3<Kernel> volume;
  int layers = 0;
  bool structured_source = false;
  std::array<std::size_t, 4> source_corner_nodes{};  // for mesh_cap_structured
  bool target_mirrored = false;
  // Per loop and chain: the column's faces and the level each starts at (the last ends at
  // `layers`); loop node i of chain c lies on them between levels.
  struct Column {
    std::vector<std::size_t> faces;
    std::vector<int> first_level;
  };
  std::vector<std::vector<Column>> columns;

  // The face that holds node `i` of loop `l` at level `k` (0 < k < layers).
  std::size_t face_of(std::size_t l, std::size_t i, int k) const {
    const auto& starts = volume.chain_starts[l];
    const std::size_t c = std::size_t(std::upper_bound(starts.begin(), starts.end(), i) - starts.begin()) - 1;
    const Column& col = columns[l][c];
    std::size_t j = 0;
    while (j + 1 < col.faces.size() && k >= col.first_level[j + 1]) ++j;
    return col.faces[j];
  }
};

struct Cad_mesh_options {
  double element_size = 0;           // 0: a twentieth of the meshed solids' bounding-box diagonal
  int layers = 0;                    // 0: the layers follow the element size too
  std::optional<std::size_t> solid;  // mesh this solid only (index in the file's order)
  // The choice of sweep, for the solid that holds the source face (or `solid`): face indices
  // in the file's face order.
  std::optional<std::size_t> source_face, target_face;
  std::optional<std::array<double, 3>> direction;
  // false: a solid that cannot be swept is a Sweep_error(not_sweepable) naming each one and
  // why; true: it is reported, and the others are meshed.
  bool skip_unsweepable = false;
  unsigned threads = 0;  // for the sweep's layer step; 0: every core
};

struct Cad_solid_report {
  std::size_t solid = 0;  // in the file's order
  bool meshed = false;
  std::string refusal;    // why not, when not meshed
  std::size_t source_face = 0, target_face = 0;  // in the file's face order
  std::string source_surface, target_surface;
  Sweep_kind kind = Sweep_kind::general;
  bool structured_source = false;
  int layers = 0;
  std::size_t hexes = 0;
  Quality_report quality;
  // The largest distance of a boundary node from the face (trimmed) it lies on, in the file's
  // length unit; the mesh's volume and the solid's (BRepGProp).
  double max_boundary_distance = std::numeric_limits<double>::quiet_NaN();
  double mesh_volume = std::numeric_limits<double>::quiet_NaN();
  double solid_volume = std::numeric_limits<double>::quiet_NaN();
  double seconds_detection = 0, seconds_meshing = 0, seconds_checks = 0;
};

struct Cad_mesh_result {
  // Every meshed solid; hex_volume: the solid's index, volume_names "solid_<index>"; one
  // boundary group "face_<index>" per B-rep face it meshes (kind interface for a face two
  // solids share, brep_face otherwise), indices in the file's order.
  Hex_mesh<Cad_kernel::Point_3> mesh;
  std::vector<Cad_solid_report> solids;
  std::string format, length_unit;
  double element_size = 0;
  bool glued = false;            // solids made to share their coincident faces
  std::size_t shared_nodes = 0;  // nodes that two solids' meshes share
  Quality_report quality;        // of the whole mesh
  Boundary_check boundary;       // of the whole mesh
  double seconds_intervals = 0;
  std::size_t meshed() const {
    std::size_t n = 0;
    for (const auto& s : solids) n += s.meshed;
    return n;
  }
};

namespace internal {

// The exact volume of a trilinear hexahedron (VTK order): det J integrated by 2 x 2 x 2 Gauss
// points, exact for its degree.
template <class Point_3>
double trilinear_hex_volume(const std::array<Point_3, 8>& p) {
  static const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  // dN_i / d(xi, eta, zeta) at each Gauss point, once.
  static const auto derivatives = [] {
    std::array<std::array<std::array<double, 3>, 8>, 8> d{};
    const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
    for (int q = 0; q < 8; ++q) {
      const double at[3] = {g[q & 1], g[(q >> 1) & 1], g[(q >> 2) & 1]};
      for (int i = 0; i < 8; ++i) {
        double w[3], dw[3];
        for (int a = 0; a < 3; ++a) {
          w[a] = corner[i][a] ? at[a] : 1 - at[a];
          dw[a] = corner[i][a] ? 1 : -1;
        }
        d[q][i] = {dw[0] * w[1] * w[2], w[0] * dw[1] * w[2], w[0] * w[1] * dw[2]};
      }
    }
    return d;
  }();
  double x[8][3];
  for (int i = 0; i < 8; ++i)
    for (int a = 0; a < 3; ++a) x[i][a] = CGAL::to_double(p[i][a]);
  double volume = 0;
  for (int q = 0; q < 8; ++q) {
    double J[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    for (int i = 0; i < 8; ++i)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) J[a][b] += x[i][a] * derivatives[q][i][b];
    volume += (J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) - J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
               J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0])) / 8;
  }
  return volume;
}

// The boundary faces of one solid's sweep, each with the B-rep face that holds it: the caps'
// on the source and target faces, a linking side's on the face of its chain's column at the
// hex's layer. The sweep lists its groups as source, target, then loop by loop, chain by chain.
template <class Kernel>
std::vector<std::pair<std::size_t, Hex_face>> boundary_faces_on_brep_faces(const Hex_mesh<typename Kernel::Point_3>& mesh,
                                                                          const Brep_sweep_volume<Kernel>& v,
                                                                          const Sweep_detection& d) {
  std::vector<std::pair<std::size_t, Hex_face>> out;
  const auto& groups = mesh.boundary_groups;
  // A ring has no cap groups; two distinct B-rep faces never make one.
  if (groups.size() < 2 || groups[0].kind != Boundary_group::Kind::source_cap)
    throw Sweep_error(Error_code::invalid_mesh, "a solid's sweep has no cap groups (a closed sweep?)");
  for (const Hex_face& f : groups.at(0).faces) out.push_back({d.source, f});
  for (const Hex_face& f : groups.at(1).faces) out.push_back({d.target, f});
  std::size_t g = 2;
  for (std::size_t l = 0; l < v.volume.chain_starts.size(); ++l)
    for (std::size_t c = 0; c < v.volume.chain_starts[l].size(); ++c, ++g) {
      const auto& column = v.columns[l][c];
      for (const Hex_face& f : groups.at(g).faces) {
        const int k = mesh.hex_layer[f.hex];
        std::size_t j = 0;
        while (j + 1 < column.faces.size() && k >= column.first_level[j + 1]) ++j;
        out.push_back({column.faces[j], f});
      }
    }
  return out;
}

} // namespace internal

inline std::string to_text(const Cad_mesh_result& r) {
  using internal::text_number;
  std::ostringstream o;
  const std::string unit = r.length_unit.empty() ? "" : " " + r.length_unit;
  o << r.meshed() << " of " << r.solids.size() << " solid(s) meshed, element size " << text_number(r.element_size) << unit
    << (r.glued ? ", solids glued at shared faces (" + std::to_string(r.shared_nodes) + " shared nodes)" : "") << "\n";
  for (const auto& s : r.solids) {
    o << "solid " << s.solid << ": ";
    if (!s.meshed) {
      o << "not meshed: " << s.refusal << "\n";
      continue;
    }
    o << to_string(s.kind) << " sweep from face " << s.source_face << " (" << s.source_surface << ") to face " << s.target_face
      << " (" << s.target_surface << "), " << s.layers << " layers, " << s.hexes << " hexahedra ("
      << (s.structured_source ? "structured" : "unstructured") << " source cap), " << s.quality.inverted
      << " inverted, min scaled Jacobian " << text_number(s.quality.min_scaled_jacobian) << ", mean "
      << text_number(s.quality.mean_scaled_jacobian) << "\n  boundary nodes within " << text_number(s.max_boundary_distance) << unit
      << " of their faces; volume " << text_number(s.mesh_volume) << " against the solid's " << text_number(s.solid_volume)
      << " (" << text_number(100 * (s.mesh_volume - s.solid_volume) / s.solid_volume) << "%)\n  seconds: detection "
      << text_number(s.seconds_detection) << ", meshing " << text_number(s.seconds_meshing) << "\n";
  }
  return o.str();
}

inline std::string to_json(const Cad_mesh_result& r) {
  using internal::json_number;
  const auto quote = [](const std::string& s) {
    std::string q = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') q += '\\';
      if (c == '\n') { q += "\\n"; continue; }
      q += c;
    }
    return q + "\"";
  };
  std::ostringstream o;
  o << "{\n  \"format\": " << quote(r.format) << ",\n  \"length_unit\": " << quote(r.length_unit)
    << ",\n  \"element_size\": " << json_number(r.element_size) << ",\n  \"glued\": " << (r.glued ? "true" : "false")
    << ",\n  \"shared_nodes\": " << r.shared_nodes << ",\n  \"solids\": [";
  for (std::size_t i = 0; i < r.solids.size(); ++i) {
    const auto& s = r.solids[i];
    o << (i ? ",\n    " : "\n    ") << "{\"solid\": " << s.solid << ", \"meshed\": " << (s.meshed ? "true" : "false");
    if (!s.meshed) {
      o << ", \"refusal\": " << quote(s.refusal) << "}";
      continue;
    }
    o << ", \"source_face\": " << s.source_face << ", \"source_surface\": " << quote(s.source_surface)
      << ", \"target_face\": " << s.target_face << ", \"target_surface\": " << quote(s.target_surface)
      << ", \"sweep_kind\": " << quote(to_string(s.kind)) << ", \"layers\": " << s.layers << ", \"hexes\": " << s.hexes
      << ", \"inverted\": " << s.quality.inverted << ", \"min_scaled_jacobian\": " << json_number(s.quality.min_scaled_jacobian)
      << ", \"mean_scaled_jacobian\": " << json_number(s.quality.mean_scaled_jacobian)
      << ", \"max_boundary_distance\": " << json_number(s.max_boundary_distance)
      << ", \"mesh_volume\": " << json_number(s.mesh_volume) << ", \"solid_volume\": " << json_number(s.solid_volume)
      << ", \"seconds_detection\": " << json_number(s.seconds_detection)
      << ", \"seconds_meshing\": " << json_number(s.seconds_meshing) << "}";
  }
  o << (r.solids.empty() ? "" : "\n  ") << "],\n  \"quality\": " << to_json(r.quality) << "}\n";
  return o.str();
}

} // namespace Sweep_mesher_3

#endif
