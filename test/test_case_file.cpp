// SPDX-License-Identifier: GPL-3.0-or-later
// Case files (sweep_mesh/read_case_file.h): the built-in cases are the files of cases/ (their
// meshes: test_cases.cpp), each feature of the vocabulary has its documented effect, the
// examples in doc/case_file.md parse, and bad files give exact messages.
#include <sweep_mesh/Builtin_cases.h>
#include <sweep_mesh/Sweep_case.h>
#include <sweep_mesh/read_case_file.h>
#include <Sweep_mesher_3/Brep_sweep_result.h>
#include <Sweep_mesher_3/mesh_cap_unstructured.h>
#include <Sweep_mesher_3/sweep.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>
#include "test_support.h"

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

using namespace Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

const std::string source_dir = SWEEP_MESHER_3_SOURCE_DIR;
const std::string case_data = source_dir + "/cases/examples/";

double distance(const K::Point_3& a, const K::Point_3& b) { return std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b))); }
double distance(const K::Point_2& a, const K::Point_2& b) { return std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b))); }

// A small valid case that the error tests spoil one field at a time.
json base_case() {
  return json::parse(R"({
    "name": "base",
    "path": { "segment": { "from": [0, 0, 0], "to": [0, 0, 1] } },
    "profile": { "outer": { "circle": { "radius": 1 } } },
    "layers": 3,
    "mesher": { "unstructured": { "element_size": 0.5 } }
  })");
}

fs::path scratch_file(const std::string& name) { return test_support::scratch_directory("case_file_test") / name; }

// Writes `text` to a file, reads it, and returns the error message after the file name.
std::string error_of(const std::string& text, Error_code expected) {
  const fs::path file = scratch_file("bad.json");
  std::ofstream(file) << text;
  try {
    read_case_file<K>(file.string());
  } catch (const Sweep_error& e) {
    EXPECT_EQ(int(e.code()), int(expected)) << e.what();
    const std::string m = e.what(), prefix = file.string() + ": ";
    EXPECT_EQ(m.substr(0, prefix.size()), prefix);
    return m.substr(std::min(prefix.size(), m.size()));
  }
  ADD_FAILURE() << "no error for " << text;
  return "";
}
std::string error_of(const json& j) { return error_of(j.dump(2), Error_code::parse_error); }

Sweep_case<K> parse(const std::string& text) { return parse_case<K>(json::parse(text), "features.json"); }

using P2 = std::array<double, 2>;

std::vector<P2> polygon_vertices(const json& loop) { return loop.at("polygon").at("vertices").get<std::vector<P2>>(); }

// The points of the polygons a and b at the fractions `s` of their perimeters from their first
// vertices, blended: (1 - w) a + w b.
std::vector<P2> blended_polygon(const std::vector<P2>& a, const std::vector<P2>& b, const std::vector<double>& s, double w) {
  const auto at = [](const std::vector<P2>& v, double f) {
    std::vector<double> edge;
    double perimeter = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const P2& p = v[i];
      const P2& q = v[(i + 1) % v.size()];
      edge.push_back(std::hypot(q[0] - p[0], q[1] - p[1]));
      perimeter += edge.back();
    }
    double left = f * perimeter;
    std::size_t i = 0;
    for (; i + 1 < v.size() && left > edge[i]; ++i) left -= edge[i];
    const double g = std::min(left / edge[i], 1.0);
    const P2& p = v[i];
    const P2& q = v[(i + 1) % v.size()];
    return P2{(1 - g) * p[0] + g * q[0], (1 - g) * p[1] + g * q[1]};
  };
  std::vector<P2> out;
  for (double f : s) {
    const P2 x = at(a, f), y = at(b, f);
    out.push_back({(1 - w) * x[0] + w * y[0], (1 - w) * x[1] + w * y[1]});
  }
  return out;
}

// The s of the vertices of both polygons (each at its fraction of its perimeter), sorted: the
// corners of every blended section.
std::vector<double> blend_corners(const std::vector<P2>& a, const std::vector<P2>& b) {
  std::vector<double> s;
  for (const auto* v : {&a, &b}) {
    double perimeter = 0, run = 0;
    for (std::size_t i = 0; i < v->size(); ++i)
      perimeter += std::hypot((*v)[(i + 1) % v->size()][0] - (*v)[i][0], (*v)[(i + 1) % v->size()][1] - (*v)[i][1]);
    for (std::size_t i = 0; i < v->size(); ++i) {
      s.push_back(run / perimeter);
      run += std::hypot((*v)[(i + 1) % v->size()][0] - (*v)[i][0], (*v)[(i + 1) % v->size()][1] - (*v)[i][1]);
    }
  }
  std::sort(s.begin(), s.end());
  return s;
}

double area(const std::vector<P2>& v) {
  double twice = 0;
  for (std::size_t i = 0; i < v.size(); ++i) twice += v[i][0] * v[(i + 1) % v.size()][1] - v[(i + 1) % v.size()][0] * v[i][1];
  return twice / 2;
}

// The distance from (x, y) to the closed polygon v.
double distance_to_polygon(const std::vector<P2>& v, double x, double y) {
  double best = HUGE_VAL;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const P2& p = v[i];
    const P2& q = v[(i + 1) % v.size()];
    const double dx = q[0] - p[0], dy = q[1] - p[1];
    const double f = std::clamp(((x - p[0]) * dx + (y - p[1]) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    best = std::min(best, std::hypot(x - p[0] - f * dx, y - p[1] - f * dy));
  }
  return best;
}

double mesh_volume(const Hex_mesh<K::Point_3>& mesh) {
  double volume = 0;
  for (const auto& h : mesh.hexes) {
    std::array<K::Point_3, 8> p;
    for (int i = 0; i < 8; ++i) p[i] = mesh.points[h[i]];
    volume += internal::trilinear_hex_volume(p);
  }
  return volume;
}

} // namespace

// The built-in cases are the shipped files, each as the build embedded it (cases/examples/
// holds examples that are not built in).
TEST(Case_file, the_builtin_cases_are_the_files_of_the_cases_directory) {
  std::set<std::string> files, names;
  for (const auto& entry : fs::directory_iterator(source_dir + "/cases"))
    if (entry.is_regular_file()) files.insert(entry.path().filename().string());
  for (const auto& n : builtin_case_names()) names.insert(n + ".json");
  EXPECT_EQ(files, names);
  EXPECT_EQ(builtin_case_names().front(), "twisted_squares");  // the tool's default
  for (const auto& name : builtin_case_names()) {
    std::ifstream in(source_dir + "/cases/" + name + ".json");
    EXPECT_EQ(builtin_case_json(name), json::parse(in)) << name;
  }
}

