// SPDX-License-Identifier: GPL-3.0-or-later
// The streamed sweep and the partitioned output. A streamed file is the one sweep() and
// write_hex_mesh() write, byte for byte, with the same report and boundary test (windows that
// shift many times, both formats, inexact and exact kernels); it appears only on commit(), and a
// mesh the corrected method would smooth is refused with nothing on disk. A .pvtu's pieces join
// into the whole mesh node for node (VTK reads them), hold whole layers and mark shared nodes.
#include <Sweep_mesher_3/IO/write_hex_mesh.h>
#include <Sweep_mesher_3/IO/write_pvtu.h>
#include <Sweep_mesher_3/Profile_sweep_3.h>
#include <Sweep_mesher_3/mesh_cap_unstructured.h>
#include <Sweep_mesher_3/stream_sweep.h>
#include <Sweep_mesher_3/sweep.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>

#include "test_support.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

using namespace Sweep_mesher_3;
using namespace Sweep_mesher_3::test_support;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using P2 = Path_kernel::Point_2;
using P3 = Path_kernel::Point_3;
using V3 = Path_kernel::Vector_3;
namespace fs = std::filesystem;

namespace {

// A directory of the running test's own, empty, and the count of what is in it.
struct Scratch {
  std::string dir;
  explicit Scratch(const std::string& name) : dir(fresh_test_directory("sweep_mesher_3_stream_" + name)) {}
  std::string operator/(const std::string& file) const { return dir + "/" + file; }
  std::size_t files() const { return std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator())); }
};

// A 40 x 20 rectangle with a round hole, extruded along z (affine), or bent through a quarter
// circle of radius 100 and twisted by `twist` radians (non-affine).
Profile_sweep_3 duct(bool bent, double twist, int layers) {
  Profile_sweep_3 d;
  if (bent)
    d.path = Sweep_path::arc(P3(0, 0, 0), P3(100, 0, 0), V3(0, -1, 0), std::acos(-1.0) / 2);
  else
    d.path = Sweep_path::segment(P3(0, 0, 0), P3(0, 0, 60));
  d.initial_normal = V3(1, 0, 0);
  const auto outer = Profile_loop::polygon({P2(-20, -10), P2(20, -10), P2(20, 10), P2(-20, 10)}, Node_distribution{});
  d.source = Profile(outer, {Profile_loop({Profile_piece::circle(P2(0, 0), 5)})});
  d.twist = linear_law(0, twist);
  d.element_size = 2.5;
  d.even_loops = true;
  d.levels = Level_distribution::uniform(layers);
  return d;
}

// Sweeps `d` in memory and streamed, to `extension`, and checks that both give the same file
// (and boundary file), report and boundary test.
template <class K, class NP>
void expect_same_as_in_memory(const Profile_sweep_3& d, const std::string& extension, const NP& np) {
  const Scratch scratch("same" + extension);
  const auto volume = make_sweep_volume<K>(d);
  const auto cap = mesh_cap_unstructured<K>(volume.source.surface, volume.source.loops, d.element_size);
  const auto swept = sweep<K>(volume, cap, np);
  const std::string in_memory = scratch / ("in_memory" + extension), streamed = scratch / ("streamed" + extension);
  write_hex_mesh(in_memory, swept.mesh, {{"scaled_jacobian", scaled_jacobians(swept.mesh)}});

  auto stream = stream_sweep<K>(volume, cap, streamed, np);
  EXPECT_FALSE(fs::exists(streamed)) << "the file appears only on commit()";
  stream.commit();
  ASSERT_TRUE(stream.committed());
  EXPECT_EQ(stream.number_of_hexes, swept.mesh.number_of_hexes());
  EXPECT_EQ(stream.number_of_points, swept.mesh.number_of_points());
  EXPECT_LT(stream.levels_in_memory, std::size_t(d.levels.layers()) + 1) << "the window holds fewer levels than the mesh";
  const std::string a = read_file(in_memory), b = read_file(streamed);
  EXPECT_GT(a.size(), std::size_t(1000));
  EXPECT_TRUE(a == b) << extension << ": the streamed file differs from the in-memory one (" << b.size() << " against "
                      << a.size() << " bytes)";
  if (extension == ".vtu")
    EXPECT_TRUE(read_file(boundary_file_path(in_memory)) == read_file(boundary_file_path(streamed)))
        << "the boundary files differ";
  Quality_report report = stream.report, expected = swept.report;
  report.seconds = expected.seconds = 0;
  EXPECT_EQ(to_json(report), to_json(expected));
  EXPECT_EQ(stream.boundary.faces, swept.boundary.faces);
  EXPECT_EQ(stream.boundary.intersecting_pairs, swept.boundary.intersecting_pairs);
  EXPECT_EQ(stream.scaled_jacobian, scaled_jacobians(swept.mesh));
  ASSERT_EQ(stream.boundary_groups.size(), swept.mesh.boundary_groups.size());
  for (std::size_t g = 0; g < stream.boundary_groups.size(); ++g) {
    EXPECT_EQ(stream.boundary_groups[g].name, swept.mesh.boundary_groups[g].name);
    EXPECT_TRUE(stream.boundary_groups[g].faces == swept.mesh.boundary_groups[g].faces);
  }
}

} // namespace

