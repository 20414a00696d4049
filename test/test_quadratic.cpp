// SPDX-License-Identifier: GPL-3.0-or-later
// Quadratic hexahedra: the node order of every format, proved by readers that place each node
// by their own element definition (VTK's parametric coordinates, Gmsh's element properties,
// VTK's Exodus reader, CalculiX's element volume); the sweep's mid-nodes on the true caps and
// sides (a cylinder, a twisted bar), the regrouping of the refined sweep, exact volumes, the
// quadratic quality measure; CalculiX C3D20R cantilevers against Timoshenko; and the tool.
#include <Sweep_mesher_3/IO/write_hex_mesh.h>
#include <Sweep_mesher_3/Profile_sweep_3.h>
#include <Sweep_mesher_3/mesh_cap_structured.h>
#include <Sweep_mesher_3/mesh_cap_unstructured.h>
#include <Sweep_mesher_3/quadratic_sweep.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <gtest/gtest.h>
#include "test_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace SM = Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Quadratic_mesh = SM::Quadratic_hex_mesh<Point>;
using P2 = SM::Path_kernel::Point_2;
using P3 = SM::Path_kernel::Point_3;
using V3 = SM::Path_kernel::Vector_3;
using Xyz = std::array<double, 3>;

using SM::test_support::ccx_table;
using SM::test_support::found;
using SM::test_support::read_file;
using SM::test_support::run;
using SM::test_support::shell_quote;

class Quadratic : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = SM::test_support::fresh_test_directory("sweep_quadratic");
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);  // a failure leaves the files for inspection
  }
  std::string file(const std::string& name) const { return (fs::path(dir_) / name).string(); }
  std::string dir_;
};

Xyz xyz(const Point& p) { return {p.x(), p.y(), p.z()}; }

// --- Node orders, proved by the readers' own element definitions ---------------------------

// A map of the cube [-1,1]^3 with no symmetry, in the span of the 20-node shape functions:
// a node put in another's place shows.
Xyz known_map(double r, double s, double t) {
  return {2 * r + 0.3 * s * s + 0.1 * t + 5, 3 * s + 0.2 * r * t + 0.15 * r * r, 4 * t + 0.25 * r * r + 0.1 * s};
}

// One quadratic hex whose node i is known_map at its position (quadratic_hex_node_position),
// with every face in the group "skin".
Quadratic_mesh single_hex(int nodes) {
  Quadratic_mesh mesh;
  mesh.nodes_per_hex = nodes;
  for (int i = 0; i < nodes; ++i) {
    const int* a = SM::quadratic_hex_node_position[i];
    const Xyz x = known_map(a[0], a[1], a[2]);
    mesh.points.emplace_back(x[0], x[1], x[2]);
    mesh.connectivity.push_back(std::uint32_t(i));
    mesh.node_half_level.push_back(a[2] + 1);
  }
  mesh.hex_layer = {0};
  mesh.hex_volume = {0};
  mesh.volume_names = {"block"};
  SM::Boundary_group skin{"skin", SM::Boundary_group::Kind::other, {}};
  for (std::uint8_t f = 0; f < 6; ++f) skin.faces.push_back({0, f});
  mesh.boundary_groups = {skin};
  return mesh;
}

struct Read_cell {
  std::string kind;
  std::vector<std::array<double, 6>> nodes;  // x y z and the reader's r s t in [-1,1]
};

std::vector<Read_cell> read_cells(const std::string& reader, const std::string& path) {
  const std::string log = path + "." + reader + ".out";
  const std::string command =
      SM::test_support::python_oracle("quadratic_nodes.py") + " " + reader + " " + shell_quote(path);
  EXPECT_EQ(run(fs::path(path).parent_path().string(), command, log), 0) << read_file(log);
  std::istringstream in(read_file(log));
  std::vector<Read_cell> cells;
  std::string word;
  while (in >> word) {
    if (word != "cell") continue;
    Read_cell cell;
    std::size_t count;
    in >> cell.kind >> count;
    cell.nodes.resize(count);
    for (auto& node : cell.nodes)
      for (double& v : node) in >> v;
    cells.push_back(cell);
  }
  return cells;
}

// The nodes of known_map are 0.1 apart at least: a node out of place misses by far more.
constexpr double order_tolerance = 1e-12;
// VTK's Exodus reader returns the points in single precision.
constexpr double single_precision_tolerance = 1e-5;

