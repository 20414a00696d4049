// SPDX-License-Identifier: GPL-3.0-or-later
// A catalogue of bad inputs, each with the error code and message it must give: loops, quad
// and triangle meshes, level distributions, case files, folding caps and sweeps, and the
// sweep_mesh tool (exit status, message naming the file, no partial output).
#include <Sweep_mesher_3/Cap_3.h>
#include <Sweep_mesher_3/IO/Quad_mesh_OFF.h>
#include <Sweep_mesher_3/IO/read_triangle_mesh.h>
#include <Sweep_mesher_3/Least_squares_affine_map.h>
#include <Sweep_mesher_3/Level_distribution.h>
#include <Sweep_mesher_3/Quad_mesh.h>
#include <Sweep_mesher_3/project_cap_mesh.h>
#include <Sweep_mesher_3/sweep.h>
#include <Sweep_mesher_3/surfaces/Function_surface_3.h>

#include <sweep_mesh/read_case_file.h>
#include <sweep_mesh/Sweep_case.h>
#include <sweep_mesh/Builtin_cases.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>
#include <array>
#include <sstream>
#include "test_support.h"
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

using namespace Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_2 = K::Point_2;
using Loops = std::vector<std::vector<Point_2>>;
namespace fs = std::filesystem;

namespace {

using test_support::expect_error;
using test_support::run_tool;

const double not_a_number = std::numeric_limits<double>::quiet_NaN();
const double infinity = std::numeric_limits<double>::infinity();

// The counter-clockwise boundary of [0,n]^2 through the integer points, from (0,0).
std::vector<Point_2> ring(int n) {
  std::vector<Point_2> r;
  for (int i = 0; i < n; ++i) r.emplace_back(i, 0);
  for (int j = 0; j < n; ++j) r.emplace_back(n, j);
  for (int i = n; i > 0; --i) r.emplace_back(i, n);
  for (int j = n; j > 0; --j) r.emplace_back(0, j);
  return r;
}

std::vector<Point_2> square(double x, double y, double h, bool clockwise = false) {
  std::vector<Point_2> s{{x, y}, {x + h, y}, {x + h, y + h}, {x, y + h}};
  if (clockwise) std::reverse(s.begin() + 1, s.end());
  return s;
}

// The n x n quad grid on [0,n]^2 in the plane z = 0 with (u,v) = (x,y), faces counter-clockwise.
Quad_mesh<K> grid(int n) {
  Quad_mesh<K> mesh;
  auto uv = uv_map<K>(mesh);
  std::vector<Quad_mesh<K>::Vertex_index> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      v.push_back(mesh.add_vertex(K::Point_3(i, j, 0)));
      uv[v.back()] = Point_2(i, j);
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      mesh.add_face(v[j * (n + 1) + i], v[j * (n + 1) + i + 1], v[(j + 1) * (n + 1) + i + 1], v[(j + 1) * (n + 1) + i]);
  return mesh;
}

fs::path scratch_dir() { return test_support::scratch_directory("sweep_bad_inputs"); }

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path path = scratch_dir() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string off_file(const std::string& text) {
  return write_file("mesh.off", text).string();
}

// Every file in `dir` (none may be left behind by a failed write).
std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

// A small valid case: a square profile swept 1 up, structured cap, 2 layers.
nlohmann::json base_case() {
  return nlohmann::json::parse(R"({
    "path": { "segment": { "from": [0, 0, 0], "to": [0, 0, 1] } },
    "profile": { "outer": { "polygon": { "vertices": [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]], "segments": 2 } } },
    "layers": 2,
    "mesher": { "structured": {} }
  })");
}

// A quarter arc of radius 1 about the z-axis with a circular profile of `radius`.
nlohmann::json arc_case(double radius) {
  nlohmann::json j = base_case();
  j["path"] = nlohmann::json::parse(
      R"({ "arc": { "centre": [0, 0, 0], "start": [1, 0, 0], "axis": [0, 0, 1], "angle_degrees": 90 } })");
  j["profile"] = {{"outer", {{"circle", {{"radius", radius}, {"segments", 16}}}}}};
  j["mesher"] = nlohmann::json::parse(R"({ "unstructured": { "element_size": 0.2 } })");
  return j;
}

} // namespace

// ---------------------------------------------------------------- loops (Cap_3.h)

TEST(BadLoops, DifferentLoopCounts) {
  expect_error([] { check_loop_correspondence<K>({square(0, 0, 4), square(1, 1, 1, true)}, {square(0, 0, 4)}); },
               Error_code::loop_mismatch, "the source cap has 2 boundary loops, the target cap 1");
}

TEST(BadLoops, DifferentNodeCounts) {
  Loops target{square(0, 0, 4)};
  target[0].insert(target[0].begin() + 1, Point_2(2, 0));
  expect_error([&] { check_loop_correspondence<K>({square(0, 0, 4)}, target); }, Error_code::loop_mismatch,
               "outer loop: the source has 4 nodes, the target 5");
}

TEST(BadLoops, OppositeOrientation) {
  expect_error([] { check_loop_correspondence<K>({square(0, 0, 1)}, {square(0, 0, 1, true)}); },
               Error_code::loop_mismatch, "run in opposite directions");
}

TEST(BadLoops, HoleRunningLikeTheOuterLoop) {
  const Loops loops{square(0, 0, 4), square(1, 1, 1)};
  expect_error([&] { check_loop_correspondence<K>(loops, loops); }, Error_code::loop_mismatch,
               "hole loop 1 runs in the same direction as the outer loop");
}

TEST(BadLoops, CollinearLoopEnclosesNoArea) {
  const Loops line{{Point_2(0, 0), Point_2(1, 1), Point_2(2, 2), Point_2(3, 3)}};
  expect_error([&] { check_loop_correspondence<K>(line, line); }, Error_code::loop_mismatch, "encloses no area");
}

TEST(BadLoops, CollinearPointsMakeTheLeastSquaresMapSingular) {
  const std::vector<Point_2> line{Point_2(0, 0), Point_2(1, 1), Point_2(2, 2), Point_2(3, 3)};
  expect_error([&] { fit_affine_map_2<K>(line, square(0, 0, 1)); }, Error_code::degenerate_loops, "line");
}