TEST(Case_file, laws_heights_levels_and_default_corners_take_effect) {
  const auto c = parse(R"({
    "path": { "segment": { "from": [0, 0, 0], "to": [0, 0, 2] } },
    "initial_normal": [1, 0, 0],
    "profile": { "outer": { "polygon": { "vertices": [[-1, -1], [1, -1], [1, 1], [-1, 1]], "segments": 4 } } },
    "scale": [1, 0.5],
    "twist": { "degrees": "90*t*t" },
    "caps": { "source_height": "0.5*p*q" },
    "levels": { "geometric": { "layers": 4, "ratio": 2 } },
    "mesher": { "structured": {} }
  })");
  EXPECT_EQ(c.name, "features");  // from the source name
  EXPECT_TRUE(c.structured_cap);
  EXPECT_EQ(c.cap_corners, (std::array<std::size_t, 4>{0, 4, 8, 12}));
  EXPECT_EQ(c.element_size, 0.0);
  // Source cap lifted by 0.5 p q along T = z; frame N = x, B = y.
  EXPECT_LE(distance(c.volume.source.surface(0.5, 0.5), K::Point_3(0.5, 0.5, 0.125)), 1e-12);
  // At t = 1 the twist is 90 degrees: N' = y, B' = -x; the loops are scaled by 0.5.
  EXPECT_LE(distance(c.volume.target.surface(1, 0), K::Point_3(0, 1, 2)), 1e-12);
  EXPECT_LE(distance(c.volume.target.loops[0][0], K::Point_2(-0.5, -0.5)), 1e-15);
  EXPECT_LE(distance(c.volume.source.loops[0][0], K::Point_2(-1, -1)), 1e-15);
  // Side 0 at (s, t) = (0.5, 0.5): profile point (0, -0.75), twist 22.5 degrees, no lift.
  const double theta = std::acos(-1.0) / 8;
  EXPECT_LE(distance(c.volume.sides[0][0].surface(0.5, 0.5), K::Point_3(0.75 * std::sin(theta), -0.75 * std::cos(theta), 1)), 1e-12);
  const std::vector<double> expected = {0, 1 / 15.0, 3 / 15.0, 7 / 15.0, 1};
  const auto levels = c.volume.levels.levels<double>();
  ASSERT_EQ(levels.size(), expected.size());
  for (std::size_t k = 0; k < levels.size(); ++k) EXPECT_NEAR(levels[k], expected[k], 1e-15);
}

TEST(Case_file, composite_pieces_continue_from_the_previous_end_and_splines_match_the_library) {
  const auto c = parse(R"({
    "path": { "composite": [
      { "segment": { "from": [0, 0, 0], "to": [1, 0, 0] } },
      { "arc": { "centre": [1, 0, 1], "axis": [0, -1, 0], "angle_degrees": 90 } },
      { "segment": { "to": [2, 0, 3] } }
    ] },
    "profile": { "outer": { "circle": { "radius": 0.1, "segments": 12 } } },
    "layers": 5,
    "mesher": { "unstructured": { "element_size": 0.05 } }
  })");
  const double length = 1 + std::acos(-1.0) / 2 + 2;
  EXPECT_LE(distance(c.volume.spine(1 / length), K::Point_3(1, 0, 0)), 1e-12);
  EXPECT_LE(distance(c.volume.spine((length - 2) / length), K::Point_3(2, 0, 1)), 1e-12);
  EXPECT_LE(distance(c.volume.spine(1), K::Point_3(2, 0, 3)), 1e-12);
  EXPECT_EQ(c.volume.source.loops[0].size(), 12u);  // the given count, already even

  const auto s = parse(R"({
    "path": { "spline": { "points": [[0, 0, 0], [1, 0.5, 1], [0, 1, 2], [0.5, 0, 3]] } },
    "profile": { "outer": { "ellipse": { "a": 0.2, "b": 0.1, "rotation_degrees": 30, "segments": 16 } } },
    "levels": { "given": [0, 0.25, 1] },
    "mesher": { "unstructured": { "element_size": 0.05 } }
  })");
  const Sweep_path spline = Sweep_path::spline({{0, 0, 0}, {1, 0.5, 1}, {0, 1, 2}, {0.5, 0, 3}});
  for (double t : {0.0, 0.4, 1.0}) EXPECT_EQ(s.volume.spine(t), internal::to_kernel<K>(spline.point(t)));
  EXPECT_EQ(s.volume.levels.levels<double>(), (std::vector<double>{0, 0.25, 1}));
  // The ellipse's first node: (a, 0) turned by 30 degrees.
  const double r = std::acos(-1.0) / 6;
  EXPECT_LE(distance(s.volume.source.loops[0][0], K::Point_2(0.2 * std::cos(r), 0.2 * std::sin(r))), 1e-15);
}

TEST(Case_file, element_size_and_even_loops_follow_the_mesher_unless_given) {
  // Circle of length 2 pi, element size 0.5: 13 segments, made even for the unstructured mesher.
  json j = base_case();
  EXPECT_EQ(parse_case<K>(j, "c.json").volume.source.loops[0].size(), 14u);
  j["even_loops"] = false;
  EXPECT_EQ(parse_case<K>(j, "c.json").volume.source.loops[0].size(), 13u);
  j.erase("even_loops");
  j["element_size"] = 0.25;
  const auto c = parse_case<K>(j, "c.json");
  EXPECT_EQ(c.volume.source.loops[0].size(), 26u);
  EXPECT_EQ(c.element_size, 0.5);  // the cap mesher's own size is unchanged
}

TEST(Case_file, a_chain_of_segments_and_arcs_makes_one_loop) {
  const auto c = parse(R"({
    "path": { "segment": { "from": [0, 0, 0], "to": [0, 0, 1] } },
    "profile": { "outer": { "pieces": [
      { "segment": { "from": [-1, -1], "to": [1, -1], "segments": 4 } },
      { "arc": { "centre": [1, 0], "radius": 1, "from_degrees": -90, "to_degrees": 90, "segments": 4 } },
      { "segment": { "to": [-1, 1], "segments": 4 } },
      { "arc": { "centre": [-1, 0], "radius": 1, "from_degrees": 90, "to_degrees": 270, "segments": 4 } }
    ] } },
    "layers": 2,
    "mesher": { "structured": {} }
  })");
  EXPECT_EQ(c.volume.chain_starts[0], (std::vector<std::size_t>{0, 4, 8, 12}));
  EXPECT_EQ(c.cap_corners, (std::array<std::size_t, 4>{0, 4, 8, 12}));
  ASSERT_EQ(c.volume.source.loops[0].size(), 16u);
  EXPECT_LE(distance(c.volume.source.loops[0][6], K::Point_2(2, 0)), 1e-15);
  EXPECT_LE(distance(c.volume.source.loops[0][14], K::Point_2(-2, 0)), 1e-15);
}

// Loops given clockwise (the outer) and counter-clockwise (the hole) are the same volume as
// loops given the other way round: the reader orients them, the sweep meets the same caps.
TEST(Case_file, a_profile_given_the_other_way_round_is_the_same_volume) {
  const auto twisted_frame = [](const std::string& outer, const std::string& hole) {
    return parse(R"({ "path": { "segment": { "from": [0, 0, 0], "to": [0, 0, 2] } },
      "profile": { "outer": { "polygon": { "vertices": )" + outer + R"(, "segments": 6 } },
                   "holes": [ { "polygon": { "vertices": )" + hole + R"(, "segments": 2 } } ] },
      "twist": { "degrees": 60 }, "layers": 6, "mesher": { "unstructured": { "element_size": 0.2 } } })");
  };
  const auto usual = twisted_frame("[[-1, -1], [1, -1], [1, 1], [-1, 1]]", "[[-0.3, -0.3], [-0.3, 0.3], [0.3, 0.3], [0.3, -0.3]]");
  const auto other = twisted_frame("[[-1, -1], [-1, 1], [1, 1], [1, -1]]", "[[-0.3, -0.3], [0.3, -0.3], [0.3, 0.3], [-0.3, 0.3]]");
  const auto a = sweep<K>(usual.volume, mesh_source_cap(usual));
  const auto b = sweep<K>(other.volume, mesh_source_cap(other));
  EXPECT_EQ(b.statistics.folded_target_quads_before, 0u);
  EXPECT_EQ(b.report.inverted, 0u);
  ASSERT_EQ(a.mesh.points.size(), b.mesh.points.size());
  ASSERT_EQ(a.mesh.hexes.size(), b.mesh.hexes.size());
  EXPECT_NEAR(a.report.min_scaled_jacobian, b.report.min_scaled_jacobian, 1e-12);
  EXPECT_NEAR(a.report.mean_scaled_jacobian, b.report.mean_scaled_jacobian, 1e-12);
}