// Each node the reader places at (r,s,t) of its own element is known_map(r,s,t): the written
// order is the reader's. A surface cell is a face of the hex: its corners are hex corners,
// whose positions blend bilinearly into the hex position of the reader's (r,s).
void expect_reader_places_every_node(const std::vector<Read_cell>& cells, const std::string& volume_kind,
                                     const std::string& face_kind, std::size_t volume_nodes, std::size_t face_nodes,
                                     const std::string& what, double tolerance = order_tolerance) {
  std::size_t volumes = 0, faces = 0;
  for (const Read_cell& cell : cells) {
    const bool volume = cell.kind == volume_kind;
    ASSERT_TRUE(volume || cell.kind == face_kind) << what << ": unexpected cell type " << cell.kind;
    ASSERT_EQ(cell.nodes.size(), volume ? volume_nodes : face_nodes) << what;
    ++(volume ? volumes : faces);
    std::array<std::array<double, 3>, 4> corner{};  // hex positions of the face's corners
    if (!volume)
      for (int k = 0; k < 4; ++k) {
        int match = -1;
        for (int c = 0; c < 8; ++c) {
          const int* a = SM::quadratic_hex_node_position[c];
          const Xyz x = known_map(a[0], a[1], a[2]);
          if (std::abs(x[0] - cell.nodes[k][0]) + std::abs(x[1] - cell.nodes[k][1]) + std::abs(x[2] - cell.nodes[k][2]) < 3 * tolerance)
            match = c;
        }
        ASSERT_GE(match, 0) << what << ": a face corner is no hex corner";
        for (int d = 0; d < 3; ++d) corner[std::size_t(k)][std::size_t(d)] = SM::quadratic_hex_node_position[match][d];
      }
    for (std::size_t k = 0; k < cell.nodes.size(); ++k) {
      const auto& n = cell.nodes[k];
      Xyz position{n[3], n[4], n[5]};
      if (!volume) {
        const double r = n[3], s = n[4];
        const double w[4] = {(1 - r) * (1 - s) / 4, (1 + r) * (1 - s) / 4, (1 + r) * (1 + s) / 4, (1 - r) * (1 + s) / 4};
        for (int d = 0; d < 3; ++d)
          position[std::size_t(d)] = w[0] * corner[0][d] + w[1] * corner[1][d] + w[2] * corner[2][d] + w[3] * corner[3][d];
      }
      const Xyz expected = known_map(position[0], position[1], position[2]);
      for (int d = 0; d < 3; ++d)
        EXPECT_NEAR(n[std::size_t(d)], expected[std::size_t(d)], tolerance)
            << what << " " << cell.kind << " node " << k << " at (" << position[0] << ", " << position[1] << ", "
            << position[2] << ")";
    }
  }
  EXPECT_EQ(volumes, 1u) << what;
  EXPECT_EQ(faces, face_kind.empty() ? 0u : 6u) << what;
}

TEST_F(Quadratic, face_node_table_walks_each_face_counter_clockwise_from_outside) {
  for (int f = 0; f < 6; ++f) {
    const auto& face = SM::quadratic_hex_faces[std::size_t(f)];
    for (int k = 0; k < 4; ++k) {
      const int* a = SM::quadratic_hex_node_position[face[std::size_t(k)]];
      const int* b = SM::quadratic_hex_node_position[face[std::size_t((k + 1) % 4)]];
      const int* m = SM::quadratic_hex_node_position[face[std::size_t(4 + k)]];
      for (int d = 0; d < 3; ++d) EXPECT_EQ(2 * m[d], a[d] + b[d]) << "face " << f << " edge " << k;
    }
    // The centre is the face's, and outward: the corners turn counter-clockwise around it.
    const int* c = SM::quadratic_hex_node_position[face[8]];
    int axis = 0;
    while (c[axis] == 0) ++axis;
    for (int d = 0; d < 3; ++d) EXPECT_EQ(std::abs(c[d]), d == axis ? 1 : 0) << "face " << f;
    const int* p0 = SM::quadratic_hex_node_position[face[0]];
    const int* p1 = SM::quadratic_hex_node_position[face[1]];
    const int* p3 = SM::quadratic_hex_node_position[face[3]];
    const int u[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]}, v[3] = {p3[0] - p0[0], p3[1] - p0[1], p3[2] - p0[2]};
    const int normal = u[(axis + 1) % 3] * v[(axis + 2) % 3] - u[(axis + 2) % 3] * v[(axis + 1) % 3];
    EXPECT_GT(normal * c[axis], 0) << "face " << f << " turns inward";
  }
}

TEST_F(Quadratic, vtk_readers_place_every_node_of_the_20_and_27_node_hexes_and_their_faces) {
  for (int nodes : {20, 27}) {
    const Quadratic_mesh mesh = single_hex(nodes);
    for (const std::string extension : {".vtu", ".vtk"}) {
      const std::string path = file("hex" + std::to_string(nodes) + extension);
      SM::write_hex_mesh(path, mesh);
      const std::string what = std::to_string(nodes) + "-node " + extension;
      expect_reader_places_every_node(read_cells("vtk", path), nodes == 27 ? "vtk29" : "vtk25", "", std::size_t(nodes),
                                      0, what);
      const auto faces = read_cells("vtk", SM::boundary_file_path(path));
      ASSERT_EQ(faces.size(), 6u) << what;
      // The faces alone: add the volume cell for the helper's count.
      std::vector<Read_cell> all = read_cells("vtk", path);
      all.insert(all.end(), faces.begin(), faces.end());
      expect_reader_places_every_node(all, nodes == 27 ? "vtk29" : "vtk25", nodes == 27 ? "vtk28" : "vtk23",
                                      std::size_t(nodes), nodes == 27 ? 9 : 8, what + " boundary");
    }
  }
}

TEST_F(Quadratic, gmsh_places_every_node_of_both_msh_encodings) {
  for (int nodes : {20, 27})
    for (auto encoding : {SM::Msh_encoding::binary, SM::Msh_encoding::ascii}) {
      const std::string path = file("hex" + std::to_string(nodes) + (encoding == SM::Msh_encoding::ascii ? "_ascii" : "") + ".msh");
      SM::write_hex_mesh(path, single_hex(nodes), {}, encoding);
      expect_reader_places_every_node(read_cells("gmsh", path), nodes == 27 ? "gmsh12" : "gmsh17",
                                      nodes == 27 ? "gmsh10" : "gmsh16", std::size_t(nodes), nodes == 27 ? 9 : 8,
                                      path);
    }
}