TEST(BadLoops, FewerThanThreeNodes) {
  const Loops two{{Point_2(0, 0), Point_2(1, 0)}};
  expect_error([&] { check_loop_correspondence<K>(two, two); }, Error_code::loop_mismatch, "fewer than 3 nodes");
}

TEST(BadLoops, NaNNode) {
  Loops target{square(0, 0, 1)};
  target[0][2] = Point_2(not_a_number, 1);
  expect_error([&] { check_loop_correspondence<K>({square(0, 0, 1)}, target); }, Error_code::loop_mismatch,
               "outer loop of the target cap has a NaN or infinite co-ordinate");
}

TEST(BadLoops, InfiniteNode) {
  Loops source{square(0, 0, 1)};
  source[0][1] = Point_2(1, infinity);
  expect_error([&] { check_loop_correspondence<K>(source, {square(0, 0, 1)}); }, Error_code::loop_mismatch,
               "outer loop of the source cap has a NaN or infinite co-ordinate");
}

TEST(BadLoops, NoLoopAtAll) {
  expect_error([] { check_loop_correspondence<K>({}, {}); }, Error_code::loop_mismatch, "no boundary loop");
}

// ---------------------------------------------------------------- matching a quad mesh to loops

TEST(BadMatch, MeshHasOneLoopCapHasTwo) {
  expect_error([] { match_boundary_loops<K>(grid(4), {ring(4), square(1, 1, 1, true)}); }, Error_code::loop_mismatch,
               "the quad mesh has 1 boundary loops, the cap has 2");
}

TEST(BadMatch, ReversedLoop) {
  auto loop = ring(4);
  std::reverse(loop.begin() + 1, loop.end());
  expect_error([&] { match_boundary_loops<K>(grid(4), {loop}); }, Error_code::loop_mismatch,
               "does not pass through it in order");
}

TEST(BadMatch, LoopOffTheMesh) {
  auto loop = ring(4);
  for (auto& p : loop) p = Point_2(p.x() + 10, p.y());
  expect_error([&] { match_boundary_loops<K>(grid(4), {loop}); }, Error_code::loop_mismatch,
               "no boundary vertex of the quad mesh lies at its first node");
}

TEST(BadMatch, CoarserLoop) {
  auto loop = ring(2);
  for (auto& p : loop) p = Point_2(2 * p.x(), 2 * p.y());
  expect_error([&] { match_boundary_loops<K>(grid(4), {loop}); }, Error_code::loop_mismatch,
               "cap loop 0 has 8 nodes, the quad mesh's boundary loop through its first node has 16");
}

// Found by fuzz_loop_matching: an empty loop was read at loops[l][0].
TEST(BadMatch, EmptyLoop) {
  expect_error([] { match_boundary_loops<K>(grid(4), {std::vector<Point_2>{}}); }, Error_code::loop_mismatch,
               "cap loop 0 has no nodes");
}

TEST(BadMatch, MeshWithoutUv) {
  Quad_mesh<K> mesh;
  const auto a = mesh.add_vertex(K::Point_3(0, 0, 0)), b = mesh.add_vertex(K::Point_3(1, 0, 0));
  const auto c = mesh.add_vertex(K::Point_3(1, 1, 0)), d = mesh.add_vertex(K::Point_3(0, 1, 0));
  mesh.add_face(a, b, c, d);
  expect_error([&] { match_boundary_loops<K>(mesh, {square(0, 0, 1)}); }, Error_code::invalid_mesh, "no (u,v) map");
}

// ---------------------------------------------------------------- quad meshes in OFF files

TEST(BadQuadOff, MissingFile) {
  expect_error([] { read_quad_mesh_off<K>((scratch_dir() / "no_such.off").string()); }, Error_code::io_error,
               "cannot read");
}

TEST(BadQuadOff, EmptyFile) {
  expect_error([] { read_quad_mesh_off<K>(off_file("")); }, Error_code::parse_error, "the file is empty");
}

TEST(BadQuadOff, NotAnOffHeader) {
  expect_error([] { read_quad_mesh_off<K>(off_file("PLY\n4 1 0\n")); }, Error_code::parse_error,
               "not an OFF file: it starts with 'PLY'");
}

TEST(BadQuadOff, TruncatedVertices) {
  expect_error([] { read_quad_mesh_off<K>(off_file("OFF\n4 1 0\n0 0 0\n1 0 0\n")); },
               Error_code::parse_error, "the file ends after 2 of 4 vertices");
}

TEST(BadQuadOff, TruncatedFaces) {
  expect_error([] { read_quad_mesh_off<K>(off_file("OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n")); },
               Error_code::parse_error, "the file ends after 1 of 2 faces");
}

// A header that claims more vertices than memory holds must not reserve them.
TEST(BadQuadOff, HugeVertexCount) {
  expect_error([] { read_quad_mesh_off<K>(off_file("OFF\n999999999999999 1 0\n0 0 0\n")); },
               Error_code::parse_error, "the file ends after 1 of 999999999999999 vertices");
}

TEST(BadQuadOff, NegativeCount) {
  expect_error([] { read_quad_mesh_off<K>(off_file("OFF\n-4 1 0\n")); }, Error_code::parse_error,
               "negative vertex or face count");
}

TEST(BadQuadOff, FaceIndexOutOfRange) {
  expect_error([] { read_quad_mesh_off<K>(off_file("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 7\n")); },
               Error_code::parse_error, "face 0 refers to vertex 7, outside 0..3");
}

TEST(BadQuadOff, TriangleFace) {
  expect_error([] { read_quad_mesh_off<K>(off_file("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")); },
               Error_code::parse_error, "face 0 has 3 vertices; only quadrilaterals are accepted");
}

TEST(BadQuadOff, NaNCoordinate) {
  expect_error([] { read_quad_mesh_off<K>(off_file("OFF\n4 1 0\n0 0 0\n1 nan 0\n1 1 0\n0 1 0\n4 0 1 2 3\n")); },
               Error_code::parse_error, "vertex 1's y is NaN or infinite");
}

TEST(BadQuadOff, InfiniteUv) {
  expect_error([] { read_quad_mesh_off<K>(off_file(
                        "STOFF\n4 1 0\n0 0 0 0 0\n1 0 0 1 0\n1 1 0 inf 1\n0 1 0 0 1\n4 0 1 2 3\n")); },
               Error_code::parse_error, "vertex 2's u is NaN or infinite");
}