// Every ```json block of the manual goes through the reader: a whole case as it is, a path,
// loop, profile or set of top-level keys put into a small case around it.
// cases/pentagon_to_hexagon.json, blended by arc length (issue 15: refused before): no inverted
// hex; each cap's corners are nodes; every node of the linking side lies on the blend at its t,
// (1 - t) pentagon(s) + t hexagon(s), turned by the twist; untwisted, the mesh's volume is the
// blend's exact volume.
TEST(Case_file, a_pentagon_into_a_hexagon_meshes_on_the_blended_surface_with_its_volume) {
  const json file = builtin_case_json("pentagon_to_hexagon");
  const auto pentagon = polygon_vertices(file.at("profile").at("outer"));
  const auto hexagon = polygon_vertices(file.at("target_profile").at("outer"));
  const double length = 2, twist = 30.0 / 180 * std::acos(-1.0);
  const auto corners = blend_corners(pentagon, hexagon);
  for (const bool twisted : {true, false}) {
    SCOPED_TRACE(twisted ? "twisted" : "straight");
    json j = file;
    if (!twisted) j.erase("twist");
    const auto c = parse_case<K>(j, "pentagon_to_hexagon.json");
    const auto cap = mesh_source_cap(c);
    // Each pentagon corner but the first lies on a hexagon's edge: two quads of the source cap
    // there (one would be flat on the target).
    const auto uv = uv_map<K>(cap);
    for (std::size_t m = 1; m < pentagon.size(); ++m) {
      std::size_t quads = 0, found = 0;
      for (const auto v : cap.vertices())
        if (uv[v] == K::Point_2(pentagon[m][0], pentagon[m][1])) {
          ++found;
          for (const auto f : CGAL::faces_around_target(cap.halfedge(v), cap)) quads += f != cap.null_face();
        }
      EXPECT_EQ(found, 1u) << "pentagon corner " << m;
      EXPECT_EQ(quads, 2u) << "pentagon corner " << m;
    }
    const auto result = sweep<K>(c.volume, cap, parameters::edge_nodes(c.edge_nodes));
    const auto& mesh = result.mesh;
    EXPECT_EQ(result.report.inverted, 0u);
    EXPECT_GT(result.report.min_scaled_jacobian, 0.3);
    EXPECT_EQ(result.boundary.intersecting_pairs, 0u);
    // The caps' corners: the pentagon's at z = 0 exactly, the hexagon's turned at z = 2.
    for (const auto& [v, z] : {std::pair{&pentagon, 0.0}, std::pair{&hexagon, length}})
      for (const auto& p : *v) {
        const double a = z > 0 && twisted ? twist : 0.0;
        const K::Point_3 corner(std::cos(a) * p[0] - std::sin(a) * p[1], std::sin(a) * p[0] + std::cos(a) * p[1], z);
        double nearest = HUGE_VAL;
        for (const auto& x : mesh.points) nearest = std::min(nearest, distance(x, corner));
        EXPECT_LE(nearest, z > 0 ? 1e-14 : 0.0) << "corner (" << p[0] << ", " << p[1] << ") at z = " << z;
      }
    // The linking side's nodes on the true side: at t = z / length, un-turned, on the section.
    std::size_t side_nodes = 0;
    double worst = 0;
    for (const auto& group : mesh.boundary_groups) {
      if (group.kind != Boundary_group::Kind::linking_side) continue;
      for (const auto& f : group.faces)
        for (int i : outward_hex_faces[f.face]) {
          const auto& x = mesh.points[mesh.hexes[f.hex][i]];
          const double t = x.z() / length, a = twisted ? -twist * t : 0.0;
          const double p = std::cos(a) * x.x() - std::sin(a) * x.y(), q = std::sin(a) * x.x() + std::cos(a) * x.y();
          worst = std::max(worst, distance_to_polygon(blended_polygon(pentagon, hexagon, corners, t), p, q));
          ++side_nodes;
        }
    }
    EXPECT_EQ(side_nodes, 4u * 30u * 10u);  // one side of 30 x 10 faces
    EXPECT_LT(worst, 1e-12);
    std::cout << "pentagon_to_hexagon" << (twisted ? "" : ", untwisted") << ": " << mesh.hexes.size()
              << " hexes, min scaled Jacobian " << result.report.min_scaled_jacobian
              << ", side nodes within " << worst << " of the blended sections\n";
    if (twisted) continue;
    // The section's area is quadratic in t (linear blend of two polygons at equal arc length),
    // so Simpson's rule gives the exact volume. Every corner of every section (the s of both
    // polygons' vertices, multiples of 1/30) is a node line along the sweep, so each side face
    // is a bilinear piece of the true ruled side and the hexes' trilinear volume is exact up to
    // rounding: the tolerance is rounding's, not a discretization's.
    const double exact = length / 6 * (area(pentagon) + 4 * area(blended_polygon(pentagon, hexagon, corners, 0.5)) +
                                       area(hexagon));
    const double meshed = mesh_volume(mesh);
    EXPECT_NEAR(meshed / exact, 1.0, 1e-12) << meshed << " against " << exact;
    std::cout << "  volume " << meshed << ", exact " << exact << ", relative error " << meshed / exact - 1 << "\n";
  }
}