// VTK's Exodus reader places the element's nodes by HEX20's and HEX27's node order, and makes
// each side set's faces from its (element, side) pairs by its own side numbering.
TEST_F(Quadratic, exodus_hex20_and_hex27_and_their_side_sets_read_back_by_vtk_in_place) {
#ifndef SWEEP_MESHER_3_WITH_EXODUS
  FAIL() << "built without the Exodus II library (Debian: libexodusii-dev)";
#else
  for (int nodes : {20, 27}) {
    const std::string path = file("hex" + std::to_string(nodes) + ".exo");
    SM::write_hex_mesh(path, single_hex(nodes));
    expect_reader_places_every_node(read_cells("exodus", path), nodes == 27 ? "vtk29" : "vtk25",
                                    nodes == 27 ? "vtk28" : "vtk23", std::size_t(nodes), nodes == 27 ? 9 : 8, path,
                                    single_precision_tolerance);
    // The group's node set holds every node of its faces: all the hex's but its centre.
    const std::string listing = read_file(path + ".exodus.out");
    EXPECT_NE(listing.find("nodeset skin " + std::to_string(nodes == 27 ? 26 : 20) + "\n"), std::string::npos) << listing;
  }
#endif
}

constexpr double young = 210000, poisson = 0.3;

// Runs ccx on dir/<job>.inp, a deck that includes `mesh` (a file in dir); fails on an error.
void run_ccx(const std::string& dir, const std::string& job, const std::string& mesh, const std::string& elset,
             const std::string& step) {
  ASSERT_TRUE(found(SWEEP_MESHER_3_CCX)) << "CalculiX (ccx) is not installed: run scripts/install-dependencies";
  std::ofstream(dir + "/" + job + ".inp") << "*INCLUDE, INPUT=" << mesh << "\n*MATERIAL, NAME=STEEL\n*ELASTIC\n"
                                           << young << ", " << poisson << "\n*SOLID SECTION, ELSET=" << elset
                                           << ", MATERIAL=STEEL\n*STEP\n*STATIC\n"
                                           << step << "*END STEP\n";
  SM::test_support::run_ccx_job(dir, job);
}

// CalculiX integrates the C3D20 element's volume with its own shape functions and node order:
// it is the volume of known_map's image (exact for the element, whose map it is) only when
// the written order is CalculiX's.
TEST_F(Quadratic, calculix_c3d20_volume_of_the_known_element_is_exact) {
  const Quadratic_mesh mesh = single_hex(20);
  SM::write_hex_mesh(file("block.inp"), mesh);
  std::array<Point, 20> nodes;
  for (int i = 0; i < 20; ++i) nodes[std::size_t(i)] = mesh.points[std::size_t(i)];
  // det of known_map's Jacobian integrated over the cube by 4-point Gauss rules (exact: degree 3).
  double exact = 0;
  const double g[4] = {-0.861136311594053, -0.339981043584856, 0.339981043584856, 0.861136311594053};
  const double w[4] = {0.347854845137454, 0.652145154862546, 0.652145154862546, 0.347854845137454};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) {
        const double r = g[i], s = g[j], t = g[k];
        const double J[3][3] = {{2, 0.6 * s, 0.1}, {0.2 * t + 0.3 * r, 3, 0.2 * r}, {0.5 * r, 0.1, 4}};
        const double det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) - J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
                           J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
        exact += w[i] * w[j] * w[k] * det;
      }
  EXPECT_NEAR(SM::quadratic_hex_volume(nodes), exact, 1e-12 * exact);
  run_ccx(dir_, "volume", "block.inp", "block", "*BOUNDARY\nblock, 1, 3\n*EL PRINT, ELSET=block\nEVOL\n");
  const auto rows = ccx_table(dir_, "volume", "volume (element, volume)");
  ASSERT_EQ(rows.size(), 1u) << read_file(file("volume.dat"));
  ASSERT_EQ(rows[0].size(), 2u);
  EXPECT_NEAR(rows[0][1], exact, 1e-6 * exact) << "CalculiX's C3D20 volume";
  // Every node of the group's faces is in its node set: here all 20.
  const std::string text = read_file(file("block.inp"));
  const std::size_t at = text.find("*NSET, NSET=skin\n");
  ASSERT_NE(at, std::string::npos);
  std::string list = text.substr(at + 17, text.find('*', at + 1) - at - 17);
  std::replace(list.begin(), list.end(), '\n', ',');
  std::istringstream set(list);
  std::set<long> members;
  for (std::string item; std::getline(set, item, ',');)
    if (item.find_first_not_of(' ') != std::string::npos) members.insert(std::stol(item));
  EXPECT_EQ(members.size(), 20u);
}

TEST_F(Quadratic, formats_without_quadratic_hexes_are_refused_before_a_file_is_written) {
  const auto expect_refused = [&](const std::string& name, const Quadratic_mesh& mesh, const std::string& needle,
                                  SM::Error_code code = SM::Error_code::invalid_argument) {
    try {
      SM::write_hex_mesh(file(name), mesh);
      ADD_FAILURE() << name << " was written";
    } catch (const SM::Sweep_error& e) {
      EXPECT_EQ(e.code(), code) << name;
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(file(name))) << name;
  };
  expect_refused("hex.mesh", single_hex(20), "Medit");
  expect_refused("hex27.inp", single_hex(27), "20-node");
  Quadratic_mesh bad = single_hex(20);
  bad.connectivity.back() = 99;
  expect_refused("bad.vtu", bad, "refers to point 99", SM::Error_code::invalid_mesh);
}

// --- The quality measure -------------------------------------------------------------------