TEST(BadQuadOff, EdgeWithThreeFaces) {
  // Faces 0, 1 and 2 all contain the edge (0, 1).
  expect_error([] { read_quad_mesh_off<K>(off_file(
                        "OFF\n8 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n1 -1 0\n0 -1 0\n1 0 1\n0 0 1\n"
                        "4 0 1 2 3\n4 1 0 5 4\n4 0 1 6 7\n")); },
               Error_code::parse_error, "face 2 makes the mesh non-manifold");
}

TEST(BadQuadOff, PinchedVertex) {
  // Two quads touching at vertex 2 only.
  expect_error([] { read_quad_mesh_off<K>(off_file(
                        "OFF\n7 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 1 0\n2 2 0\n1 2 0\n4 0 1 2 3\n4 2 4 5 6\n")); },
               Error_code::parse_error, "vertex 2 is non-manifold");
}

TEST(BadQuadOff, NonNumericToken) {
  expect_error([] { read_quad_mesh_off<K>(off_file("OFF\nfour 1 0\n")); }, Error_code::parse_error,
               "expected an integer for the vertex count, found 'four'");
}

// ---------------------------------------------------------------- triangle-mesh caps

TEST(BadTriangleCap, ClosedSurface) {
  const auto path = write_file("tetrahedron.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
  expect_error([&] { read_triangle_mesh<K>(path.string()); }, Error_code::invalid_mesh, "closed surface");
}

TEST(BadTriangleCap, TwoPieces) {
  const auto path = write_file("two.off", "OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n5 0 0\n6 0 0\n5 1 0\n3 0 1 2\n3 3 4 5\n");
  expect_error([&] { read_triangle_mesh<K>(path.string()); }, Error_code::invalid_mesh, "2 connected components");
}

TEST(BadTriangleCap, BowTieVertex) {
  const auto path = write_file("bowtie.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n2 1 0\n2 2 0\n3 0 1 2\n3 2 3 4\n");
  expect_error([&] { read_triangle_mesh<K>(path.string()); }, Error_code::invalid_mesh, "non-manifold");
}

TEST(BadTriangleCap, DegenerateTriangle) {
  const auto path = write_file("flat.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n3 0 1 2\n3 1 0 3\n");
  expect_error([&] { read_triangle_mesh<K>(path.string()); }, Error_code::invalid_mesh, "collinear");
}

TEST(BadTriangleCap, UnknownFormat) {
  const auto path = write_file("cap.xyz", "0 0 0\n");
  expect_error([&] { read_triangle_mesh<K>(path.string()); }, Error_code::invalid_argument, "unknown mesh format 'xyz'");
}

// ---------------------------------------------------------------- level distributions

TEST(BadLevels, ZeroLayers) {
  expect_error([] { Level_distribution::uniform(0); }, Error_code::invalid_argument,
               "the number of layers must be at least 1, got 0");
}

TEST(BadLevels, NegativeLayers) {
  expect_error([] { Level_distribution::geometric(-3, 1.2); }, Error_code::invalid_argument, "got -3");
}

TEST(BadLevels, NaNRatio) {
  expect_error([] { Level_distribution::geometric(4, not_a_number); }, Error_code::invalid_argument, "ratio must be a positive");
}

TEST(BadLevels, GivenLevelsThatDoNotIncrease) {
  expect_error([] { Level_distribution::given({0, 0.5, 0.5, 1}); }, Error_code::invalid_argument,
               "level 2 does not increase");
}

TEST(BadLevels, GivenLevelsNotEndingAtOne) {
  expect_error([] { Level_distribution::given({0, 0.5, 0.9}); }, Error_code::invalid_argument, "the last 1");
}

// ---------------------------------------------------------------- case files (parse_case)

TEST(BadCaseFile, TheBaseCaseIsValid) {
  const auto c = parse_case<K>(base_case(), "base.json");
  ASSERT_EQ(c.volume.source.loops.size(), 1u);
  EXPECT_EQ(c.volume.source.loops[0].size(), 8u);
  EXPECT_EQ(c.volume.levels.layers(), 2);
}

TEST(BadCaseFile, MissingPath) {
  auto j = base_case();
  j.erase("path");
  expect_error([&] { parse_case<K>(j, "c.json"); }, Error_code::parse_error, "c.json: /path");
}

TEST(BadCaseFile, MistypedLayers) {
  auto j = base_case();
  j["layers"] = "eight";
  expect_error([&] { parse_case<K>(j, "c.json"); }, Error_code::parse_error, "c.json: /layers: expected an integer");
}

TEST(BadCaseFile, ZeroLayers) {
  auto j = base_case();
  j["layers"] = 0;
  expect_error([&] { parse_case<K>(j, "c.json"); }, Error_code::parse_error, "/layers: must be at least 1, got 0");
}

TEST(BadCaseFile, NegativeRadius) {
  auto j = arc_case(0.3);
  j["profile"]["outer"]["circle"]["radius"] = -1;
  expect_error([&] { parse_case<K>(j, "c.json"); }, Error_code::parse_error, "/profile/outer/circle/radius");
}

TEST(BadCaseFile, MisspeltKey) {
  auto j = base_case();
  j["layer"] = 3;
  expect_error([&] { parse_case<K>(j, "c.json"); }, Error_code::parse_error, "layer");
}

TEST(BadCaseFile, ZeroLengthSegment) {
  auto j = base_case();
  j["path"]["segment"]["to"] = {0, 0, 0};
  expect_error([&] { parse_case<K>(j, "c.json"); }, Error_code::parse_error, "zero length");
}

TEST(BadCaseFile, PathPointOfTwoCoordinates) {
  auto j = base_case();
  j["path"]["segment"]["to"] = {0, 1};
  expect_error([&] { parse_case<K>(j, "c.json"); }, Error_code::parse_error, "/path/segment/to");
}

// nlohmann throws out_of_range, not parse_error, for a number that overflows a double.
TEST(BadCaseFile, NumberThatOverflows) {
  std::string text = base_case().dump();
  text.replace(text.find("\"layers\":2"), 10, "\"layers\":2,\"element_size\":1e999");
  const auto path = write_file("huge.json", text);
  expect_error([&] { read_case_file<K>(path.string()); }, Error_code::parse_error, "huge.json: number overflow parsing '1e999'");
}

TEST(BadCaseFile, EmptyFile) {
  const auto path = write_file("empty.json", "");
  expect_error([&] { read_case_file<K>(path.string()); }, Error_code::parse_error, "empty.json: parse error");
}

TEST(BadCaseFile, TruncatedFile) {
  const std::string text = base_case().dump();
  const auto path = write_file("truncated.json", text.substr(0, text.size() / 2));
  expect_error([&] { read_case_file<K>(path.string()); }, Error_code::parse_error, "truncated.json: parse error");
}

// ---------------------------------------------------------------- sweeps and caps that fold

// A profile of radius 1.5 on an arc of radius 1: the inner side passes the centre of curvature.
TEST(Folding, ProfileWiderThanThePathsRadiusOfCurvature) {
  expect_error([] { parse_case<K>(arc_case(1.5), "c.json"); }, Error_code::parse_error,
               "towards the path's centre of curvature, whose radius there is 1.0");
  EXPECT_NO_THROW(parse_case<K>(arc_case(0.9), "c.json"));
}

namespace {

// The surface folded in (u,v) over the bounding box of its first loop: u + 0.3 w sin(2 pi s)
// sin(pi t) for (s,t) in the box's [0,1]^2, which is u on the box's boundary (so the loops
// and the sides still fit) but runs backwards (du < 0) in the middle.
Function_surface_3<K> folded(const Function_surface_3<K>& surface, const std::vector<Point_2>& loop) {
  double u0 = infinity, u1 = -infinity, v0 = infinity, v1 = -infinity;
  for (const auto& p : loop) {
    u0 = std::min(u0, p.x()); u1 = std::max(u1, p.x());
    v0 = std::min(v0, p.y()); v1 = std::max(v1, p.y());
  }
  const double pi = std::acos(-1.0);
  return Function_surface_3<K>(
      [=](double u, double v) {
        const double s = (u - u0) / (u1 - u0), t = (v - v0) / (v1 - v0);
        const bool inside = s > 0 && s < 1 && t > 0 && t < 1;
        return surface(inside ? u + 0.3 * (u1 - u0) * std::sin(2 * pi * s) * std::sin(pi * t) : u, v);
      },
      surface.domain());
}

Sweep_case<K> square_case() {
  auto j = base_case();
  j["profile"]["outer"]["polygon"]["segments"] = 8;
  return parse_case<K>(j, "square.json");
}

// A helix of radius 2 about z, 1.5 turns, with a circular profile of radius 0.5: turns
// `pitch` apart overlap when pitch < 1. The frame's curvature test passes (radius 2.03).
nlohmann::json helix_case(double pitch) {
  auto j = base_case();
  j["path"] = {{"helix", {{"axis_point", {0, 0, 0}}, {"axis", {0, 0, 1}}, {"start", {2, 0, 0}},
                          {"pitch", pitch}, {"angle_degrees", 540}}}};
  j["profile"] = {{"outer", {{"circle", {{"radius", 0.5}, {"segments", 12}}}}}};
  j["mesher"] = nlohmann::json::parse(R"({ "unstructured": { "element_size": 0.25 } })");
  j["layers"] = 60;
  return j;
}

} // namespace

TEST(Folding, TargetCapSurfaceThatFoldsOver) {
  Sweep_case<K> c = square_case();
  c.volume.target.surface = folded(c.volume.target.surface, c.volume.target.loops[0]);
  const auto source = mesh_source_cap(c);
  expect_error([&] { sweep<K>(c.volume, source); }, Error_code::invalid_surface,
               "the target cap's surface folds over between (u,v) = ");
  expect_error([&] { sweep<K>(c.volume, source, parameters::method(Sweep_method::paper)); }, Error_code::invalid_surface,
               "its normal du x dv reverses there");
}

TEST(Folding, SourceCapSurfaceThatFoldsOver) {
  Sweep_case<K> c = square_case();
  c.volume.source.surface = folded(c.volume.source.surface, c.volume.source.loops[0]);
  const auto source = mesh_source_cap(c);
  expect_error([&] { sweep<K>(c.volume, source); }, Error_code::invalid_surface,
               "the source cap's surface folds over");
}

// A steep ridge turns the normal by more than 90 degrees between neighbouring nodes of a
// coarse grid, but the surface is a graph and does not fold: the bisection tells the two apart.
TEST(Folding, SteepButRegularSurfaceIsNotAFold) {
  const int n = 8;
  const double pi = std::acos(-1.0);
  const Parameter_domain<double> domain{0, double(n), 0, double(n)};
  const Function_surface_3<K> ridge([=](double u, double v) { return K::Point_3(u, v, 40 * std::sin(3 * pi * u / n)); }, domain);
  EXPECT_NO_THROW(check_surface_does_not_fold<K>(grid(n), ridge, "target"));
  const Function_surface_3<K> fold(
      [=](double u, double v) { return K::Point_3(u + 0.3 * n * std::sin(2 * pi * u / n) * std::sin(pi * v / n), v, 0); },
      domain);
  expect_error([&] { check_surface_does_not_fold<K>(grid(n), fold, "target"); }, Error_code::invalid_surface,
               "the target cap's surface folds over between (u,v) = ");
}

TEST(Folding, UnfoldedSquareSweepsCleanly) {
  const Sweep_case<K> c = square_case();
  const auto result = sweep<K>(c.volume, mesh_source_cap(c));
  EXPECT_EQ(result.report.inverted, 0u);
  EXPECT_EQ(result.boundary.intersecting_pairs, 0u);
  // 8 x 8 quads on each cap, 32 border edges x 2 layers.
  EXPECT_EQ(result.boundary.faces, 2u * 64 + 2u * 32);
}

TEST(Folding, HelixWhoseTurnsOverlap) {
  const auto overlapping = parse_case<K>(helix_case(0.6), "helix.json");
  const auto result = sweep<K>(overlapping.volume, mesh_source_cap(overlapping));
  EXPECT_EQ(result.report.inverted, 0u) << "the overlap is made of valid hexes: only the boundary shows it";
  EXPECT_GT(result.boundary.intersecting_pairs, 0u);
  ASSERT_FALSE(result.boundary.intersections.empty());
  // The pairs found lie a turn apart (20 of the 60 layers), never in neighbouring layers.
  for (const auto& [a, b] : result.boundary.intersections)
    EXPECT_GE(std::abs(result.mesh.hex_layer[a.hex] - result.mesh.hex_layer[b.hex]), 10);
  // The boundary the sweep knows from its structure is the one found by sorting all faces.
  const Boundary_check generic = check_boundary(result.mesh);
  EXPECT_EQ(generic.faces, result.boundary.faces);
  EXPECT_EQ(generic.intersecting_pairs, result.boundary.intersecting_pairs);

  const auto apart = parse_case<K>(helix_case(1.5), "helix.json");
  const auto fine = sweep<K>(apart.volume, mesh_source_cap(apart));
  EXPECT_EQ(fine.report.inverted, 0u);
  EXPECT_EQ(fine.boundary.intersecting_pairs, 0u);
}

TEST(BadTool, SweepThatOverlapsItselfFailsTheGate) {
  const fs::path dir = scratch_dir() / "overlap";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = write_file("overlap/helix.json", helix_case(0.6).dump());
  const auto r = run_tool(file.string() + " --quiet -o " + (dir / "mesh.vtu").string());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("the mesh's boundary intersects itself"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not written"), std::string::npos) << r.err;
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"helix.json"});
}