// Loop by loop: a square outer loop blended by piece into a square, a round hole by arc length
// into a diamond (one side); a square into an octagon with a structured cap, whose default
// corners are the square's piece starts.
TEST(Case_file, blends_choose_loop_by_loop_and_structured_caps_take_the_source_corners) {
  const auto holed = parse(R"({
    "path": { "segment": { "from": [0, 0, 0], "to": [0, 0, 1] } },
    "profile": { "outer": { "polygon": { "vertices": [[-1, -1], [1, -1], [1, 1], [-1, 1]] } },
                 "holes": [{ "circle": { "radius": 0.3 } }] },
    "target_profile": { "outer": { "polygon": { "vertices": [[-1.2, -1], [1.2, -1], [1.2, 1], [-1.2, 1]] } },
                        "holes": [{ "polygon": { "vertices": [[0.4, 0], [0, 0.4], [-0.4, 0], [0, -0.4]] } }] },
    "layers": 4,
    "mesher": { "unstructured": { "element_size": 0.15 } }
  })");
  ASSERT_EQ(holed.volume.sides.size(), 2u);
  EXPECT_EQ(holed.volume.sides[0].size(), 4u);
  EXPECT_EQ(holed.volume.sides[1].size(), 1u);
  // The hole, clockwise, from (0.3, 0) at the source and (0.4, 0) at the target; the diamond's
  // corners are nodes.
  const auto& hole = holed.volume.target.loops[1];
  EXPECT_EQ(holed.volume.source.loops[1][0], K::Point_2(0.3, 0));
  EXPECT_EQ(hole[0], K::Point_2(0.4, 0));
  for (const K::Point_2 corner : {K::Point_2(0, 0.4), K::Point_2(-0.4, 0), K::Point_2(0, -0.4)})
    EXPECT_EQ(std::count(hole.begin(), hole.end(), corner), 1) << corner;
  const auto holed_result = sweep<K>(holed.volume, mesh_source_cap(holed));
  EXPECT_EQ(holed_result.report.inverted, 0u);
  EXPECT_GT(holed_result.report.min_scaled_jacobian, 0.3);

  const auto octagon = parse(R"({
    "path": { "segment": { "from": [0, 0, 0], "to": [0, 0, 1] } },
    "profile": { "outer": { "polygon": { "vertices": [[-1, -1], [1, -1], [1, 1], [-1, 1]], "segments": 8 } } },
    "target_profile": { "outer": { "polygon": { "vertices": [
      [-0.8, -0.8], [0, -1.1313708498984762], [0.8, -0.8], [1.1313708498984762, 0],
      [0.8, 0.8], [0, 1.1313708498984762], [-0.8, 0.8], [-1.1313708498984762, 0]] } } },
    "layers": 4,
    "mesher": { "structured": {} }
  })");
  EXPECT_TRUE(octagon.structured_cap);
  EXPECT_EQ(octagon.cap_corners, (std::array<std::size_t, 4>{0, 8, 16, 24}));
  EXPECT_EQ(octagon.volume.target.loops[0][4], K::Point_2(0, -1.1313708498984762));
  const auto octagon_result = sweep<K>(octagon.volume, mesh_source_cap(octagon));
  EXPECT_EQ(octagon_result.report.inverted, 0u);
  EXPECT_GT(octagon_result.report.min_scaled_jacobian, 0.3);
  std::cout << "square with a round hole into a wider one with a diamond hole: min scaled Jacobian "
            << holed_result.report.min_scaled_jacobian << "; square into octagon, structured: "
            << octagon_result.report.min_scaled_jacobian << "\n";
}

TEST(Case_file, every_example_in_the_documentation_parses) {
  std::ifstream in(source_dir + "/doc/case_file.md");
  ASSERT_TRUE(in);
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::regex block("```json\n([^`]*)```");
  const std::set<std::string> paths = {"segment", "arc", "helix", "spline", "composite"};
  const std::set<std::string> loops = {"polygon", "circle", "ellipse", "polar", "pieces"};
  int blocks = 0, cases = 0;
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), block); it != std::sregex_iterator(); ++it) {
    ++blocks;
    const std::string body = (*it)[1];
    SCOPED_TRACE(body);
    json j;
    ASSERT_NO_THROW(j = json::parse(body));
    ASSERT_TRUE(j.is_object());
    if (j.contains("volumes")) continue;  // an assembly: test_assembly_file.cpp
    json c = json::parse(R"({
      "path": { "segment": { "from": [0, 0, 0], "to": [0, 0, 1] } },
      "profile": { "outer": { "polygon": { "vertices": [[0, 0], [2, 0], [2, 1], [0, 1]], "segments": [20, 10, 20, 10] } } },
      "layers": 3,
      "mesher": { "unstructured": { "element_size": 0.1 } }
    })");
    const std::string first = j.begin().key();
    if (j.contains("profile") || (j.contains("caps") && j["caps"].contains("source_mesh"))) {
      ++cases;
      c = j;
    } else if (j.size() == 1 && paths.count(first)) {
      c["path"] = j;
    } else if (j.size() == 1 && loops.count(first)) {
      c["profile"]["outer"] = j;
    } else if (j.contains("outer")) {
      c["profile"] = j;
    } else {
      if (j.contains("levels")) c.erase("layers");
      c.update(j);
    }
    // A mesh cap's file is found next to the case file: the example's is in cases/examples.
    const bool names_a_mesh = body.find("_mesh\"") != std::string::npos;
    EXPECT_NO_THROW(parse_case<K>(c, names_a_mesh ? case_data + "doc.json" : "doc.json"));
  }
  EXPECT_GE(blocks, 25);
  EXPECT_GE(cases, 4);
}