// The nodes of the hex that the trilinear map of `corners` (VTK order) puts at their positions.
std::array<Point, 27> trilinear_nodes(const std::array<Xyz, 8>& corners) {
  std::array<Point, 27> p;
  for (int i = 0; i < 27; ++i) {
    const int* a = SM::quadratic_hex_node_position[i];
    Xyz x{0, 0, 0};
    for (int c = 0; c < 8; ++c) {
      const int* b = SM::quadratic_hex_node_position[c];
      const double w = (1 + a[0] * b[0]) * (1 + a[1] * b[1]) * (1 + a[2] * b[2]) / 8.0;
      for (int d = 0; d < 3; ++d) x[std::size_t(d)] += w * corners[std::size_t(c)][std::size_t(d)];
    }
    p[std::size_t(i)] = Point(x[0], x[1], x[2]);
  }
  return p;
}

template <std::size_t N>
std::array<Point, N> first(const std::array<Point, 27>& p) {
  std::array<Point, N> q;
  std::copy(p.begin(), p.begin() + N, q.begin());
  return q;
}

TEST_F(Quadratic, quality_of_a_box_is_one_with_the_box_jacobian_and_verdicts_condition) {
  const double a = 2, b = 3, c = 0.5;
  const auto p = trilinear_nodes({Xyz{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}, {0, 0, c}, {a, 0, c}, {a, b, c}, {0, b, c}});
  for (const SM::Quadratic_hex_quality& q : {SM::quadratic_hex_quality(first<20>(p)), SM::quadratic_hex_quality(p)}) {
    EXPECT_NEAR(q.scaled_jacobian, 1, 1e-14);
    EXPECT_NEAR(q.jacobian, a * b * c / 8, 1e-14);
    EXPECT_NEAR(q.condition, std::sqrt(a * a + b * b + c * c) * std::sqrt(1 / (a * a) + 1 / (b * b) + 1 / (c * c)) / 3, 1e-13);
    EXPECT_FALSE(q.inverted);
  }
  EXPECT_NEAR(SM::quadratic_hex_volume(p), a * b * c, 1e-14);
}

TEST_F(Quadratic, quality_of_an_affine_hex_is_verdicts_scaled_jacobian_and_of_a_trilinear_one_at_most_it) {
  // An affine image of the cube: J is constant, so every sample gives Verdict's value.
  const std::array<Xyz, 8> sheared = {Xyz{0, 0, 0}, {2, 0.3, 0}, {2.5, 1.3, 0.2}, {0.5, 1, 0.2},
                                      {0.4, 0.1, 1}, {2.4, 0.4, 1}, {2.9, 1.4, 1.2}, {0.9, 1.1, 1.2}};
  std::array<Point, 8> corners;
  for (int c = 0; c < 8; ++c) corners[std::size_t(c)] = Point(sheared[c][0], sheared[c][1], sheared[c][2]);
  const double verdict = SM::hex_scaled_jacobian(corners);
  EXPECT_LT(verdict, 0.9);
  EXPECT_NEAR(SM::quadratic_hex_quality(trilinear_nodes(sheared)).scaled_jacobian, verdict, 1e-12);
  EXPECT_NEAR(SM::quadratic_hex_quality(first<20>(trilinear_nodes(sheared))).scaled_jacobian, verdict, 1e-12);
  // Not affine: the corners and the centre are among the samples, where the measures agree.
  std::array<Xyz, 8> warped = sheared;
  warped[6] = {3.3, 1.9, 1.6};
  for (int c = 0; c < 8; ++c) corners[std::size_t(c)] = Point(warped[c][0], warped[c][1], warped[c][2]);
  EXPECT_LE(SM::quadratic_hex_quality(trilinear_nodes(warped)).scaled_jacobian, SM::hex_scaled_jacobian(corners) + 1e-12);
}

TEST_F(Quadratic, a_mid_edge_node_pushed_across_the_hex_inverts_it_and_the_report_counts_it) {
  auto p = trilinear_nodes({Xyz{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}});
  Quadratic_mesh mesh;
  mesh.nodes_per_hex = 20;
  for (int h = 0; h < 2; ++h)
    for (int i = 0; i < 20; ++i) {
      mesh.points.push_back(p[std::size_t(i)] + K::Vector_3(2.0 * h, 0, 0));
      mesh.connectivity.push_back(std::uint32_t(20 * h + i));
    }
  mesh.hex_layer = {0, 0};
  mesh.points[20 + 8] = Point(2.5, 1.4, 0);  // hex 1: node 8, between corners 0 and 1, beyond the far side
  const SM::Quality_report report = SM::quadratic_quality_report(mesh);
  EXPECT_EQ(report.inverted, 1u);
  EXPECT_EQ(report.inverted_hexes, std::vector<std::size_t>{1});
  EXPECT_LT(report.min_scaled_jacobian, 0);
  ASSERT_FALSE(report.worst.empty());
  EXPECT_EQ(report.worst.front().index, 1u);
  EXPECT_NEAR(report.max_condition, 1, 1e-14);  // the good cube's
  const auto sj = SM::quadratic_scaled_jacobians(mesh);
  EXPECT_NEAR(sj[0], 1, 1e-14);
  EXPECT_LT(sj[1], 0);
}

// --- The sweep: nodes on the true geometry -------------------------------------------------

std::vector<std::uint32_t> group_nodes(const Quadratic_mesh& mesh, const SM::Boundary_group& group) {
  std::vector<std::uint32_t> nodes;
  const int per_face = mesh.nodes_per_hex == 27 ? 9 : 8;
  for (const auto& f : group.faces)
    for (int k = 0; k < per_face; ++k) nodes.push_back(mesh.hex(f.hex)[SM::quadratic_hex_faces[f.face][std::size_t(k)]]);
  return nodes;
}