TEST(Stream, ExtrusionGivesTheInMemoryFileInBothFormats) {
  // One thread: a window of 3 levels, which shifts 20 times over 60 layers.
  for (const char* extension : {".msh", ".vtu"})
    expect_same_as_in_memory<Epick>(duct(false, 0, 60), extension, parameters::threads(1));
}

TEST(Stream, TwistedBentDuctGivesTheInMemoryFileWithEitherMethodAndThreadCount) {
  // Non-affine: the corrected method's residual correction runs on every level.
  const auto d = duct(true, std::acos(-1.0) / 6, 40);
  for (unsigned threads : {1u, 2u}) {
    expect_same_as_in_memory<Epick>(d, ".msh", parameters::threads(threads));
    expect_same_as_in_memory<Epick>(d, ".vtu", parameters::threads(threads).method(Sweep_method::paper));
  }
}

TEST(Stream, ExactKernelGivesTheInMemoryFile) {
  expect_same_as_in_memory<Epeck>(duct(false, 0.3, 6), ".msh", parameters::threads(1));
}

TEST(Stream, WithoutCommitNothingStays) {
  const Scratch scratch("uncommitted");
  const auto d = duct(false, 0, 8);
  const auto volume = make_sweep_volume<Epick>(d);
  const auto cap = mesh_cap_unstructured<Epick>(volume.source.surface, volume.source.loops, d.element_size);
  {
    auto stream = stream_sweep<Epick>(volume, cap, scratch / "mesh.vtu");
    EXPECT_FALSE(stream.committed());
    EXPECT_EQ(stream.path(), scratch / "mesh.vtu");
  }
  EXPECT_EQ(scratch.files(), 0u) << "an uncommitted stream leaves neither its file nor a temporary";
}

TEST(Stream, RefusesOtherFormatsAndMeshesThatNeedSmoothing) {
  const Scratch scratch("refusals");
  const auto d = duct(false, 0, 8);
  const auto volume = make_sweep_volume<Epick>(d);
  const auto cap = mesh_cap_unstructured<Epick>(volume.source.surface, volume.source.loops, d.element_size);
  try {
    stream_sweep<Epick>(volume, cap, scratch / "mesh.inp");
    ADD_FAILURE() << "a .inp stream was accepted";
  } catch (const Sweep_error& e) {
    EXPECT_EQ(e.code(), Error_code::invalid_argument);
    EXPECT_NE(std::string(e.what()).find("binary .msh or as .vtu"), std::string::npos) << e.what();
  }
  // A threshold above every hex's scaled Jacobian: the corrected method would smooth.
  try {
    stream_sweep<Epick>(volume, cap, scratch / "mesh.msh", parameters::hex_smoothing_threshold(1.5));
    ADD_FAILURE() << "a mesh that needs smoothing was streamed";
  } catch (const Sweep_error& e) {
    EXPECT_EQ(e.code(), Error_code::inverted_output);
    EXPECT_NE(std::string(e.what()).find("needs the whole mesh in memory"), std::string::npos) << e.what();
  }
  EXPECT_EQ(scratch.files(), 0u);
}

namespace {

// Runs the tool with `arguments` in the scratch directory; returns its exit status, with its
// output and errors in `log`.
int run_tool_in(const Scratch& scratch, const std::string& arguments, std::string& log) {
  const std::string file = scratch / "log.txt";
  const int status = run(scratch.dir, shell_quote(SWEEP_MESHER_3_TOOL) + " " + arguments, file);
  log = read_file(file);
  fs::remove(file);
  return status;
}

} // namespace

