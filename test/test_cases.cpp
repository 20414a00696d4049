// SPDX-License-Identifier: GPL-3.0-or-later
// Every built-in case of cases.md meshed end to end, and the sweep_mesh tool as a user runs it:
// its output files, its JSON report and its errors.
#include <Sweep_mesher_3/mesh_source_cap.h>
#include <Sweep_mesher_3/sweep.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

using namespace Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace fs = std::filesystem;

namespace {

Sweep_result<K> mesh_case(const std::string& name, Edge_nodes edge_nodes) {
  const auto c = builtin_case<K>(name);
  return sweep<K>(c.volume, mesh_source_cap(c), parameters::edge_nodes(edge_nodes));
}

Sweep_result<K> mesh_case(const std::string& name) {
  return mesh_case(name, builtin_case<K>(name).edge_nodes);
}

struct Command_result {
  int status;
  std::string out, err;
};

// Runs the tool with `arguments`, capturing stdout and stderr.
Command_result run_tool(const std::string& arguments) {
  const fs::path dir = fs::temp_directory_path() / ("sweep_mesh_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string out = (dir / "stdout").string(), err = (dir / "stderr").string();
  const std::string command = std::string(SWEEP_MESHER_3_TOOL) + " " + arguments + " >" + out + " 2>" + err;
  const int raw = std::system(command.c_str());
  const auto slurp = [](const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  return {WEXITSTATUS(raw), slurp(out), slurp(err)};
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("sweep_mesh_files_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::remove(dir / name);
  return dir / name;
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
                                           "mill_head", "elliptic", "graded_box", "extrusion_1m"));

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
// the edge mesher that follows the opposite edge keeps the layers square to the path.
TEST(Cases, OmegaNeedsTheEdgeMesherThatFollowsTheOppositeEdge) {
  const auto follow = mesh_case("omega", Edge_nodes::follow);
  const auto equidistant = mesh_case("omega", Edge_nodes::equidistant);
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
  EXPECT_NE(r.err.find("twisted_squares"), std::string::npos) << r.err;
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
  std::ifstream in(level, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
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