double quadratic_volume(const Quadratic_mesh& mesh) {
  double volume = 0;
  for (std::size_t h = 0; h < mesh.number_of_hexes(); ++h) {
    if (mesh.nodes_per_hex == 27) {
      std::array<Point, 27> p;
      for (int i = 0; i < 27; ++i) p[std::size_t(i)] = mesh.points[mesh.hex(h)[i]];
      volume += SM::quadratic_hex_volume(p);
    } else {
      std::array<Point, 20> p;
      for (int i = 0; i < 20; ++i) p[std::size_t(i)] = mesh.points[mesh.hex(h)[i]];
      volume += SM::quadratic_hex_volume(p);
    }
  }
  return volume;
}

// A linear mesh's volume, each hex through the trilinear map of its corners.
double linear_volume(const SM::Hex_mesh<Point>& mesh) {
  double volume = 0;
  for (const auto& hex : mesh.hexes) {
    std::array<Xyz, 8> corners;
    for (int c = 0; c < 8; ++c) corners[std::size_t(c)] = xyz(mesh.points[hex[std::size_t(c)]]);
    volume += SM::quadratic_hex_volume(trilinear_nodes(corners));
  }
  return volume;
}

struct Cylinder {
  double radius = 1, height = 2;
  SM::Sweep_volume_3<K> volume;
  SM::Quad_mesh<K> cap;
};

const Cylinder& cylinder() {
  static const Cylinder c = [] {
    Cylinder out;
    SM::Profile_sweep_3 description;
    description.path = SM::Sweep_path::segment(P3(0, 0, 0), P3(0, 0, out.height));
    description.source = SM::Profile(
        SM::Profile_loop({SM::Profile_piece::circle(P2(0, 0), out.radius, SM::Node_distribution::uniform(16))}));
    description.levels = SM::Level_distribution::uniform(4);
    out.volume = SM::make_sweep_volume<K>(description);
    out.cap = SM::mesh_cap_unstructured<K>(out.volume.source.surface, out.volume.source.loops, 0.4);
    return out;
  }();
  return c;
}

TEST_F(Quadratic, cylinder_mid_nodes_lie_on_the_cylinder_and_the_caps_planes) {
  const Cylinder& c = cylinder();
  const auto linear = SM::sweep<K>(c.volume, c.cap);
  for (auto nodes : {SM::Quadratic_hex::serendipity_20, SM::Quadratic_hex::triquadratic_27}) {
    const auto result = SM::sweep_quadratic<K>(c.volume, c.cap, nodes);
    const Quadratic_mesh& mesh = result.mesh;
    ASSERT_EQ(mesh.number_of_hexes(), linear.mesh.hexes.size());
    EXPECT_EQ(result.report.inverted, 0u);
    EXPECT_GT(result.report.min_scaled_jacobian, 0.3);
    ASSERT_EQ(mesh.boundary_groups.size(), linear.mesh.boundary_groups.size());
    std::size_t side_nodes = 0;
    for (std::size_t g = 0; g < mesh.boundary_groups.size(); ++g) {
      const SM::Boundary_group& group = mesh.boundary_groups[g];
      EXPECT_EQ(group.name, linear.mesh.boundary_groups[g].name);
      EXPECT_EQ(group.faces.size(), linear.mesh.boundary_groups[g].faces.size()) << group.name;
      for (std::uint32_t v : group_nodes(mesh, group)) {
        const Point& p = mesh.points[v];
        if (group.kind == SM::Boundary_group::Kind::linking_side) {
          EXPECT_NEAR(std::hypot(p.x(), p.y()), c.radius, 1e-12) << group.name << " node " << v;
          ++side_nodes;
        } else {
          EXPECT_NEAR(p.z(), group.kind == SM::Boundary_group::Kind::source_cap ? 0.0 : c.height, 1e-12) << group.name;
          EXPECT_LE(std::hypot(p.x(), p.y()), c.radius + 1e-12) << group.name;
        }
      }
    }
    EXPECT_GT(side_nodes, 0u);
    // On the true surface, the quadratic volume is far closer to pi r^2 h than the linear one.
    const double exact = std::acos(-1.0) * c.radius * c.radius * c.height;
    const double quadratic_error = std::abs(quadratic_volume(mesh) - exact) / exact;
    const double linear_error = std::abs(linear_volume(linear.mesh) - exact) / exact;
    EXPECT_LT(quadratic_error, linear_error / 50) << "quadratic " << quadratic_error << ", linear " << linear_error;
    std::printf("cylinder, %d-node hexes: volume error %.3g (linear hexes: %.3g)\n", int(nodes), quadratic_error, linear_error);
  }
}

