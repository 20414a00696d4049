// SPDX-License-Identifier: GPL-3.0-or-later
// Every built-in case of cases.md meshed end to end, and the sweep_mesh tool as a user runs it:
// its output files, its JSON report and its errors.
#include <Sweep_mesher_3/IO/Quad_mesh_OFF.h>
#include <Sweep_mesher_3/sweep.h>

#include <sweep_mesh/Builtin_cases.h>
#include <sweep_mesh/Sweep_case.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>
#include "test_support.h"
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>

using namespace Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace fs = std::filesystem;

namespace {

Sweep_result<K> mesh_case(const std::string& name, Edge_nodes edge_nodes,
                          Sweep_method method = Sweep_method::corrected) {
  const auto c = builtin_case<K>(name);
  return sweep<K>(c.volume, mesh_source_cap(c), parameters::edge_nodes(edge_nodes).method(method));
}

Sweep_result<K> mesh_case(const std::string& name) {
  return mesh_case(name, builtin_case<K>(name).edge_nodes);
}

using test_support::run_tool;

fs::path scratch(const std::string& name) { return test_support::scratch_file("sweep_mesh_files", name); }

// A row of the README's case table (scripts/case-table writes it from the tool's reports).
struct Table_row {
  std::size_t hexes, paper_hexes, inverted;
  double min_sj, mean_sj, below_0_2, worst_condition;  // below_0_2 as a fraction
  std::size_t paper_inverted;                          // --method paper
  double paper_min_sj, paper_mean_sj;
};

std::map<std::string, Table_row> readme_case_table() {
  const std::string readme = test_support::read_file(std::string(SWEEP_MESHER_3_SOURCE_DIR) + "/README.md");
  const std::size_t begin = readme.find("<!-- case-table:begin -->"), end = readme.find("<!-- case-table:end -->");
  EXPECT_NE(begin, std::string::npos);
  EXPECT_NE(end, std::string::npos);
  std::map<std::string, Table_row> rows;
  std::istringstream lines(readme.substr(begin, end - begin));
  const std::regex row("\\| `(\\w+)` \\| (\\d+) \\| (\\d*) \\| (\\d+) \\| ([-\\d.]+) \\| ([-\\d.]+) \\| ([\\d.]+)% \\| "
                       "([\\d.]+) \\| [\\d.]+ \\| (\\d+), ([-\\d.]+), ([-\\d.]+) \\|");
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (!std::regex_match(line, m, row)) continue;
    const auto count = [&](int i) { return m[i].length() ? std::size_t(std::stoull(m[i])) : std::size_t(0); };
    const auto number = [&](int i) { return std::stod(m[i]); };
    rows[m[1]] = {count(2), count(3), count(4), number(5), number(6), number(7) / 100, number(8), count(9), number(10), number(11)};
  }
  return rows;
}

} // namespace

// Cases that need no smoothing: valid, within 25% of the paper's element count.
class Builtin_case : public ::testing::TestWithParam<std::string> {};

TEST_P(Builtin_case, MeshesWithoutInvertedHexesNearThePapersCount) {
  const auto c = builtin_case<K>(GetParam());
  const auto result = mesh_case(GetParam());
  const auto& report = result.report;
  EXPECT_EQ(report.inverted, 0u);
  EXPECT_GT(report.min_scaled_jacobian, 0.1);
  EXPECT_EQ(result.statistics.folded_side_quads, 0u);
  if (c.paper_hexes > 0) {
    EXPECT_GE(double(report.hexes), 0.75 * double(c.paper_hexes));
    EXPECT_LE(double(report.hexes), 1.25 * double(c.paper_hexes));
  }
  EXPECT_EQ(report.hexes, result.mesh.hexes.size());
  std::cout << GetParam() << ": " << report.hexes << " hexes, min scaled Jacobian " << report.min_scaled_jacobian
            << ", mean " << report.mean_scaled_jacobian << "\n";
}

INSTANTIATE_TEST_SUITE_P(Cases, Builtin_case,
                         ::testing::Values("twisted_block", "nonplanar_caps", "omega", "twisted_squares",
                                           "mill_head", "elliptic", "graded_box", "concave_target", "extrusion_1m",
                                           "pentagon_to_hexagon"));