TEST(BadTool, OutputInMissingDirectory) {
  const fs::path out = scratch_dir() / "no_such_dir" / "mesh.vtu";
  const auto r = run_tool("--case twisted_squares --quiet -o " + out.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(out.string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out.parent_path()));
}

TEST(BadTool, OutputOntoADirectoryLeavesNoTemporaryFile) {
  const fs::path dir = scratch_dir() / "out_dir";
  fs::remove_all(dir);
  fs::create_directories(dir / "mesh.vtu");
  const auto r = run_tool("--case twisted_squares --quiet -o " + (dir / "mesh.vtu").string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("cannot write '" + (dir / "mesh.vtu").string() + "'"), std::string::npos) << r.err;
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"mesh.vtu"});
  EXPECT_TRUE(fs::is_directory(dir / "mesh.vtu"));
}

TEST(BadTool, ReportInMissingDirectoryWritesNoMesh) {
  const fs::path dir = scratch_dir() / "report_case";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path report = dir / "missing" / "r.json";
  const auto r = run_tool("--case twisted_squares --quiet -o " + (dir / "mesh.vtu").string() + " --report " + report.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(report.string()), std::string::npos) << r.err;
  EXPECT_TRUE(files_in(dir).empty());
}

TEST(BadTool, UnknownOutputExtension) {
  const fs::path out = scratch_dir() / "mesh.xyz";
  const auto r = run_tool("--case twisted_squares --quiet -o " + out.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("mesh.xyz"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(BadTool, ZeroLayers) {
  const auto r = run_tool("--source-cap a.off --target-cap b.off --layers 0");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--layers: expected a count from 1 to 100000, got '0'"), std::string::npos) << r.err;
}

TEST(BadTool, MissingCaseFile) {
  const fs::path path = scratch_dir() / "no_such_case.json";
  const auto r = run_tool(path.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(path.string() + ": cannot open the case file"), std::string::npos) << r.err;
}

TEST(BadTool, CaseFileWithZeroLayersWritesNothing) {
  auto j = base_case();
  j["layers"] = 0;
  const auto path = write_file("zero_layers.json", j.dump());
  const fs::path out = scratch_dir() / "zero_layers.vtu";
  const auto r = run_tool(path.string() + " -o " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("zero_layers.json: /layers: must be at least 1"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(BadTool, ClosedTriangleCap) {
  const auto cap = write_file("closed.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
  const auto r = run_tool("--source-cap " + cap.string() + " --target-cap " + cap.string() + " --layers 2");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("closed.off"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("closed surface"), std::string::npos) << r.err;
}

TEST(BadTool, SourceMeshThatIsNotOff) {
  const auto mesh = write_file("source.off", "solid nothing\n");
  const auto r = run_tool("--case twisted_squares --source-mesh " + mesh.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("not an OFF file"), std::string::npos) << r.err;
}

// Was exit 3 ("internal error"): the JSON reader's out_of_range escaped read_case_file.
TEST(BadTool, CaseFileWithANumberThatOverflows) {
  std::string text = base_case().dump();
  text.replace(text.find("\"layers\":2"), 10, "\"layers\":2,\"element_size\":1e999");
  const auto path = write_file("overflow.json", text);
  const auto r = run_tool(path.string() + " --quiet");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("overflow.json: number overflow"), std::string::npos) << r.err;
}

// Found by fuzz_case_file: a vertex at 2.8e16 with element_size 0.081 asked for 10^17 nodes.
TEST(BadCaseFile, ElementSizeThatAsksForTooManySegments) {
  auto j = base_case();
  j["profile"]["outer"]["polygon"].erase("segments");
  j["profile"]["outer"]["polygon"]["vertices"][1] = {2.8e16, -0.5};
  j["element_size"] = 0.081;
  expect_error([&] { parse_case<K>(j, "c.json"); }, Error_code::parse_error, "asks for more than 10^7 segments");
}

// ---------------------------------------------------------------- fidelity (issue 15)

namespace {

// base_case() twisted by `degrees` in `layers` layers, 4 segments a side.
fs::path twisted_case_file(const std::string& name, int degrees, int layers) {
  nlohmann::json j = base_case();
  j["profile"]["outer"]["polygon"]["segments"] = 4;
  j["twist"] = {{"degrees", degrees}};
  j["layers"] = layers;
  return write_file(name, j.dump());
}

} // namespace

TEST(BadTwist, LayerThatTurnsByMoreThanHalfATurnIsRefusedSayingHowManyLayersWouldDo) {
  const fs::path dir = scratch_dir() / "twist270";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto r = run_tool(twisted_case_file("twist270/case.json", 270, 1).string() + " --quiet -o " +
                          (dir / "mesh.vtu").string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("'" + (dir / "case.json").string() + "', /layers: layer 0 turns by 270 degrees about the sweep (a "
                       "layer must turn by less than 180); 2 layers or more would mesh this twist"), std::string::npos) << r.err;
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"case.json"});
}

TEST(BadTwist, SideFacesFarFromTheTwistedSidesFailTheGate) {
  // 150 degrees in one layer: the straight hex edges cut deep inside the twisted volume.
  const fs::path dir = scratch_dir() / "twist150";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string file = twisted_case_file("twist150/case.json", 150, 1).string();
  const auto r = run_tool(file + " --quiet -o " + (dir / "mesh.vtu").string());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("linking-side faces of layer 0 lie"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("times their size from the true side surface (--max-deviation 0.5)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("a layer turns by up to 150 degrees"), std::string::npos) << r.err;
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"case.json"});
  // A looser bound lets the deviation through (the boundary, which crosses itself here, still
  // fails); the layers the message estimates pass the default bound.
  const auto loose = run_tool(file + " --quiet --max-deviation 100");
  EXPECT_EQ(loose.err.find("times their size"), std::string::npos) << loose.err;
  const auto at = r.err.find("about ");
  ASSERT_NE(at, std::string::npos) << r.err;
  const int layers = std::stoi(r.err.substr(at + 6));
  const auto fine = run_tool(twisted_case_file("twist150/fine.json", 150, layers).string() + " --quiet");
  EXPECT_EQ(fine.status, 0) << layers << " layers: " << fine.err;
}

TEST(BadTwist, ReportGivesTheFidelityPerLayer) {
  const fs::path report = scratch_dir() / "twist_report.json";
  const auto r = run_tool(twisted_case_file("twist60.json", 60, 3).string() + " --quiet --report " + report.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(report);
  const auto json = nlohmann::json::parse(in);
  ASSERT_EQ(json["layer_turn_degrees"].size(), 3u);
  for (const auto& turn : json["layer_turn_degrees"]) EXPECT_NEAR(turn.get<double>(), 20, 1e-6);
  ASSERT_EQ(json["side_deviation_per_layer"].size(), 3u);
  double largest = 0;
  for (const auto& d : json["side_deviation_per_layer"]) largest = std::max(largest, d.get<double>());
  EXPECT_EQ(json["max_side_deviation"].get<double>(), largest);
  EXPECT_GT(largest, 0);
  EXPECT_LT(largest, 0.5);
}

TEST(BadTool, MaxDeviationMustBePositive) {
  const auto r = run_tool("--case twisted_squares --max-deviation 0");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--max-deviation: expected a positive number, got '0'"), std::string::npos) << r.err;
}

// ---------------------------------------------------------------- honest reports (issue 15)

namespace {

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = scratch_dir() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

} // namespace

TEST(HonestReport, MeshWrittenIsTrueOnlyWhenTheMeshIsOnDisk) {
  const fs::path dir = fresh_dir("report_written");
  const auto r = run_tool("--case twisted_squares --quiet -o " + (dir / "mesh.vtu").string() + " --report " +
                          (dir / "r.json").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "mesh.vtu"));
  const auto json = read_json(dir / "r.json");
  EXPECT_TRUE(json.at("mesh_written").get<bool>());
  EXPECT_FALSE(json.contains("mesh_not_written_because"));
}

TEST(HonestReport, GateFailureSaysTheMeshWasNotWritten) {
  const fs::path dir = fresh_dir("report_gate");
  const auto r = run_tool(twisted_case_file("report_gate/case.json", 150, 1).string() + " --quiet -o " +
                          (dir / "mesh.vtu").string() + " --report " + (dir / "r.json").string());
  ASSERT_EQ(r.status, 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "mesh.vtu"));
  const auto json = read_json(dir / "r.json");
  EXPECT_FALSE(json.at("passes_quality_gate").get<bool>());
  EXPECT_FALSE(json.at("mesh_written").get<bool>());
  EXPECT_EQ(json.at("mesh_not_written_because").get<std::string>(), "the mesh fails the quality gate");
}

TEST(HonestReport, WriteErrorSaysTheMeshWasNotWrittenAndWhy) {
  const fs::path dir = fresh_dir("report_write_error");
  const fs::path out = dir / "no_such_dir" / "mesh.vtu";
  const auto r = run_tool("--case twisted_squares --quiet -o " + out.string() + " --report " + (dir / "r.json").string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(fs::exists(out.parent_path()));
  const auto json = read_json(dir / "r.json");
  EXPECT_TRUE(json.at("passes_quality_gate").get<bool>());
  EXPECT_FALSE(json.at("mesh_written").get<bool>());
  const std::string because = json.at("mesh_not_written_because").get<std::string>();
  EXPECT_EQ(because.rfind("write error: ", 0), 0u) << because;
  EXPECT_NE(because.find(out.string()), std::string::npos) << because;
}

TEST(HonestReport, ReportOntoTheMeshIsRefused) {
  const fs::path dir = fresh_dir("report_same");
  const std::string mesh = (dir / "mesh.vtu").string();
  const auto r = run_tool("--case twisted_squares --quiet -o " + mesh + " --report " + mesh);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--report and -o name the same file '" + mesh + "'"), std::string::npos) << r.err;
  EXPECT_TRUE(files_in(dir).empty());
  // The same file by another spelling.
  const auto again = run_tool("--case twisted_squares --quiet -o " + mesh + " --report " + (dir / "." / "mesh.vtu").string());
  EXPECT_EQ(again.status, 2) << again.err;
}

TEST(HonestReport, PaperMethodReportsNoSmoothing) {
  const fs::path dir = fresh_dir("report_paper");
  ASSERT_EQ(run_tool("--case twisted_squares --quiet --method paper --report " + (dir / "paper.json").string()).status, 0);
  const auto paper = read_json(dir / "paper.json");
  for (const char* field : {"smoothed_hexes", "smoothed_target_cap", "inverted_before_smoothing",
                            "min_scaled_jacobian_before_smoothing", "folded_target_quads_before_smoothing"})
    EXPECT_FALSE(paper.contains(field)) << field;
  EXPECT_TRUE(paper.contains("folded_target_quads"));
  ASSERT_EQ(run_tool("--case twisted_squares --quiet --report " + (dir / "corrected.json").string()).status, 0);
  const auto corrected = read_json(dir / "corrected.json");
  EXPECT_TRUE(corrected.contains("smoothed_hexes"));
  // Counts before smoothing only when there was smoothing.
  EXPECT_EQ(corrected.contains("inverted_before_smoothing"), corrected.at("smoothed_hexes").get<bool>());
}

TEST(BadTool, OutputOntoAnExistingDirectoryIsNamedAsOne) {
  const fs::path dir = fresh_dir("out_is_dir");
  const auto r = run_tool("--case twisted_squares --quiet -o " + dir.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("cannot write '" + dir.string() + "': is a directory"), std::string::npos) << r.err;
  EXPECT_TRUE(files_in(dir).empty());
}

// ---------------------------------------------------------------- messages that say where (issue 15)

TEST(BadTool, UnknownCaseListsEveryCaseAssembliesToo) {
  const auto r = run_tool("--case no_such");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown built-in case \"no_such\""), std::string::npos) << r.err;
  const auto names = builtin_case_names();
  ASSERT_NE(std::find(names.begin(), names.end(), "power_chain"), names.end());
  for (const auto& name : names) EXPECT_NE(r.err.find(name), std::string::npos) << name << ": " << r.err;
}

TEST(BadTool, PathFileWithARepeatedPointNamesTheLine) {
  const fs::path path = write_file("repeated_path.txt", "# a path\n0 0 0\n0 0 1\n\n0 0 1\n0 0 2\n");
  const auto r = run_tool("--source-cap a.off --target-cap b.off --layers 2 --path " + path.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("'" + path.string() + "', line 5: the point repeats the one on line 3"), std::string::npos) << r.err;
}

// ---------------------------------------------------------------- size guards (issue 15)

TEST(BadSize, CaseFileWithTenMillionLayersIsRefusedWithTheNumbers) {
  nlohmann::json j = base_case();
  j["profile"]["outer"]["polygon"]["segments"] = 4;
  j["layers"] = 10000000;
  const auto r = run_tool(write_file("ten_million_layers.json", j.dump()).string() + " --quiet");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("the mesh would have about 160000000 hexahedra (10000000 layers of 16 cap quads"),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find("more than --max-hexes 50000000 (raise it to mesh this)"), std::string::npos) << r.err;
  // The bound is the user's; raised, the machine's memory still refuses 1.6e10 hexes (2.6 TB),
  // with its own numbers.
  j["profile"]["outer"]["polygon"]["segments"] = 40;
  const auto raised = run_tool(write_file("ten_million_layers.json", j.dump()).string() + " --quiet --max-hexes 1e11");
  EXPECT_EQ(raised.status, 2) << raised.err;
  EXPECT_NE(raised.err.find("GB, more than this machine's"), std::string::npos) << raised.err;
}

TEST(BadSize, HugeStructuredCapIsRefusedBeforeItIsMeshed) {
  nlohmann::json j = base_case();
  j["profile"]["outer"]["polygon"]["segments"] = 1000000;
  const auto r = run_tool(write_file("huge_cap.json", j.dump()).string() + " --quiet");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("hexahedra (2 layers of 1000000000000 cap quads, estimated from the loops)"), std::string::npos)
      << r.err;
  // 10^7 segments a side, structured or not: refused from the counts, before a node is placed
  // (this took 130 s and 3.5 GB while the loops' 4 10^7 nodes were built first).
  j["profile"]["outer"]["polygon"]["segments"] = 10000000;
  const auto structured = run_tool(write_file("huge_cap.json", j.dump()).string() + " --quiet");
  EXPECT_EQ(structured.status, 2) << structured.err;
  EXPECT_NE(structured.err.find("(2 layers of 100000000000000 cap quads, estimated from the loops)"), std::string::npos)
      << structured.err;
  j["mesher"] = nlohmann::json::parse(R"({"unstructured": {"element_size": 1e-7}})");
  const auto unstructured = run_tool(write_file("huge_cap.json", j.dump()).string() + " --quiet");
  EXPECT_EQ(unstructured.status, 2) << unstructured.err;
  EXPECT_NE(unstructured.err.find("(2 layers of 100000000000000 cap quads, estimated from the loops)"), std::string::npos)
      << unstructured.err;
}