TEST(Case_file, bad_files_name_the_field_and_what_was_expected) {
  json j = base_case();
  j["path"] = json::parse(R"({"arc": {"centre": [0, 0, 0], "start": [1, 0, 0], "axis": [0, 0, 1], "angle_degrees": "90"}})");
  EXPECT_EQ(error_of(j), "/path/arc/angle_degrees: expected a number, got a string");

  j = base_case();
  j["layers"] = 0;
  EXPECT_EQ(error_of(j), "/layers: must be at least 1, got 0");
  j["layers"] = 2.5;
  EXPECT_EQ(error_of(j), "/layers: expected an integer, got 2.5");

  j = base_case();
  j.erase("profile");
  EXPECT_EQ(error_of(j), "/profile: missing");

  j = base_case();
  j["profile"]["outer"] = json::parse(R"({"polygn": {"vertices": [[0, 0], [1, 0], [0, 1]]}})");
  EXPECT_EQ(error_of(j), "/profile/outer: unknown key 'polygn'; expected one of polygon, circle, ellipse, polar, pieces");

  j = base_case();
  j["layer"] = 3;
  EXPECT_EQ(error_of(j), "(top level): unknown key 'layer'; expected one of $schema, name, about, path, initial_normal, "
                         "profile, target_profile, blend, blend_by, scale, twist, caps, element_size, even_loops, layers, "
                         "levels, mesher, edge_nodes, paper_hexes, frame_samples");
  EXPECT_EQ(error_of(std::string("[1, 2]"), Error_code::parse_error), "(top level): expected an object, got an array");

  EXPECT_EQ(error_of(std::string("{\n  \"name\": \"x\",\n  \"layers\": 3\n  \"path\": {}\n}"), Error_code::parse_error),
            "parse error at line 4, column 8: syntax error while parsing object - unexpected string literal; expected '}'");

  j = base_case();
  j["profile"]["outer"] = json::parse(R"J({"polar": {"r": "1 + 0.12*cos(8*ph)"}})J");
  EXPECT_EQ(error_of(j), "/profile/outer/polar/r: in \"1 + 0.12*cos(8*ph)\" at character 16: unknown name 'ph'; "
                         "the variables here are phi, the constants pi and e");
  j["profile"]["outer"] = json::parse(R"J({"polar": {"r": "1 + 0.12*cos(8*phi, 2)"}})J");
  EXPECT_EQ(error_of(j), "/profile/outer/polar/r: in \"1 + 0.12*cos(8*phi, 2)\" at character 10: cos takes 1 argument, got 2");
  j["profile"]["outer"] = json::parse(R"J({"polar": {"r": "1 + (0.12"}})J");
  EXPECT_EQ(error_of(j), "/profile/outer/polar/r: in \"1 + (0.12\" at character 10: expected ')'");

  j = base_case();
  j["path"]["segment"]["to"] = {0, 1};
  EXPECT_EQ(error_of(j), "/path/segment/to: expected an array of 3 numbers, got an array of 2");
  j["path"] = json::parse(R"({"segment": {"from": [0, 0, 0], "to": [0, 0, 1]}, "arc": {}})");
  EXPECT_EQ(error_of(j), "/path: expected exactly one of segment, arc, helix, spline, composite, got arc, segment");
  j["path"] = json::parse(R"({"composite": [{"segment": {"to": [0, 0, 1]}}]})");
  EXPECT_EQ(error_of(j), "/path/composite/0/segment/from: missing");

  // The library's own checks, reported at the object being built.
  j["path"] = json::parse(R"({"arc": {"centre": [0, 0, 0], "start": [1, 0, 1], "axis": [0, 0, 1], "angle_degrees": 90}})");
  EXPECT_EQ(error_of(j), "/path/arc: arc path: start - centre is not orthogonal to the axis");
  j = base_case();
  j.erase("layers");
  j["levels"] = json::parse(R"({"given": [0.1, 0.5, 1]})");
  EXPECT_EQ(error_of(j), "/levels/given: given level distribution: the first level must be 0 and the last 1");
  j["layers"] = 3;
  EXPECT_EQ(error_of(j), "/levels: give either layers or levels, not both");

  j = base_case();
  j["blend"] = "t*t";
  EXPECT_EQ(error_of(j), "/blend: a blend law needs a target_profile");
  j["target_profile"] = json::parse(R"({"outer": {"circle": {"radius": 2}}, "holes": [{"circle": {"radius": 0.5}}]})");
  EXPECT_EQ(error_of(j), "/target_profile: profile sweep: the blend target has 2 loops, the source 1");

  // The sweep's own checks point at the field at fault, and name pieces as the file does.
  j = base_case();
  j["target_profile"] = json::parse(R"({"outer": {"polygon": {"vertices": [[0, 1], [1, 0], [0, -1], [-1, 0]]}}})");
  j["profile"] = json::parse(R"({"outer": {"polygon": {"vertices": [[0, 1], [-1, 0], [0, -1], [1, 0]]}}})");
  EXPECT_EQ(error_of(j).substr(0, 90),
            "/target_profile/outer: profile sweep: the outer loop of the blend target runs the other wa");
  j = base_case();
  j["scale"] = "1 - 2*t";
  EXPECT_EQ(error_of(j).substr(0, 60), "/scale: profile sweep: the scale law must be positive and fi");
  j = base_case();
  j["path"] = json::parse(R"({"arc": {"centre": [0, 0, 0], "start": [3, 0, 0], "axis": [0, 0, 1], "angle_degrees": 360}})");
  j["twist"] = json::parse(R"({"degrees": 90})");
  EXPECT_EQ(error_of(j), "/twist: profile sweep: the path is closed, so the twist must be a whole number of turns for the "
                         "ends to meet; it turns by 90 degrees");
  j = base_case();
  j["element_size"] = 1e-8;
  EXPECT_EQ(error_of(j).substr(0, 70), "/element_size: profile sweep: the outer loop, piece 0: its length 6.28");
  j = base_case();
  j["mesher"]["unstructured"]["element_size"] = 1e-8;
  EXPECT_EQ(error_of(j).substr(0, 57), "/mesher/unstructured/element_size: profile sweep: the out");
  // A chain given clockwise is reversed inside the sweep; its piece 1 is still piece 1.
  j = base_case();
  j["mesher"] = json::parse(R"({"structured": {}})");
  j["profile"] = json::parse(R"({"outer": {"pieces": [
      {"segment": {"from": [0, 0], "to": [0, 1], "segments": 2}}, {"segment": {"to": [1, 1]}},
      {"segment": {"to": [1, 0], "segments": 2}}, {"segment": {"to": [0, 0], "segments": 2}}]}})");
  EXPECT_EQ(error_of(j), "/profile/outer: profile sweep: the outer loop, piece 1 has no node count and the sweep no "
                         "element size");

  j = base_case();
  j["mesher"] = json::parse(R"({"unstructured": {}})");
  EXPECT_EQ(error_of(j), "/mesher/unstructured/element_size: missing");
  j["edge_nodes"] = "folow";
  j["mesher"] = json::parse(R"({"unstructured": {"element_size": -1}})");
  EXPECT_EQ(error_of(j), "/mesher/unstructured/element_size: must be positive, got -1");
  j["mesher"]["unstructured"]["element_size"] = 0.5;
  EXPECT_EQ(error_of(j), "/edge_nodes: expected one of follow, equidistant, parameter, got 'folow'");

  j = base_case();
  j["profile"]["holes"] = json::parse(R"([{"circle": {"radius": 0.5}}])");
  j["mesher"] = json::parse(R"({"structured": {}})");
  EXPECT_EQ(error_of(j), "/mesher/structured: a structured cap needs a profile without holes");
  j["profile"].erase("holes");
  j["profile"]["outer"]["circle"]["segments"] = 8;
  EXPECT_EQ(error_of(j), "/mesher/structured/corners: missing; the outer loop has 1 pieces, so there are no four piece "
                         "corners to take");
  j["profile"]["outer"] = json::parse(R"({"polygon": {"vertices": [[0, 0], [2, 0], [2, 1], [0, 1]], "segments": [4, 2, 4]}})");
  EXPECT_EQ(error_of(j), "/profile/outer/polygon/segments: expected 4 entries, one per edge, got 3");
  j["profile"]["outer"]["polygon"]["segments"] = 2;
  j["mesher"]["structured"]["corners"] = {0, 4, 2, 6};
  EXPECT_EQ(error_of(j), "/mesher/structured/corners: the corners must follow the outer loop counter-clockwise");
  j["mesher"]["structured"]["corners"] = {0, 2, 4, 8};
  EXPECT_EQ(error_of(j), "/mesher/structured/corners/3: the outer loop has 8 nodes, got index 8");

  // Blends by arc length: counts that disagree, "piece" for loops of other pieces, no target.
  j = builtin_case_json("pentagon_to_hexagon");
  j["target_profile"]["outer"]["polygon"]["segments"] = 6;
  EXPECT_EQ(error_of(j), "/target_profile/outer: has 36 segments in all, /profile/outer 30; blended by arc length, a "
                         "loop has one count: give segments in one profile only, or the same total in both");
  j["target_profile"]["outer"]["polygon"]["segments"] = 5;
  EXPECT_NO_THROW(parse_case<K>(j, "case.json"));
  j["blend_by"] = "piece";
  EXPECT_EQ(error_of(j), "/blend_by: \"piece\" needs as many pieces at both ends, but /profile/outer has 5 and "
                         "/target_profile/outer 6");
  j["blend_by"] = "length";
  EXPECT_EQ(error_of(j), "/blend_by: expected one of piece, arc_length, got 'length'");
  j = base_case();
  j["blend_by"] = "arc_length";
  EXPECT_EQ(error_of(j), "/blend_by: a blend correspondence needs a target_profile");
  // The cap mesher's loops at the other end must match its loops.
  {
    const auto c = builtin_case<K>("pentagon_to_hexagon");
    auto opposite = c.volume.target.loops;
    opposite[0].pop_back();
    test_support::expect_error([&] { mesh_cap_unstructured<K>(c.volume.source.surface, c.volume.source.loops, 0.19, opposite); },
                               Error_code::invalid_argument,
                               "mesh_cap_unstructured: the opposite of the outer loop has 29 nodes, the loop 30");
  }
  // The sweep's own check, when some counts come from the element size: names the loop.
  j = builtin_case_json("pentagon_to_hexagon");
  j["target_profile"]["outer"]["polygon"]["segments"] = json::array({8, 8, 8, 8, 8, 0});
  j["target_profile"]["outer"]["polygon"]["segments"][5] = {{"ratio", 1}};
  EXPECT_EQ(error_of(j), "/target_profile/outer: profile sweep: the outer loop: the source's pieces have 30 segments "
                         "in all, the blend target's 44; blended by arc length, the loop has one count: give it at one end, or the "
                         "same total at both");

  j = base_case();
  j["profile"]["outer"]["circle"]["segments"] = "as_source";
  EXPECT_EQ(error_of(j), "/profile/outer/circle/segments: \"as_source\" is only for the pieces of a target_profile");

  // Deep nesting is an error, not a stack overflow.
  j = base_case();
  const std::string deep = std::string(300, '(') + "1" + std::string(300, ')');
  j["profile"]["outer"] = {{"polar", {{"r", deep}}}};
  EXPECT_EQ(error_of(j), "/profile/outer/polar/r: in \"" + deep + "\" at character 201: nested too deeply");
  j = base_case();
  std::string pointer = "/path";
  for (int k = 0; k < 40; ++k) {
    j["path"] = {{"composite", {j["path"]}}};
    if (k < 33) pointer += "/composite/0";
  }
  EXPECT_EQ(error_of(j), pointer + ": composite paths nested more than 32 deep");

  const fs::path missing = scratch_file("no_such_case.json");
  fs::remove(missing);
  try {
    read_case_file<K>(missing.string());
    ADD_FAILURE() << "no error for a missing file";
  } catch (const Sweep_error& e) {
    EXPECT_EQ(e.code(), Error_code::io_error);
    EXPECT_EQ(std::string(e.what()), missing.string() + ": cannot open the case file");
  }
}