// The paper's examples 4 and 5 need smoothing (Figs. 7, 8). The published method alone folds
// the concave target's cap and inverts hexes; the default corrects the affine maps' misfit at
// the loops, smooths what is still poor, and leaves no hex below 0.2.
TEST(Cases, NonAffineCapsFoldWithThePapersMethodAloneAndNotWithTheCorrections) {
  for (const std::string name : {"concave_target", "graded_box"}) {
    const auto c = builtin_case<K>(name);
    const auto source = mesh_source_cap(c);
    const auto paper = sweep<K>(c.volume, source, parameters::method(Sweep_method::paper));
    const auto corrected = sweep<K>(c.volume, source);
    EXPECT_EQ(corrected.report.inverted, 0u) << name;
    EXPECT_GE(corrected.report.min_scaled_jacobian, 0.2) << name;
    EXPECT_GT(corrected.report.min_scaled_jacobian, paper.report.min_scaled_jacobian) << name;
    std::cout << name << ": paper " << paper.report.inverted << " inverted, min " << paper.report.min_scaled_jacobian
              << ", " << paper.statistics.folded_target_quads_before << " folded target quads; corrected min "
              << corrected.report.min_scaled_jacobian << "\n";
    if (name == "concave_target") {
      EXPECT_GT(paper.report.inverted, 100u);
      EXPECT_GT(paper.statistics.folded_target_quads_before, 10u);
    }
  }
}

// The corrections vanish on affine data: the default and the paper's method agree exactly.
TEST(Cases, CorrectionsLeaveAffineVolumesAlone) {
  const auto c = builtin_case<K>("twisted_block");
  const auto source = mesh_source_cap(c);
  const auto paper = sweep<K>(c.volume, source, parameters::method(Sweep_method::paper));
  const auto corrected = sweep<K>(c.volume, source);
  EXPECT_FALSE(corrected.statistics.smoothed_target_cap);
  EXPECT_FALSE(corrected.statistics.smoothed_hexes);
  ASSERT_EQ(paper.mesh.points.size(), corrected.mesh.points.size());
  for (std::size_t i = 0; i < paper.mesh.points.size(); ++i)
    EXPECT_LT(CGAL::squared_distance(paper.mesh.points[i], corrected.mesh.points[i]), 1e-24);
}

TEST(Cases, ExtrusionIsExactlyOneMillionPerfectHexes) {
  const auto result = mesh_case("extrusion_1m");
  EXPECT_EQ(result.mesh.hexes.size(), 1000000u);
  EXPECT_EQ(result.mesh.points.size(), 101u * 101u * 101u);
  EXPECT_NEAR(result.report.min_scaled_jacobian, 1.0, 1e-12);
}

TEST(Cases, TwistedBlockFollowsTheTwist) {
  const auto result = mesh_case("twisted_block");
  ASSERT_EQ(result.mesh.hexes.size(), 2000u);
  // The top cap is the bottom turned by 90 degrees about the axis through (0.5, 0.5).
  const std::size_t n = 121;
  for (std::size_t v = 0; v < n; ++v) {
    const auto& bottom = result.mesh.points[v];
    const auto& top = result.mesh.points[20 * n + v];
    EXPECT_NEAR(top.x() - 0.5, -(bottom.y() - 0.5), 1e-9);
    EXPECT_NEAR(top.y() - 0.5, bottom.x() - 0.5, 1e-9);
    EXPECT_NEAR(top.z(), 2.0, 1e-12);
  }
}

// Section 3: equidistant nodes on the omega's linking-side edges drift apart along its arcs;
// the edge mesher that follows the opposite edge keeps the layers square to the path. Without
// the default's hex smoothing, which repairs part of the damage (to 0.24), at the cost of
// seconds.
TEST(Cases, OmegaNeedsTheEdgeMesherThatFollowsTheOppositeEdge) {
  const auto follow = mesh_case("omega", Edge_nodes::follow, Sweep_method::paper);
  const auto equidistant = mesh_case("omega", Edge_nodes::equidistant, Sweep_method::paper);
  EXPECT_EQ(follow.statistics.folded_side_quads, 0u);
  EXPECT_GT(follow.statistics.min_side_quad_scaled_jacobian, 0.99);
  EXPECT_GT(follow.report.min_scaled_jacobian, 0.99);
  // What equidistant placement gives: the side quads do not fold in the sides' own (s, t) (the
  // grid is built there), but they shear badly, and so do the hexes next to them.
  EXPECT_EQ(equidistant.statistics.folded_side_quads, 0u);
  EXPECT_LT(equidistant.statistics.min_side_quad_scaled_jacobian, 0.3);
  EXPECT_LT(equidistant.report.min_scaled_jacobian, 0.1);
  EXPECT_GT(equidistant.report.fraction_below_0_2, 0.01);
  EXPECT_EQ(builtin_case<K>("omega_equidistant").edge_nodes, Edge_nodes::equidistant);
}