TEST(Stream, ToolStreamsTheFileItWouldWriteAndGatesItAlike) {
  const Scratch scratch("tool");
  std::string errors;
  for (const char* file : {"mesh.msh", "mesh.vtu"}) {
    const std::string base = std::string("--case twisted_block --method paper -o ");
    ASSERT_EQ(run_tool_in(scratch, base + "in_memory_" + file, errors), 0) << errors;
    ASSERT_EQ(run_tool_in(scratch, base + "streamed_" + file + " --stream --report report.json", errors), 0) << errors;
    EXPECT_TRUE(read_file(scratch / (std::string("in_memory_") + file)) == read_file(scratch / (std::string("streamed_") + file)))
        << file;
    const std::string report = read_file(scratch / "report.json");
    EXPECT_NE(report.find("\"streamed\": true"), std::string::npos) << report;
    EXPECT_NE(report.find("\"mesh_written\": true"), std::string::npos) << report;
  }
  // A gate the mesh fails: exit 1 and no file, as without --stream.
  const std::size_t before = scratch.files();
  EXPECT_EQ(run_tool_in(scratch, "--case twisted_block --stream -o gated.msh --min-scaled-jacobian 0.99", errors), 1);
  EXPECT_NE(errors.find("fail the quality gate"), std::string::npos) << errors;
  EXPECT_EQ(scratch.files(), before) << "neither gated.msh nor a temporary is left";
  // What cannot be streamed is told before meshing.
  EXPECT_EQ(run_tool_in(scratch, "--case twisted_block --stream -o mesh.inp", errors), 2);
  EXPECT_NE(errors.find("--stream writes -o FILE as binary .msh or as .vtu"), std::string::npos) << errors;
  EXPECT_EQ(run_tool_in(scratch, "--case power_chain --stream -o chain.msh", errors), 2);
  EXPECT_NE(errors.find("not to the power_chain assembly"), std::string::npos) << errors;
}

TEST(Partitioned, PiecesJoinIntoTheWholeMeshNodeForNode) {
  const Scratch scratch("pvtu");
  const auto d = duct(true, std::acos(-1.0) / 6, 12);
  const auto volume = make_sweep_volume<Epick>(d);
  const auto cap = mesh_cap_unstructured<Epick>(volume.source.surface, volume.source.loops, d.element_size);
  const auto swept = sweep<Epick>(volume, cap);
  const Cell_data data{{"scaled_jacobian", scaled_jacobians(swept.mesh)}};
  write_vtu(scratch / "whole.vtu", swept.mesh, data);
  for (std::size_t parts : {1u, 3u, 5u}) {
    const std::string pvtu = scratch / ("parts" + std::to_string(parts) + ".pvtu");
    write_pvtu(pvtu, swept.mesh, parts, data);
    for (std::size_t p = 0; p < parts; ++p) EXPECT_TRUE(fs::exists(piece_file_path(pvtu, p))) << p;
    EXPECT_FALSE(fs::exists(piece_file_path(pvtu, parts)));
    EXPECT_TRUE(fs::exists(boundary_file_path(pvtu)));
    const std::string out = scratch / "join.txt";
    EXPECT_EQ(run(scratch.dir, python_oracle("join_pvtu.py") + " whole.vtu " + shell_quote(pvtu), out), 0) << read_file(out);
    EXPECT_NE(read_file(out).find("joined " + std::to_string(parts) + " pieces: " +
                                 std::to_string(swept.mesh.number_of_points()) + " nodes, " +
                                 std::to_string(swept.mesh.number_of_hexes()) + " hexes"),
              std::string::npos)
        << read_file(out);
  }
  // The pieces hold whole layers: no more pieces than layers.
  try {
    write_pvtu(scratch / "many.pvtu", swept.mesh, 13, data);
    ADD_FAILURE() << "13 pieces of 12 layers were written";
  } catch (const Sweep_error& e) {
    EXPECT_EQ(e.code(), Error_code::invalid_argument);
    EXPECT_NE(std::string(e.what()).find("it has 12 layers"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(scratch / "many.pvtu"));
  EXPECT_FALSE(fs::exists(piece_file_path(scratch / "many.pvtu", 0)));
}

TEST(Partitioned, ToolWritesPiecesAndRefusesWhatCannotBePartitioned) {
  const Scratch scratch("tool_parts");
  std::string errors;
  ASSERT_EQ(run_tool_in(scratch, "--case twisted_block --parts 4 -o block.pvtu", errors), 0) << errors;
  for (std::size_t p = 0; p < 4; ++p) EXPECT_TRUE(fs::exists(piece_file_path(scratch / "block.pvtu", p))) << p;
  EXPECT_EQ(run_tool_in(scratch, "--case twisted_block --parts 4 -o block.vtu", errors), 2);
  EXPECT_NE(errors.find("--parts writes -o FILE.pvtu"), std::string::npos) << errors;
  EXPECT_EQ(run_tool_in(scratch, "--case twisted_block -o block.pvtu", errors), 2);
  EXPECT_NE(errors.find("a .pvtu is written with --parts N"), std::string::npos) << errors;
  EXPECT_EQ(run_tool_in(scratch, "--case twisted_block --parts 21 -o many.pvtu", errors), 2);
  EXPECT_NE(errors.find("it has 20 layers"), std::string::npos) << errors;
}