namespace {

// A point of the sweeps below in their frame's co-ordinates (p, q, h): the path runs up z from
// `z0`, N = x at t = 0, the frame turned by `theta` about z.
std::array<double, 3> frame_coordinates(const K::Point_3& x, double theta, double z0) {
  const double c = std::cos(theta), s = std::sin(theta);
  return {x.x() * c + x.y() * s, -x.x() * s + x.y() * c, x.z() - z0};
}


Sweep_result<K> mesh_of(const Sweep_case<K>& c) { return sweep<K>(c.volume, mesh_source_cap(c)); }

json internal_json(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

// x = sum w_i B_i(u) x_i / sum w_i B_i(u), the rational quadratic Bezier of three values.
double rational_quadratic(const std::array<double, 3>& x, const std::array<double, 3>& w, double u) {
  const double b[3] = {(1 - u) * (1 - u), 2 * u * (1 - u), u * u};
  double top = 0, bottom = 0;
  for (int i = 0; i < 3; ++i) top += w[i] * b[i] * x[i], bottom += w[i] * b[i];
  return top / bottom;
}

// The u in [0,1] with rational_quadratic(x, w, u) = value, by bisection (x increasing).
double invert(const std::array<double, 3>& x, const std::array<double, 3>& w, double value) {
  double lo = 0, hi = 1;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (rational_quadratic(x, w, mid) < value ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

} // namespace

// The example nurbs_dome.json: the target cap's nodes on the rational biquadratic dome, evaluated
// here (its (p, q) depend on u and v alone, so each inverts by bisection), the source cap's on
// the bilinear saddle, the sides over the profile circle, a valid mesh.
TEST(Case_file, control_net_caps_put_the_nodes_on_their_surfaces) {
  const auto c = read_case_file<K>(case_data + "nurbs_dome.json");
  const auto result = mesh_of(c);
  EXPECT_EQ(result.report.inverted, 0u);
  EXPECT_GT(result.report.min_scaled_jacobian, 0.2);
  const int r = c.volume.levels.layers();
  const std::array<double, 3> grid = {-1, 0, 1}, weight = {1, 0.8, 1};
  const double h[3][3] = {{0, 0.5, 0}, {0.5, 1, 0.5}, {0, 0.5, 0}};
  std::size_t on_target = 0, on_source = 0, on_sides = 0;
  double worst = 0;
  for (std::size_t i = 0; i < result.mesh.points.size(); ++i) {
    const int level = result.mesh.node_level[i];
    const double t = c.volume.levels.levels<double>()[std::size_t(level)];
    const auto x = frame_coordinates(result.mesh.points[i], std::acos(-1.0) / 2 * t, 2 * t);
    const double radius = std::hypot(x[0], x[1]);
    if (level == r) {
      // The weights are w_i w_j: the surface is the rational curve along u of the rows' curves along v.
      const double u = invert(grid, weight, x[0]), v = invert(grid, weight, x[1]);
      std::array<double, 3> column;
      for (int a = 0; a < 3; ++a) column[a] = rational_quadratic({h[a][0], h[a][1], h[a][2]}, weight, v);
      const double expected = rational_quadratic(column, weight, u);
      worst = std::max(worst, std::abs(x[2] - expected));
      ++on_target;
    } else if (level == 0) {
      const double u = (x[0] + 1) / 2, v = (x[1] + 1) / 2;
      EXPECT_NEAR(x[2], 0.2 * (u * (1 - v) + v * (1 - u)), 1e-12);
      ++on_source;
    }
    if (radius > 1 - 1e-6) {
      EXPECT_NEAR(radius, 1.0, 1e-12);  // the sides are the profile swept, whatever the caps
      ++on_sides;
    }
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(on_target, 100u);
  EXPECT_EQ(on_source, on_target);
  EXPECT_EQ(on_sides, 32u * (std::size_t(r) + 1));
}

// A barrel vault as the target cap of a square prism: a NURBS of degree 2 along p, two 45-degree
// rational arcs joined at a double knot, of the circle p^2 + (h + 1)^2 = 2; linear along q. Its
// nodes lie on the circle, the sides stay over the square, the volume is 6 + pi.
TEST(Case_file, a_nurbs_barrel_vault_is_exact_on_its_circle_and_encloses_six_plus_pi) {
  const double pi = std::acos(-1.0), R = std::sqrt(2.0), alpha = pi / 8;
  json control = json::array(), weights = json::array();
  for (int i = 0; i < 5; ++i) {
    const double angle = 3 * pi / 4 - i * pi / 8;  // from 135 to 45 degrees
    const double distance = i % 2 ? R / std::cos(alpha) : R;
    const double p = distance * std::cos(angle), h = -1 + distance * std::sin(angle);
    control.push_back({{p, -1, h}, {p, 1, h}});
    const double w = i % 2 ? std::cos(alpha) : 1;
    weights.push_back({w, w});
  }
  json j = json::parse(R"({
    "path": { "segment": { "from": [0, 0, 0], "to": [0, 0, 2] } },
    "initial_normal": [1, 0, 0],
    "profile": { "outer": { "polygon": { "vertices": [[-1, -1], [1, -1], [1, 1], [-1, 1]], "segments": 12 } } },
    "layers": 8,
    "mesher": { "structured": {} }
  })");
  j["caps"]["target_surface"]["nurbs"] = {{"degrees", {2, 1}},
                                          {"knots", {{0, 0, 0, 0.5, 0.5, 1, 1, 1}, {0, 0, 1, 1}}},
                                          {"control", control},
                                          {"weights", weights}};
  const auto c = parse_case<K>(j, "vault.json");
  const auto result = mesh_of(c);
  EXPECT_EQ(result.report.inverted, 0u);
  const int r = c.volume.levels.layers();
  const auto levels = c.volume.levels.levels<double>();
  std::size_t on_sides = 0;
  for (std::size_t i = 0; i < result.mesh.points.size(); ++i) {
    const int level = result.mesh.node_level[i];
    const double t = levels[std::size_t(level)];
    const auto x = frame_coordinates(result.mesh.points[i], 0, 2 * t);
    if (level == r) EXPECT_NEAR(x[0] * x[0] + (x[2] + 1) * (x[2] + 1), 2.0, 1e-12) << x[0] << " " << x[1];
    // The sides stay over the square: a node near it is on it.
    const double square = std::max(std::abs(x[0]), std::abs(x[1]));
    if (square > 1 - 1e-6) EXPECT_NEAR(square, 1.0, 1e-12);
    on_sides += square > 1 - 1e-6;
  }
  EXPECT_EQ(on_sides, 48u * std::size_t(r + 1));
  // The vault adds pi - 2 to the prism's 8. The cap's faces are chords under it: across an
  // element of width w = 1/6 the circle of radius R rises at most w^2 / (8 R) above the chord.
  const double volume = mesh_volume(result.mesh), exact = 6 + pi, w = 2.0 / 12;
  std::cout << "barrel vault: mesh volume " << volume << ", exact " << exact << "\n";
  EXPECT_GT(exact - volume, 0.0);
  EXPECT_LT(exact - volume, 4 * w * w / (8 * R));
}


// The example roof_cap.json: the triangle mesh's boundary is the profile (a square with a square
// hole, each side split where the roof's ridge meets it), its heights 0.3 (1 - |p|) lift the
// source cap; exact at every cap node, the volume 1.5 x 3.36 less the roof's 0.4464.
TEST(Case_file, a_triangle_mesh_cap_gives_the_profile_and_the_lift) {
  const auto c = read_case_file<K>(case_data + "roof_cap.json");
  ASSERT_EQ(c.volume.source.loops.size(), 2u);
  EXPECT_EQ(c.volume.chain_starts[0].size(), 6u);  // pieces
  EXPECT_EQ(c.volume.chain_starts[1].size(), 6u);
  const auto result = mesh_of(c);
  EXPECT_EQ(result.report.inverted, 0u);
  EXPECT_GT(result.report.min_scaled_jacobian, 0.2);
  const auto levels = c.volume.levels.levels<double>();
  const double pi = std::acos(-1.0);
  std::size_t on_cap = 0, on_sides = 0;
  for (std::size_t i = 0; i < result.mesh.points.size(); ++i) {
    const int level = result.mesh.node_level[i];
    const double t = levels[std::size_t(level)];
    const auto x = frame_coordinates(result.mesh.points[i], pi / 4 * t, 1.5 * t);
    const double square = std::max(std::abs(x[0]), std::abs(x[1]));
    if (level != 0 && level != 6) continue;  // inner levels: their t varies along a twisted side
    EXPECT_LT(square, 1 + 1e-12);
    EXPECT_GT(square, 0.4 - 1e-12);
    on_sides += std::abs(square - 1) < 1e-12 || std::abs(square - 0.4) < 1e-12;
    // The source cap is the roof, the target flat.
    EXPECT_NEAR(x[2], level == 0 ? 0.3 * (1 - std::abs(x[0])) : 0.0, 1e-12) << "level " << level;
    on_cap += level == 0;
  }
  EXPECT_GT(on_cap, 300u);
  EXPECT_EQ(on_sides, 2 * (c.volume.source.loops[0].size() + c.volume.source.loops[1].size()));
  // The flat plate of the same loops: the roof takes its 0.4464 off.
  json flat = internal_json(case_data + "roof_cap.json");
  flat.erase("caps");
  flat["profile"] = json::parse(R"({
    "outer": { "polygon": { "vertices": [[-1, -1], [0, -1], [1, -1], [1, 1], [0, 1], [-1, 1]] } },
    "holes": [{ "polygon": { "vertices": [[-0.4, -0.4], [0, -0.4], [0.4, -0.4], [0.4, 0.4], [0, 0.4], [-0.4, 0.4]] } }]
  })");
  const auto flat_case = parse_case<K>(flat, "flat.json");
  for (std::size_t l = 0; l < 2; ++l) EXPECT_EQ(flat_case.volume.source.loops[l].size(), c.volume.source.loops[l].size());
  const double volume = mesh_volume(result.mesh), flat_volume = mesh_volume(mesh_of(flat_case).mesh);
  std::cout << "roof cap: mesh volume " << volume << ", flat " << flat_volume << ", difference " << flat_volume - volume
            << ", exact 0.4464\n";
  EXPECT_NEAR(flat_volume, 1.5 * 3.36, 0.01 * 1.5 * 3.36);
  // Faces across the ridge (slopes +-0.3, length 1.2) cut under it: a chord of length at most
  // 2 w, w = 0.1 the element size, leaves at most 0.3 (2 w)^2 / 4 a unit of ridge.
  EXPECT_GT(0.4464 - (flat_volume - volume), 0.0);
  EXPECT_LT(0.4464 - (flat_volume - volume), 1.2 * 0.3 * (0.2 * 0.2) / 4);
}

TEST(Case_file, bad_control_nets_and_cap_meshes_name_the_field) {
  json j = base_case();
  j["caps"] = json::parse(R"({"source_height": "p", "source_surface": {"bezier": {"control": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]]}}})");
  EXPECT_EQ(error_of(j), "/caps: give at most one of source_height, source_surface, source_mesh for the source cap, got "
                         "source_height, source_surface");
  j["caps"] = json::parse(R"({"target_surface": {"bezier": {"control": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0]]]}}})");
  EXPECT_EQ(error_of(j), "/caps/target_surface/bezier/control/1: needs at least 2 control points [p, q, h] (along v), got 1");
  j["caps"] = json::parse(R"({"target_surface": {"bezier": {"control": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 0.5, 0], [1, 1, 0]]]}}})");
  EXPECT_EQ(error_of(j), "/caps/target_surface/bezier/control/1: expected 2 control points like row 0, got 3");
  j["caps"] = json::parse(R"({"target_surface": {"spline": {}}})");
  EXPECT_EQ(error_of(j), "/caps/target_surface: unknown key 'spline'; expected one of bezier, nurbs");

  // A net whose p runs back (folds) and one whose p stands still at an end (vertical).
  j["caps"] = json::parse(R"({"target_surface": {"bezier": {"control": [[[-1, -1, 0], [-1, 1, 0]], [[1.8, -1, 0], [1.8, 1, 0]], [[1, -1, 0], [1, 1, 0]]]}}})");
  EXPECT_EQ(error_of(j), "/caps/target_surface/bezier: Bezier net: the surface folds over (p, q): its (p, q) Jacobian has "
                         "one sign at (u, v) = (0.000000, 0.000000) and the other at (0.781250, 0.000000); a cap must be "
                         "a graph h(p, q)");
  j["caps"]["target_surface"]["bezier"]["control"][1] = json::parse("[[-1, -1, 0], [-1, 1, 0]]");
  EXPECT_EQ(error_of(j), "/caps/target_surface/bezier: Bezier net: the surface is vertical or singular over (p, q) at "
                         "(u, v) = (0.000000, 0.000000) (its (p, q) Jacobian vanishes); a cap must be a graph h(p, q)");
  // A net that does not reach over the profile (the unit circle).
  j["caps"] = json::parse(R"({"target_surface": {"bezier": {"control": [[[-0.5, -0.5, 0], [-0.5, 0.5, 0]], [[0.5, -0.5, 0], [0.5, 0.5, 0]]]}}})");
  EXPECT_EQ(error_of(j),
            "/caps/target_surface: profile sweep: the target cap does not reach over the outer loop, piece 0, at (p, q) = "
            "(1, 0); a cap given by a surface or a mesh must lie over the whole profile");

  const json net = json::parse(R"([[[-1, -1, 0], [-1, 1, 0]], [[0, -1, 0], [0, 1, 0]], [[1, -1, 0], [1, 1, 0]]])");
  const auto nurbs = [&](const std::string& fields) {
    json n = json::parse(fields);
    if (!n.contains("control")) n["control"] = net;
    json k = base_case();
    k["caps"]["source_surface"]["nurbs"] = n;
    return error_of(k);
  };
  EXPECT_EQ(nurbs(R"({"degrees": [3, 1], "knots": [[0, 0, 0, 1, 1, 1], [0, 0, 1, 1]]})"),
            "/caps/source_surface/nurbs/degrees/0: degree 3 along u (rows of the net) needs at least 4 control points that "
            "way, got 3");
  EXPECT_EQ(nurbs(R"({"degrees": [2, 1], "knots": [[0, 0, 0, 1, 1], [0, 0, 1, 1]]})"),
            "/caps/source_surface/nurbs/knots/0: expected 6 knots along u (rows of the net) (control points 3 + degree 2 + "
            "1), got 5");
  EXPECT_EQ(nurbs(R"({"degrees": [2, 1], "knots": [[0, 0, 0, 1, 1, 1], [0, 1, 0.5, 1]]})"),
            "/caps/source_surface/nurbs/knots/1/2: the knots must not decrease: 0.5 after 1");
  EXPECT_EQ(nurbs(R"({"degrees": [2, 1], "knots": [[0, 0, 0, 1, 1, 1], [0, 1, 1, 1]]})"),
            "/caps/source_surface/nurbs/knots/1: knots 1 to 2 are equal: the net has no domain along v (points of a row)");
  EXPECT_EQ(nurbs(R"({"degrees": [2, 1], "knots": [[0, 0, 0, 1, 1, 1], [0, 0, 1, 1]], "weights": [[1, 1], [1, 0], [1, 1]]})"),
            "/caps/source_surface/nurbs/weights/1/1: must be positive, got 0");
  EXPECT_EQ(nurbs(R"({"degrees": [2, 1], "knots": [[0, 0, 0, 1, 1, 1], [0, 0, 1, 1]], "weights": [[1, 1], [1, 1]]})"),
            "/caps/source_surface/nurbs/weights: expected 3 rows of weights like the control net, got an array of 2");
  EXPECT_EQ(nurbs(R"({"degrees": [2, 1], "knots": [[0, 0, 0, 1, 1, 1], [0, 0, 1, 1]], "weights": [[1, 1], [1], [1, 1]]})"),
            "/caps/source_surface/nurbs/weights/1: expected 2 weights like the control net's row, got an array of 1");
  EXPECT_EQ(nurbs(R"({"degrees": [2, 1], "knots": [[0, 0, 0, 1, 1, 1]]})"),
            "/caps/source_surface/nurbs/knots: expected [knots along u, knots along v], got an array");

  // Triangle-mesh caps: the file (relative to the case file), the profile given twice, a mesh
  // that is not a graph over (p, q).
  j = base_case();
  j["caps"] = {{"source_mesh", "no_such_cap.off"}};
  j.erase("profile");
  const std::string missing = scratch_file("no_such_cap.off").string();
  EXPECT_EQ(error_of(j), "/caps/source_mesh: cannot read '" + missing + "': No such file or directory");
  j["caps"]["source_mesh"] = case_data + "roof_with_hole.off";
  j["profile"] = base_case()["profile"];
  EXPECT_EQ(error_of(j), "/profile: give either a profile or caps/source_mesh, whose boundary is the profile, not both");
  j = base_case();
  j["caps"] = {{"target_mesh", case_data + "roof_with_hole.off"}};
  j["profile"]["outer"]["circle"]["radius"] = 1.2;  // beyond the roof's square
  EXPECT_EQ(error_of(j), "/caps/target_mesh: profile sweep: the target cap does not reach over the outer loop, piece 0, "
                         "at (p, q) = (1.2, 0); a cap given by a surface or a mesh must lie over the whole profile");
  j["profile"]["outer"]["circle"]["radius"] = 1;
  const fs::path folded = scratch_file("folded_cap.off");
  std::ofstream(folded) << "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0.2 0.2 1\n3 0 1 2\n3 1 3 2\n";
  j["caps"] = {{"target_mesh", "folded_cap.off"}};  // next to bad.json
  EXPECT_EQ(error_of(j), "/caps/target_mesh: '" + folded.string() + "': face 1 folds over (p, q): its projection runs "
                         "the other way round from face 0's; a cap mesh must be a graph h(p, q)");
  const std::string closed = source_dir + "/test/data/caps/closed_tetrahedron.off";
  j["caps"] = {{"target_mesh", closed}};
  EXPECT_EQ(error_of(j), "/caps/target_mesh: '" + closed + "': the mesh is a closed surface (it has no boundary); a cap "
                         "must be a disk, possibly with holes");
  j["caps"] = {{"target_mesh", ""}};
  EXPECT_EQ(error_of(j), "/caps/target_mesh: must not be empty");
}

// cases/examples/ holds case files that show the vocabulary (not built-in cases): each meshes
// through the tool, passes the quality gate, and has no inverted hex nor crossing boundary.
TEST(Case_file_examples, EveryExampleMeshesAndPassesTheGate) {
  const fs::path dir = fs::path(SWEEP_MESHER_3_SOURCE_DIR) / "cases" / "examples";
  std::size_t examples = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().filename().string());
    ++examples;
    const fs::path report = test_support::scratch_file("case_examples", entry.path().stem().string() + ".json");
    const auto r = test_support::run_tool(test_support::shell_quote(entry.path().string()) + " --quiet --report " +
                                          report.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const json j = json::parse(test_support::read_file(report.string()));
    EXPECT_TRUE(j.at("passes_quality_gate").get<bool>());
    EXPECT_EQ(j.at("inverted").get<std::size_t>(), 0u);
    EXPECT_EQ(j.at("boundary_intersections").get<std::size_t>(), 0u);
  }
  EXPECT_GE(examples, 2u);
}