TEST(Tool, ListsTheBuiltinCases) {
  const auto r = run_tool("--list-cases");
  EXPECT_EQ(r.status, 0);
  std::string expected;
  for (const auto& name : builtin_case_names()) expected += name + "\n";
  EXPECT_EQ(r.out, expected);
  EXPECT_EQ(expected.substr(0, expected.find('\n')), "twisted_squares");  // the default comes first
  EXPECT_NE(expected.find("\npower_chain\n"), std::string::npos);       // assemblies too
}

// What a user of a built-in case relies on: the tool's report, with the figures of the README's
// case table (to the digits shown there), by the default method and the paper's.
TEST(Tool, EveryBuiltinCaseMeshesAsTheCaseTableSays) {
  const auto table = readme_case_table();
  EXPECT_EQ(table.size(), builtin_case_names().size());
  const auto report = scratch("table.json");
  const auto read = [&](const std::string& options) {
    fs::remove(report);
    const auto r = run_tool(options + " --quiet --report " + report.string());
    std::ifstream in(report);
    const auto json = nlohmann::json::parse(in);
    // The report is written whether the mesh passes the gate (status 0) or not (1).
    EXPECT_EQ(r.status, json.at("passes_quality_gate").get<bool>() ? 0 : 1) << options << ": " << r.err;
    return json;
  };
  for (const auto& name : builtin_case_names()) {
    SCOPED_TRACE(name);
    ASSERT_EQ(table.count(name), 1u);
    const Table_row& row = table.at(name);
    const auto corrected = read("--case " + name), paper = read("--case " + name + " --method paper");
    EXPECT_EQ(corrected.at("hexes").get<std::size_t>(), row.hexes);
    EXPECT_EQ(corrected.at("paper_hexes").get<std::size_t>(), row.paper_hexes);
    EXPECT_EQ(corrected.at("inverted").get<std::size_t>(), row.inverted);
    EXPECT_NEAR(corrected.at("min_scaled_jacobian").get<double>(), row.min_sj, 0.0005 + 1e-9);
    EXPECT_NEAR(corrected.at("mean_scaled_jacobian").get<double>(), row.mean_sj, 0.0005 + 1e-9);
    EXPECT_NEAR(corrected.at("fraction_below_0_2").get<double>(), row.below_0_2, 0.0005 + 1e-9);
    EXPECT_NEAR(corrected.at("max_condition").get<double>(), row.worst_condition, 0.005 + 1e-9);
    EXPECT_EQ(paper.at("hexes").get<std::size_t>(), row.hexes);
    EXPECT_EQ(paper.at("inverted").get<std::size_t>(), row.paper_inverted);
    EXPECT_NEAR(paper.at("min_scaled_jacobian").get<double>(), row.paper_min_sj, 0.0005 + 1e-9);
    EXPECT_NEAR(paper.at("mean_scaled_jacobian").get<double>(), row.paper_mean_sj, 0.0005 + 1e-9);
  }
}