TEST(BadSize, CommandLineBoundAppliesToBuiltInCases) {
  const auto r = run_tool("--case twisted_squares --quiet --max-hexes 100");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("more than --max-hexes 100 (raise it to mesh this)"), std::string::npos) << r.err;
  EXPECT_EQ(run_tool("--case twisted_squares --quiet --max-hexes abc").status, 2);
}

TEST(BadSize, TinyElementSizeOnTriangleCapsIsRefusedWithTheNumbers) {
  const std::string square = "OFF\n4 2 0\n0 0 Z\n1 0 Z\n1 1 Z\n0 1 Z\n3 0 1 2\n3 0 2 3\n";
  std::string bottom = square, top = square;
  for (auto* text : {&bottom, &top})
    for (auto at = text->find('Z'); at != std::string::npos; at = text->find('Z')) text->replace(at, 1, text == &bottom ? "0" : "1");
  const auto source = write_file("tiny_bottom.off", bottom), target = write_file("tiny_top.off", top);
  const auto r = run_tool("--source-cap " + source.string() + " --target-cap " + target.string() +
                          " --layers 2 --element-size 1e-9 --quiet");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("cap quads, at most)"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("bad_alloc"), std::string::npos) << r.err;
  // The same caps at a sensible size mesh.
  EXPECT_EQ(run_tool("--source-cap " + source.string() + " --target-cap " + target.string() +
                     " --layers 2 --element-size 0.25 --quiet").status, 0);
}