// The 27 nodes of each quadratic hex are the nodes of a 2 x 2 x 2 block of the refined sweep's
// hexes; its corners, nodes of the refined mesh, not of the coarse linear sweep.
TEST_F(Quadratic, each_hex_is_a_block_of_eight_hexes_of_the_refined_sweep) {
  const Cylinder& c = cylinder();
  const auto result = SM::sweep_quadratic<K>(c.volume, c.cap, SM::Quadratic_hex::triquadratic_27);
  const auto& refined = result.refined.mesh;
  ASSERT_EQ(refined.hexes.size(), 8 * result.mesh.number_of_hexes());
  std::set<std::vector<Xyz>> blocks;
  for (const auto& hex : refined.hexes) {
    std::vector<Xyz> corners;
    for (auto v : hex) corners.push_back(xyz(refined.points[v]));
    std::sort(corners.begin(), corners.end());
    blocks.insert(corners);
  }
  for (std::size_t h = 0; h < result.mesh.number_of_hexes(); ++h)
    for (int octant = 0; octant < 8; ++octant) {
      std::vector<Xyz> corners;
      for (int c8 = 0; c8 < 8; ++c8) {
        const int* a = SM::quadratic_hex_node_position[c8];
        const int node = SM::internal::quadratic_hex_node_at((a[0] + 1) / 2 - (octant & 1 ? 0 : 1),
                                                             (a[1] + 1) / 2 - (octant & 2 ? 0 : 1),
                                                             (a[2] + 1) / 2 - (octant & 4 ? 0 : 1));
        ASSERT_GE(node, 0);
        corners.push_back(xyz(result.mesh.points[result.mesh.hex(h)[node]]));
      }
      std::sort(corners.begin(), corners.end());
      EXPECT_EQ(blocks.count(corners), 1u) << "hex " << h << " octant " << octant;
    }
  // Each quadratic hex is positive at its corners the way its refined hexes are.
  for (std::size_t h = 0; h < result.mesh.number_of_hexes(); ++h) {
    std::array<Point, 8> corners;
    for (int k = 0; k < 8; ++k) corners[std::size_t(k)] = result.mesh.points[result.mesh.hex(h)[k]];
    EXPECT_FALSE(SM::is_inverted<K>(corners)) << "hex " << h;
  }
}

// The cylinder mirrored in z: the source quads, counter-clockwise in (u,v) with the normal
// +z, run against the sweep (-z), so the sweep turns every hex around and the regrouping must
// follow (each hex's first axis then runs along its face's last side).
TEST_F(Quadratic, source_faces_against_the_sweep_give_positive_hexes_on_the_mirrored_cylinder) {
  const Cylinder& c = cylinder();
  const auto mirrored = [](const SM::Function_surface_3<K>& surface) {
    return SM::Function_surface_3<K>(
        [surface](const K::FT& u, const K::FT& v) {
          const Point p = surface(u, v);
          return Point(p.x(), p.y(), -p.z());
        },
        surface.domain());
  };
  SM::Sweep_volume_3<K> volume = c.volume;
  volume.source.surface = mirrored(c.volume.source.surface);
  volume.target.surface = mirrored(c.volume.target.surface);
  for (auto& sides : volume.sides)
    for (auto& side : sides) side.surface = mirrored(side.surface);
  SM::Quad_mesh<K> cap = c.cap;
  for (auto v : cap.vertices()) cap.point(v) = Point(cap.point(v).x(), cap.point(v).y(), -cap.point(v).z());
  const auto straight = SM::sweep_quadratic<K>(c.volume, c.cap, SM::Quadratic_hex::triquadratic_27);
  const auto result = SM::sweep_quadratic<K>(volume, cap, SM::Quadratic_hex::triquadratic_27);
  EXPECT_TRUE(result.refined.statistics.reversed_source_faces);
  EXPECT_FALSE(straight.refined.statistics.reversed_source_faces);
  EXPECT_EQ(result.report.inverted, 0u);
  EXPECT_NEAR(result.report.min_scaled_jacobian, straight.report.min_scaled_jacobian, 1e-9);
  EXPECT_NEAR(quadratic_volume(result.mesh), quadratic_volume(straight.mesh), 1e-12);
  std::size_t side_nodes = 0;
  for (const auto& group : result.mesh.boundary_groups)
    for (std::uint32_t v : group_nodes(result.mesh, group)) {
      const Point& p = result.mesh.points[v];
      if (group.kind == SM::Boundary_group::Kind::linking_side) {
        EXPECT_NEAR(std::hypot(p.x(), p.y()), c.radius, 1e-12) << group.name;
        ++side_nodes;
      } else {
        EXPECT_NEAR(p.z(), group.kind == SM::Boundary_group::Kind::source_cap ? 0.0 : -c.height, 1e-12) << group.name;
      }
    }
  EXPECT_GT(side_nodes, 0u);
}

// A beam of b x h along z, twisted by `twist`, structured nb x nh, `layers` layers.
SM::Quadratic_sweep_result<K> quadratic_beam(double b, double h, double L, std::size_t nb, std::size_t nh, int layers,
                                              double twist, SM::Quadratic_hex nodes,
                                              SM::Level_distribution levels = SM::Level_distribution::uniform(1),
                                              SM::Edge_nodes edge_nodes = SM::Edge_nodes::follow) {
  SM::Profile_sweep_3 description;
  description.path = SM::Sweep_path::segment(P3(0, 0, 0), P3(0, 0, L));
  description.initial_normal = V3(1, 0, 0);  // p along x, q along y
  const auto along = [](std::size_t n) { return SM::Node_distribution::uniform(n); };
  description.source = SM::Profile(SM::Profile_loop::polygon(
      {P2(-b / 2, -h / 2), P2(b / 2, -h / 2), P2(b / 2, h / 2), P2(-b / 2, h / 2)}, {along(nb), along(nh), along(nb), along(nh)}));
  if (twist != 0) description.twist = SM::linear_law(0, twist);
  description.levels = levels.layers() == 1 ? SM::Level_distribution::uniform(layers) : levels;
  auto volume = SM::make_sweep_volume<K>(description);
  volume.loop_names = {"skin"};
  const auto source =
      SM::mesh_cap_structured<K>(volume.source.surface, volume.source.loops[0], {0, nb, nb + nh, 2 * nb + nh});
  auto result = SM::sweep_quadratic<K>(volume, source, nodes, SM::parameters::edge_nodes(edge_nodes));
  result.mesh.volume_names = {"beam"};
  return result;
}