TEST(Tool, HelpNamesTheOptions) {
  const auto r = run_tool("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* option : {"--case", "--list-cases", "--report", "--edge-nodes", "-o"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
}

TEST(Tool, WritesTheMeshAndAJsonReport) {
  const auto mesh = scratch("block.vtu"), report = scratch("block.json");
  const auto r = run_tool("--case twisted_block -o " + mesh.string() + " --report " + report.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(mesh));
  EXPECT_GT(fs::file_size(mesh), 2000u * 8 * 4);
  std::ifstream in(report);
  const auto json = nlohmann::json::parse(in);
  EXPECT_EQ(json.at("hexes").get<int>(), 2000);
  EXPECT_EQ(json.at("nodes").get<int>(), 2541);
  EXPECT_EQ(json.at("inverted").get<int>(), 0);
  for (const char* key : {"min_scaled_jacobian", "mean_scaled_jacobian", "max_condition", "seconds"})
    EXPECT_TRUE(json.at(key).is_number()) << key;
  EXPECT_GT(json.at("min_scaled_jacobian").get<double>(), 0.5);
  EXPECT_NE(r.out.find("2000 hexahedra"), std::string::npos) << r.out;
}

TEST(Tool, MeshesTheDefaultCaseWithoutArguments) {
  const auto r = run_tool("");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("case twisted_squares"), std::string::npos) << r.out;
}