TEST(BadSize, ElementSizeInMessagesKeepsItsDigits) {
  nlohmann::json j = base_case();
  j["profile"]["outer"]["polygon"].erase("segments");
  j["element_size"] = 1e-9;
  const auto r = run_tool(write_file("tiny_element.json", j.dump()).string() + " --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("over the element size 1e-09 asks for more than 10^7 segments"), std::string::npos) << r.err;
}

TEST(BadTool, ResampledTriangleCapLoopsAreReported) {
  const std::string square = "OFF\n4 2 0\n0 0 Z\n1 0 Z\n1 1 Z\n0 1 Z\n3 0 1 2\n3 0 2 3\n";
  std::string bottom = square, top = square;
  for (auto* text : {&bottom, &top})
    for (auto at = text->find('Z'); at != std::string::npos; at = text->find('Z')) text->replace(at, 1, text == &bottom ? "0" : "1");
  const auto source = write_file("resampled_bottom.off", bottom), target = write_file("resampled_top.off", top);
  const auto r = run_tool("--source-cap " + source.string() + " --target-cap " + target.string() +
                          " --layers 2 --element-size 0.25");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("the source cap's outer loop resampled from 4 to 16 nodes (element size 0.25)"), std::string::npos)
      << r.out;
}

TEST(BadTool, CrossingLoopsInACaseFileNameTheFileTheLoopsAndWhere) {
  nlohmann::json j = base_case();
  j["profile"] = nlohmann::json::parse(R"({"outer": {"circle": {"radius": 1, "segments": 64}},
                                           "holes": [{"circle": {"centre": [0.8, 0], "radius": 0.4, "segments": 26}}]})");
  j["mesher"] = nlohmann::json::parse(R"({"unstructured": {"element_size": 0.2}})");
  const fs::path file = write_file("crossing_loops.json", j.dump());
  const auto r = run_tool(file.string() + " --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("'" + file.string() + "', /profile: the source cap: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the outer loop and hole loop 1 cross at (u,v) = ("), std::string::npos) << r.err;
}

TEST(BadTool, FullRevolveIsOneRingWithNoDuplicatedNode) {
  // A revolve by 360 degrees gave a mesh whose coinciding caps were not merged; it is one ring.
  nlohmann::json j = arc_case(0.3);
  j["path"]["arc"]["angle_degrees"] = 360;
  j["layers"] = 12;
  const fs::path dir = fresh_dir("revolve360");
  const std::string mesh = (dir / "ring.vtu").string(), report = (dir / "ring.json").string();
  const auto r = run_tool(write_file("revolve360/case.json", j.dump()).string() + " -o " + mesh + " --report " + report);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("closed sweep: one ring"), std::string::npos) << r.out;
  const auto json = nlohmann::json::parse(test_support::read_file(report));
  EXPECT_TRUE(json["closed"].get<bool>());
  EXPECT_TRUE(json["passes_quality_gate"].get<bool>());
  for (const auto& group : json["boundary_groups"]) EXPECT_NE(group["name"], "source");
  // The description's volume (Pappus: 2 pi R pi r^2) against the hexes': straight edges over
  // 30 degrees enclose 12 sin(30 degrees) R times the 16-gon's area.
  const double pi = std::acos(-1.0), polygon = 8 * 0.09 * std::sin(pi / 8);
  EXPECT_NEAR(json["exact_volume"].get<double>(), 2 * pi * pi * 0.09, 1e-6);
  EXPECT_NEAR(json["mesh_volume"].get<double>(), 12 * 0.5 * polygon, 1e-4);
  EXPECT_NEAR(json["volume_error"].get<double>(), 12 * 0.5 * polygon / (2 * pi * pi * 0.09) - 1, 1e-4);
  // VTK's reader: every point used, no two at one place (the caps were merged, not duplicated).
  const std::string listing = (dir / "listing.txt").string();
  ASSERT_EQ(test_support::exit_status(std::system((test_support::python_oracle("read_mesh.py") + " vtk " + mesh + " >" + listing).c_str())), 0);
  std::istringstream in(test_support::read_file(listing));
  std::string word;
  std::size_t count = 0;
  in >> word >> count;
  ASSERT_EQ(word, "points");
  std::vector<std::array<double, 3>> points(count);
  for (auto& p : points) in >> p[0] >> p[1] >> p[2];
  std::size_t cells = 0;
  in >> word >> cells;
  ASSERT_EQ(word, "cells");
  std::vector<bool> used(count, false);
  std::string line;
  std::getline(in, line);
  for (std::size_t c = 0; c < cells && std::getline(in, line); ++c) {
    std::istringstream row(line);
    std::string kind;
    row >> kind;
    for (std::size_t v; row >> v;) used.at(v) = true;
  }
  EXPECT_EQ(cells, json["hexes"].get<std::size_t>());
  EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
  for (std::size_t a = 0; a < count; ++a)
    for (std::size_t b = a + 1; b < count; ++b)
      ASSERT_GT(std::hypot(points[a][0] - points[b][0], points[a][1] - points[b][1], points[a][2] - points[b][2]), 1e-6)
          << "points " << a << " and " << b << " coincide";

  // Streaming and assemblies do not mesh rings: they say so, and write nothing.
  const auto streamed = run_tool((dir / "case.json").string() + " --quiet --stream -o " + (dir / "streamed.vtu").string());
  EXPECT_EQ(streamed.status, 2);
  EXPECT_NE(streamed.err.find("stream_sweep: the target cap lies on the source cap (a closed sweep"), std::string::npos) << streamed.err;
  EXPECT_FALSE(fs::exists(dir / "streamed.vtu"));
  nlohmann::json volume = j;
  volume["source_cap"] = "start";
  volume["target_cap"] = "end";
  const nlohmann::json assembly = {{"volumes", {volume}}};
  const auto assembled = run_tool(write_file("revolve360/assembly.json", assembly.dump()).string() + " --quiet");
  EXPECT_EQ(assembled.status, 2);
  EXPECT_NE(assembled.err.find("Assembly_3, volume 'volume 0': the target cap lies on the source cap"), std::string::npos)
      << assembled.err;
}

TEST(BadTool, CapFacesFarFromTheTrueCapFailTheGate) {
  // A cap that waves by 0.25 between nodes 0.25 apart: 4 x 4 flat faces through its zeros,
  // whose centres lie a face's size from it.
  nlohmann::json j = base_case();
  j["profile"]["outer"]["polygon"]["segments"] = 4;
  j["caps"] = {{"target_height", "0.25*sin(4*pi*p)"}};
  const fs::path dir = fresh_dir("dome");
  const auto r = run_tool(write_file("dome/case.json", j.dump()).string() + " --quiet -o " + (dir / "dome.vtu").string());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("sweep_mesh: cap faces lie "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("times their size from the true cap surface (--max-deviation 0.5)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "dome.vtu"));
  // Thirty-two faces a side follow it.
  j["profile"]["outer"]["polygon"]["segments"] = 32;
  EXPECT_EQ(run_tool(write_file("dome/case.json", j.dump()).string() + " --quiet").status, 0);
}