TEST_F(Quadratic, twisted_bar_mid_nodes_lie_on_its_twisted_sides_and_caps) {
  const double b = 1, h = 0.6, L = 4, twist = std::acos(-1.0) / 2;
  for (auto nodes : {SM::Quadratic_hex::serendipity_20, SM::Quadratic_hex::triquadratic_27}) {
    const auto result = quadratic_beam(b, h, L, 3, 2, 6, twist, nodes);
    EXPECT_EQ(result.report.inverted, 0u);
    std::size_t side_nodes = 0;
    for (const auto& group : result.mesh.boundary_groups)
      for (std::uint32_t v : group_nodes(result.mesh, group)) {
        const Point& p = result.mesh.points[v];
        if (group.kind == SM::Boundary_group::Kind::linking_side) {
          // Untwisted, the node is on the rectangle's boundary.
          const double theta = twist * p.z() / L, c = std::cos(theta), s = std::sin(theta);
          const double u = p.x() * c + p.y() * s, w = -p.x() * s + p.y() * c;
          EXPECT_NEAR(std::max(std::abs(u) / (b / 2), std::abs(w) / (h / 2)), 1.0, 1e-12) << group.name << " node " << v;
          ++side_nodes;
        } else {
          EXPECT_NEAR(p.z(), group.kind == SM::Boundary_group::Kind::source_cap ? 0.0 : L, 1e-12) << group.name;
        }
      }
    EXPECT_EQ(side_nodes, 2 * (3 + 2) * 6 * std::size_t(nodes == SM::Quadratic_hex::triquadratic_27 ? 9 : 8));
  }
}

TEST_F(Quadratic, straight_extrusion_of_a_square_has_its_exact_volume_levels_and_perfect_hexes) {
  const double side = 1.5, L = 3;
  const auto levels = SM::Level_distribution::geometric(5, 1.3);
  const auto t = levels.levels<double>();
  for (auto nodes : {SM::Quadratic_hex::serendipity_20, SM::Quadratic_hex::triquadratic_27}) {
    const auto result = quadratic_beam(side, side, L, 3, 3, 5, 0, nodes, levels, SM::Edge_nodes::parameter);
    const Quadratic_mesh& mesh = result.mesh;
    EXPECT_NEAR(quadratic_volume(mesh), side * side * L, 1e-12 * side * side * L);
    EXPECT_EQ(result.report.inverted, 0u);
    EXPECT_NEAR(result.report.min_scaled_jacobian, 1, 1e-9);
    ASSERT_EQ(mesh.node_half_level.size(), mesh.points.size());
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
      const int k = mesh.node_half_level[v];
      const double expected = k % 2 == 0 ? t[std::size_t(k / 2)] : (t[std::size_t(k / 2)] + t[std::size_t(k / 2 + 1)]) / 2;
      EXPECT_NEAR(mesh.points[v].z(), L * expected, 1e-12) << "node " << v << ", half level " << k;
    }
    for (std::size_t h = 0; h < mesh.number_of_hexes(); ++h) EXPECT_EQ(mesh.hex_layer[h], int(h / 9));
  }
}

// --- CalculiX cantilevers --------------------------------------------------------------------

// Clamped on "source" and loaded by P along y on "target", equally on its nodes, through the
// written sets: the mean tip deflection against Timoshenko's (test_solvers.cpp has the formula's
// derivation: bending plus shear with Cowper's coefficient of a rectangle).
double quadratic_cantilever(const Quadratic_mesh& mesh, const std::string& dir, double load) {
  SM::write_hex_mesh(dir + "/beam.inp", mesh, {}, SM::Msh_encoding::binary, "C3D20R");
  std::set<std::uint32_t> tip;
  for (const auto& g : mesh.boundary_groups)
    if (g.name == "target")
      for (std::uint32_t v : group_nodes(mesh, g)) tip.insert(v);
  std::ostringstream step;
  step.precision(17);
  step << "*BOUNDARY\nsource, 1, 3\n*CLOAD\ntarget, 2, " << load / double(tip.size()) << "\n*NODE PRINT, NSET=target\nU\n";
  run_ccx(dir, "cantilever", "beam.inp", "beam", step.str());
  const auto rows = ccx_table(dir, "cantilever", "displacements (vx,vy,vz) for set TARGET");
  EXPECT_EQ(rows.size(), tip.size());
  double sum = 0;
  for (const auto& row : rows) sum += row.at(2);
  return rows.empty() ? 0 : sum / double(rows.size());
}

double timoshenko_tip_deflection(double b, double h, double L, double load) {
  const double I = b * std::pow(h, 3) / 12, A = b * h;
  const double shear_modulus = young / (2 * (1 + poisson)), kappa = 10 * (1 + poisson) / (12 + 11 * poisson);
  return load * std::pow(L, 3) / (3 * young * I) + load * L / (kappa * shear_modulus * A);
}

TEST_F(Quadratic, calculix_c3d20r_cantilever_bends_as_timoshenko_says) {
  const double b = 1, h = 2, L = 20, load = 10;
  const auto result = quadratic_beam(b, h, L, 2, 4, 20, 0, SM::Quadratic_hex::serendipity_20);
  const double computed = quadratic_cantilever(result.mesh, dir_, load), theory = timoshenko_tip_deflection(b, h, L, load);
  EXPECT_NEAR(computed / theory, 1.0, 0.01) << "C3D20R tip deflection " << computed << ", Timoshenko " << theory;
  std::printf("straight cantilever, %zu C3D20R: tip deflection %.6g, Timoshenko %.6g, ratio %.5f\n",
              result.mesh.number_of_hexes(), computed, theory, computed / theory);
}