TEST(Tool, ErrorsGoToStderrWithANonZeroStatusAndNoFile) {
  const auto mesh = scratch("never.vtu");
  auto r = run_tool("--case no_such_case -o " + mesh.string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("unknown built-in case \"no_such_case\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the known cases are twisted_squares, "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(", power_chain"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(mesh));

  const auto wrong = scratch("mesh.stl");
  r = run_tool("--case twisted_block -o " + wrong.string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("unknown extension '.stl'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(wrong));

  const auto nowhere = scratch("missing_dir") / "mesh.vtu";
  r = run_tool("--case twisted_block -o " + nowhere.string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find(nowhere.string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(nowhere));

  r = run_tool("--edge-nodes sideways");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--edge-nodes: unknown value 'sideways'"), std::string::npos) << r.err;
  r = run_tool("--threads -3");
  EXPECT_NE(r.status, 0);
  r = run_tool("--frobnicate");
  EXPECT_NE(r.err.find("unknown argument '--frobnicate'"), std::string::npos) << r.err;
  r = run_tool("--case");
  EXPECT_NE(r.err.find("--case needs a value"), std::string::npos) << r.err;
}

TEST(Tool, WritesOneLevelOrEveryLevelAsQuadSurfaces) {
  const auto level = scratch("level.vtk");
  auto r = run_tool("--case twisted_block --layer 10 -o " + level.string());
  ASSERT_EQ(r.status, 0) << r.err;
  // Legacy VTK: a surface of the 100 quads of level 10, 121 points at z = 1.
  std::string text = test_support::read_file(level.string());
  EXPECT_NE(text.find("POINTS 121 double"), std::string::npos);
  EXPECT_NE(text.find("CELLS 100 500"), std::string::npos);
  r = run_tool("--case twisted_block --layer 21 -o " + level.string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("level 21 does not exist: the mesh has levels 0 to 20"), std::string::npos) << r.err;

  const auto all = scratch("levels") / "mesh.vtu";
  fs::create_directories(all.parent_path());
  r = run_tool("--case twisted_block --level-surfaces -o " + all.string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (int k : {0, 7, 20}) {
    char name[32];
    std::snprintf(name, sizeof name, "mesh_level_%03d.vtu", k);
    EXPECT_TRUE(fs::exists(all.parent_path() / name)) << name;
  }
  EXPECT_FALSE(fs::exists(all.parent_path() / "mesh_level_021.vtu"));
}

// The quality gate: an inverted or too poor mesh is named, not written, unless asked for.
TEST(Tool, QualityGateRefusesToWriteAMeshThatFailsIt) {
  const auto mesh = scratch("gate.vtu");
  auto r = run_tool("--case twisted_block --min-scaled-jacobian 0.9 -o " + mesh.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("hexahedra fail the quality gate (scaled Jacobian <= 0.9 or inverted): #"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(mesh));
  r = run_tool("--case twisted_block --min-scaled-jacobian 0.9 --keep-invalid -o " + mesh.string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(mesh));
  r = run_tool("--case twisted_block --min-scaled-jacobian 2");
  EXPECT_NE(r.err.find("--min-scaled-jacobian: expected a number in [-1, 1), got '2'"), std::string::npos) << r.err;
}

namespace {

// A triangulated disk of radius 1 (rings of 6k nodes), lifted by z(x, y), written as OFF.
void write_disk_off(const fs::path& path, int rings, const std::function<double(double, double)>& z) {
  std::vector<std::array<double, 3>> points{{0, 0, z(0, 0)}};
  std::vector<std::array<int, 3>> faces;
  const double pi = std::acos(-1.0);
  std::vector<int> previous{0};
  for (int r = 1; r <= rings; ++r) {
    std::vector<int> ring;
    for (int i = 0; i < 6 * r; ++i) {
      const double a = 2 * pi * i / (6 * r), x = double(r) / rings * std::cos(a), y = double(r) / rings * std::sin(a);
      ring.push_back(int(points.size()));
      points.push_back({x, y, z(x, y)});
    }
    // Join the rings: walk both by angle.
    std::size_t i = 0, j = 0;
    const std::size_t n = ring.size(), m = previous.size();
    while (i < n || j < (m == 1 ? 0u : m)) {
      const double ai = double(i + 1) / n, aj = m == 1 ? 2.0 : double(j + 1) / m;
      if (ai <= aj) {
        faces.push_back({ring[i % n], ring[(i + 1) % n], previous[j % m]});
        ++i;
      } else {
        faces.push_back({previous[j % m], ring[i % n], previous[(j + 1) % m]});
        ++j;
      }
    }
    previous = ring;
  }
  std::ofstream out(path);
  out << "OFF\n" << points.size() << " " << faces.size() << " 0\n";
  out.precision(17);
  for (const auto& p : points) out << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const auto& f : faces) out << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
}

} // namespace

TEST(Tool, MeshesTheVolumeBetweenTwoTriangleMeshCaps) {
  const auto source = scratch("disk.off"), target = scratch("dome.off"), report = scratch("caps.json");
  write_disk_off(source, 6, [](double, double) { return 0.0; });
  write_disk_off(target, 6, [](double x, double y) { return 1.5 + 0.3 * (1 - x * x - y * y); });
  auto r = run_tool("--source-cap " + source.string() + " --target-cap " + target.string() +
                    " --layers 8 --element-size 0.2 --report " + report.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(report);
  const auto json = nlohmann::json::parse(in);
  EXPECT_EQ(json.at("inverted").get<int>(), 0);
  EXPECT_GT(json.at("min_scaled_jacobian").get<double>(), 0.3);
  EXPECT_EQ(json.at("hexes").get<int>() % 8, 0);
  // A polyline path from cap to cap.
  const auto path = scratch("path.txt");
  std::ofstream(path) << "0 0 0\n0.2 0 0.8\n0 0 1.8\n";
  r = run_tool("--source-cap " + source.string() + " --target-cap " + target.string() + " --layers 8 --path " + path.string());
  EXPECT_EQ(r.status, 0) << r.err;
  std::ofstream(path) << "0 0 0\n0.2 zero 0.8\n";
  r = run_tool("--source-cap " + source.string() + " --target-cap " + target.string() + " --layers 8 --path " + path.string());
  EXPECT_NE(r.err.find("line 2: expected three finite numbers"), std::string::npos) << r.err;
  r = run_tool("--source-cap " + source.string() + " --layers 8");
  EXPECT_NE(r.err.find("needs --source-cap, --target-cap and --layers"), std::string::npos) << r.err;
  r = run_tool("--source-cap " + (scratch("none.off")).string() + " --target-cap " + target.string() + " --layers 8");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("none.off"), std::string::npos) << r.err;
}

// A source quad mesh brought by the user replaces the generated one: with its (u,v) (STOFF) or
// without (plain OFF, (u,v) recovered on the cap surface), the sweep is the same.
TEST(Tool, TakesTheUsersSourceQuadMesh) {
  const auto c = builtin_case<K>("twisted_block");
  const auto cap = mesh_source_cap(c);
  const auto stoff = scratch("cap_uv.off"), off = scratch("cap.off");
  write_quad_mesh_off<K>(stoff.string(), cap);
  {
    std::ofstream out(off);
    out.precision(17);
    out << "OFF\n" << cap.number_of_vertices() << " " << cap.number_of_faces() << " 0\n";
    for (auto v : cap.vertices()) out << cap.point(v) << "\n";
    for (auto f : cap.faces()) {
      out << "4";
      for (auto v : CGAL::vertices_around_face(cap.halfedge(f), cap)) out << " " << std::size_t(v);
      out << "\n";
    }
  }
  const auto generated = scratch("generated.json"), given = scratch("given.json"), plain = scratch("plain.json");
  ASSERT_EQ(run_tool("--case twisted_block --report " + generated.string()).status, 0);
  ASSERT_EQ(run_tool("--case twisted_block --source-mesh " + stoff.string() + " --report " + given.string()).status, 0);
  const auto r = run_tool("--case twisted_block --source-mesh " + off.string() + " --report " + plain.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto read = [](const fs::path& p) { std::ifstream in(p); return nlohmann::json::parse(in); };
  for (const auto& j : {read(given), read(plain)}) {
    EXPECT_EQ(j.at("hexes"), read(generated).at("hexes"));
    EXPECT_NEAR(j.at("min_scaled_jacobian").get<double>(), read(generated).at("min_scaled_jacobian").get<double>(), 1e-9);
  }
  // A mesh of another cap does not fit the loops.
  const auto other = scratch("other.off");
  std::ofstream(other) << "OFF\n4 1 0\n0 0 0\n3 0 0\n3 3 0\n0 3 0\n4 0 1 2 3\n";
  const auto bad = run_tool("--case twisted_block --source-mesh " + other.string());
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("lies on no node of the source cap's loops"), std::string::npos) << bad.err;
}

TEST(Tool, ReadsCaseFiles) {
  const auto from_file = scratch("from_file.json"), builtin = scratch("builtin.json");
  const std::string cases = std::string(SWEEP_MESHER_3_SOURCE_DIR) + "/cases/";
  ASSERT_EQ(run_tool(cases + "omega.json --report " + from_file.string()).status, 0);
  ASSERT_EQ(run_tool("--case omega --report " + builtin.string()).status, 0);
  std::ifstream a(from_file), b(builtin);
  const auto ja = nlohmann::json::parse(a), jb = nlohmann::json::parse(b);
  EXPECT_EQ(ja.at("hexes"), jb.at("hexes"));
  EXPECT_EQ(ja.at("min_scaled_jacobian"), jb.at("min_scaled_jacobian"));
  // Read once, so that it can come from a pipe.
  const auto piped = scratch("piped.json");
  const int raw = std::system(("cat " + cases + "twisted_block.json | " + SWEEP_MESHER_3_TOOL +
                               " --case-file /dev/stdin --quiet --report " + piped.string()).c_str());
  ASSERT_EQ(test_support::exit_status(raw), 0);
  std::ifstream p(piped);
  EXPECT_EQ(nlohmann::json::parse(p).at("hexes").get<int>(), 2000);
  const auto broken = scratch("broken.json");
  std::ofstream(broken) << "{\"name\": \"x\", \"layers\": 0}";
  const auto r = run_tool(broken.string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("broken.json"), std::string::npos) << r.err;
}

// The paper's last example through the tool: one conforming mesh of 12 sweep volumes, each
// volume a physical group of the .msh file, and its caps, sides and interfaces named groups.
TEST(Tool, MeshesThePowerChainAssembly) {
  const auto mesh = scratch("chain.msh"), report = scratch("chain.json");
  const auto r = run_tool("--case power_chain -o " + mesh.string() + " --report " + report.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(report);
  const auto json = nlohmann::json::parse(in);
  EXPECT_EQ(json.at("inverted").get<int>(), 0);
  EXPECT_GE(json.at("hexes").get<double>(), 0.75 * 33940);
  EXPECT_LE(json.at("hexes").get<double>(), 1.25 * 33940);
  const std::string text = test_support::read_file(mesh.string());
  // Each volume a physical group under the case file's name, made fit for solvers; the caps
  // and sides named groups, those two volumes share interfaces.
  for (const char* name : {"\"plate_1\"", "\"plate_2\"", "\"pin_A_segment_1\"", "\"pin_B_segment_5\""})
    EXPECT_NE(text.find(name), std::string::npos) << name;
  EXPECT_EQ(text.find("\"volume_0\""), std::string::npos);
  const auto& groups = json.at("boundary_groups");
  EXPECT_GT(groups.size(), 12u);
  std::size_t faces = 0;
  for (const auto& g : groups) faces += g.at("faces").get<std::size_t>();
  EXPECT_GT(faces, json.at("boundary_faces").get<std::size_t>());  // interfaces are groups too
}