TEST_F(Quadratic, calculix_twisted_c3d20r_beam_solves_without_jacobian_errors_and_bends_like_its_square_section) {
  const double b = 1, L = 10, load = 1;
  const auto result = quadratic_beam(b, b, L, 3, 3, 15, std::acos(-1.0) / 2, SM::Quadratic_hex::serendipity_20);
  EXPECT_EQ(result.report.inverted, 0u);
  const double computed = quadratic_cantilever(result.mesh, dir_, load), theory = timoshenko_tip_deflection(b, b, L, load);
  EXPECT_NEAR(computed / theory, 1.0, 0.02) << "C3D20R tip deflection " << computed << ", Timoshenko " << theory;
  std::printf("twisted cantilever, %zu C3D20R: tip deflection %.6g, Timoshenko %.6g, ratio %.5f, min scaled Jacobian %.4f\n",
              result.mesh.number_of_hexes(), computed, theory, computed / theory, result.report.min_scaled_jacobian);
}

// --- OpenFOAM -------------------------------------------------------------------------------

// OpenFOAM is a finite-volume code of linear cells: gmshToFoam refuses Gmsh's quadratic hexes
// (and their faces) by name, and exits with an error rather than writing a mesh without them.
TEST_F(Quadratic, gmshtofoam_refuses_quadratic_hexes_by_their_element_type) {
  ASSERT_TRUE(found(SWEEP_MESHER_3_GMSHTOFOAM) && found(SWEEP_MESHER_3_OPENFOAM_DIR))
      << "OpenFOAM (gmshToFoam, etc/controlDict) is not installed: run scripts/install-dependencies";
  fs::create_directories(file("system"));
  std::ofstream(file("system/controlDict"))
      << "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n"
         "application laplacianFoam;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\nendTime 1;\ndeltaT 1;\n"
         "writeControl timeStep;\nwriteInterval 1;\n";
  const auto result = quadratic_beam(1, 1, 4, 2, 2, 4, 0, SM::Quadratic_hex::serendipity_20);
  SM::write_hex_mesh(file("beam.msh"), result.mesh, {}, SM::Msh_encoding::ascii);
  const std::string log = file("log.gmshToFoam");
  EXPECT_NE(run(dir_, "WM_PROJECT_DIR=" + shell_quote(SWEEP_MESHER_3_OPENFOAM_DIR) + " " + shell_quote(SWEEP_MESHER_3_GMSHTOFOAM) +
                          " -case " + shell_quote(dir_) + " beam.msh",
                log),
            0);
  const std::string output = read_file(log);
  EXPECT_NE(output.find("Unhandled element 17"), std::string::npos) << output;
  EXPECT_NE(output.find("higher order mesh"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(file("constant/polyMesh/faces"))) << "gmshToFoam wrote a mesh";
}

// --- The tool ------------------------------------------------------------------------------

TEST_F(Quadratic, tool_writes_quadratic_hexes_with_order_2_and_refuses_formats_without_them) {
  const std::string tool = shell_quote(SWEEP_MESHER_3_TOOL);
  const std::string log = file("tool.log");
  ASSERT_EQ(run(dir_, tool + " --case twisted_squares --order 2 -o q.msh --msh-ascii --report q.json", log), 0) << read_file(log);
  const std::string report = read_file(file("q.json"));
  EXPECT_NE(report.find("\"nodes_per_hex\": 20"), std::string::npos) << report;
  EXPECT_NE(read_file(log).find("20-node"), std::string::npos) << read_file(log);
  const auto cells = read_cells("gmsh", file("q.msh"));
  ASSERT_FALSE(cells.empty());
  std::size_t hexes = 0;
  for (const auto& cell : cells) hexes += cell.kind == "gmsh17" ? 1 : 0;
  EXPECT_GT(hexes, 0u);
  ASSERT_EQ(run(dir_, tool + " --case twisted_squares --order 2 --quadratic-nodes 27 -o q27.vtu", log), 0) << read_file(log);
  EXPECT_TRUE(fs::exists(file("q27_boundary.vtu")));
  const auto vtk_cells = read_cells("vtk", file("q27.vtu"));
  ASSERT_FALSE(vtk_cells.empty());
  EXPECT_EQ(vtk_cells.front().kind, "vtk29");
  // Refused before meshing, with the reason.
  EXPECT_EQ(run(dir_, tool + " --case twisted_squares --order 2 -o q.mesh", log), 2);
  EXPECT_NE(read_file(log).find("Medit"), std::string::npos) << read_file(log);
  EXPECT_EQ(run(dir_, tool + " --case twisted_squares --order 2 --quadratic-nodes 27 -o q.inp", log), 2);
  EXPECT_NE(read_file(log).find("20-node"), std::string::npos) << read_file(log);
  EXPECT_EQ(run(dir_, tool + " --case twisted_squares --order 3 -o q.vtu", log), 2);
  EXPECT_NE(read_file(log).find("--order"), std::string::npos) << read_file(log);
  EXPECT_EQ(run(dir_, tool + " --case twisted_squares --order 2 --layer 1 -o q.vtu", log), 2);
  EXPECT_FALSE(fs::exists(file("q.mesh")) || fs::exists(file("q.inp")));
}

} // namespace
