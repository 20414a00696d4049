// SPDX-License-Identifier: GPL-3.0-or-later
// The mesh writers, checked by reading every file back with independent readers (meshio,
// VTK, Gmsh, netCDF, CGAL's OFF reader): coordinates, connectivity, data, orientation, the
// boundary groups and names in every format; and the atomic-write guarantees when writing fails.
#include <Sweep_mesher_3/IO/write_hex_mesh.h>
#include <Sweep_mesher_3/IO/write_quad_surface.h>
#include <Sweep_mesher_3/internal/atomic_file.h>
#include <Sweep_mesher_3/level_surface.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>
#include "test_support.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace SM = Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = SM::Hex_mesh<Point>;

// A 3x2x2 block of hexes on a sheared, curved grid; volume 1 is the column i = 2, so each
// row of hexes switches volume (the writers must not assume hexes sorted by volume).
Mesh block_mesh() {
  Mesh mesh;
  const int nx = 3, ny = 2, nz = 2;
  auto node = [&](int i, int j, int k) { return std::uint32_t(i + (nx + 1) * (j + (ny + 1) * k)); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        mesh.points.emplace_back(i + 0.1 * std::sin(j + k) + 1.0 / 3, 0.7 * j + 0.05 * i * i - 2.0 / 7,
                                 1.3 * k + 0.02 * i * j + 1e-3 * std::sqrt(2.0));
        mesh.node_level.push_back(k);
      }
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        mesh.hexes.push_back({node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k), node(i, j + 1, k),
                              node(i, j, k + 1), node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1),
                              node(i, j + 1, k + 1)});
        mesh.hex_layer.push_back(k);
        mesh.hex_volume.push_back(i == 2 ? 1 : 0);
      }
  return mesh;
}

SM::Cell_data quality_data(const Mesh& mesh) {
  std::vector<double> values;
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) values.push_back(1.0 / (h + 7) + 0.5);
  return {{"scaled_jacobian", values}};
}

struct Array {
  std::string where, dtype;  // "point" or "cell"; numpy's type name
  std::size_t components = 1;
  std::vector<double> values;
};

// What an independent reader saw, in the text form test/oracles/read_mesh.py prints.
struct Read_back {
  std::vector<std::array<double, 3>> points;
  std::vector<std::string> cell_types;
  std::vector<std::vector<std::size_t>> cells;
  std::map<std::string, Array> arrays;
  std::map<std::string, std::vector<double>> fields;
  std::map<std::string, std::vector<std::vector<long>>> sets;  // "kind name": rows
};

using SM::test_support::read_file;
using SM::test_support::shell_quote;

// Runs `command`, returning its exit status and standard output.
int run(const std::string& command, std::string& output) {
  output.clear();
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return -1;
  char chunk[4096];
  std::size_t got;
  while ((got = std::fread(chunk, 1, sizeof chunk, pipe)) > 0) output.append(chunk, got);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Reads all `paths` in one launch of the oracle (its imports take a second).
std::vector<Read_back> read_back(const std::string& reader, const std::vector<std::string>& paths) {
  const std::string errors = paths.front() + "." + reader + ".err";
  std::string command = SM::test_support::python_oracle("read_mesh.py") + " " + reader;
  for (const std::string& path : paths) command += " " + shell_quote(path);
  std::string output;
  const int status = run(command + " 2>" + shell_quote(errors), output);
  EXPECT_EQ(status, 0) << reader << " failed on " << paths.front() << "...:\n" << read_file(errors);
  std::vector<Read_back> results;
  Read_back result;
  std::istringstream in(output);
  std::string word;
  while (in >> word) {
    if (word == "points") {
      std::size_t n;
      in >> n;
      result.points.resize(n);
      for (auto& p : result.points) in >> p[0] >> p[1] >> p[2];
    } else if (word == "cells") {
      std::size_t n;
      in >> n;
      std::string line;
      std::getline(in, line);
      for (std::size_t c = 0; c < n; ++c) {
        std::getline(in, line);
        std::istringstream cell(line);
        std::string type;
        cell >> type;
        result.cell_types.push_back(type);
        result.cells.emplace_back();
        for (std::size_t v; cell >> v;) result.cells.back().push_back(v);
      }
    } else if (word == "data") {
      Array array;
      std::string name;
      std::size_t count;
      in >> array.where >> name >> count >> array.components >> array.dtype;
      array.values.resize(count * array.components);
      for (double& v : array.values) in >> v;
      result.arrays[array.where + " " + name] = array;
    } else if (word == "field") {
      std::string name, line;
      in >> name;
      std::getline(in, line);
      std::istringstream values(line);
      for (double v; values >> v;) result.fields[name].push_back(v);
    } else if (word == "set") {
      std::string kind, name, line;
      std::size_t rows;
      in >> kind >> name >> rows;
      std::getline(in, line);
      auto& set = result.sets[kind + " " + name];
      for (std::size_t r = 0; r < rows; ++r) {
        std::getline(in, line);
        std::istringstream row(line);
        set.emplace_back();
        for (long v; row >> v;) set.back().push_back(v);
      }
    } else if (word == "end") {
      results.push_back(result);
      result = Read_back();
    }
  }
  EXPECT_EQ(results.size(), paths.size()) << reader << " printed too few meshes:\n" << output;
  results.resize(paths.size());
  return results;
}

Read_back read_back(const std::string& reader, const std::string& path) {
  return read_back(reader, std::vector<std::string>{path}).front();
}

double det3(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

std::array<double, 3> minus(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

// Signed volume of a VTK-ordered hex (six tetrahedra around the diagonal 0-6).
double signed_volume(const std::vector<std::array<double, 3>>& p, const std::vector<std::size_t>& h) {
  const int tets[6][2] = {{1, 2}, {2, 3}, {3, 7}, {7, 4}, {4, 5}, {5, 1}};
  double six_volume = 0;
  for (const auto& t : tets)
    six_volume += det3(minus(p[h[t[0]]], p[h[0]]), minus(p[h[t[1]]], p[h[0]]), minus(p[h[6]], p[h[0]]));
  return six_volume / 6;
}

// The smallest of the eight corner Jacobian determinants of a VTK-ordered hex.
double min_corner_jacobian(const std::vector<std::array<double, 3>>& p, const std::vector<std::size_t>& h) {
  const int around[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                            {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
  double smallest = HUGE_VAL;
  for (int c = 0; c < 8; ++c)
    smallest = std::min(smallest, det3(minus(p[h[around[c][0]]], p[h[c]]), minus(p[h[around[c][1]]], p[h[c]]),
                                       minus(p[h[around[c][2]]], p[h[c]])));
  return smallest;
}

template <class Points>
void expect_same_points(const Points& original, const std::vector<std::array<double, 3>>& read, const std::string& what) {
  ASSERT_EQ(read.size(), original.size()) << what;
  for (std::size_t i = 0; i < read.size(); ++i) {
    // Binary formats carry the doubles, ASCII ones their shortest exact decimal form.
    EXPECT_EQ(read[i][0], CGAL::to_double(original[i].x())) << what << " point " << i;
    EXPECT_EQ(read[i][1], CGAL::to_double(original[i].y())) << what << " point " << i;
    EXPECT_EQ(read[i][2], CGAL::to_double(original[i].z())) << what << " point " << i;
  }
}

template <class Values>
void expect_array(const Read_back& read, const std::string& name, const std::string& where,
                  const Values& expected, const std::string& dtype, const std::string& what) {
  const auto found = read.arrays.find(where + " " + name);
  ASSERT_NE(found, read.arrays.end()) << what << " lacks " << where << " data array " << name;
  EXPECT_EQ(found->second.components, 1u) << what << " " << name;
  if (!dtype.empty()) EXPECT_EQ(found->second.dtype, dtype) << what << " " << name;
  ASSERT_EQ(found->second.values.size(), expected.size()) << what << " " << name;
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(found->second.values[i], double(expected[i])) << what << " " << name << "[" << i << "]";
}

void expect_same_hex_mesh(const Mesh& mesh, const Read_back& read, const std::string& what) {
  expect_same_points(mesh.points, read.points, what);
  ASSERT_EQ(read.cells.size(), mesh.hexes.size()) << what;
  for (std::size_t h = 0; h < read.cells.size(); ++h) {
    EXPECT_EQ(read.cell_types[h], "hexahedron") << what << " cell " << h;
    ASSERT_EQ(read.cells[h], std::vector<std::size_t>(mesh.hexes[h].begin(), mesh.hexes[h].end()))
        << what << " cell " << h;
    EXPECT_GT(signed_volume(read.points, read.cells[h]), 0.1) << what << " cell " << h;
    EXPECT_GT(min_corner_jacobian(read.points, read.cells[h]), 0.1) << what << " cell " << h;
  }
}

template <class Values>
std::vector<std::int32_t> plus_one(const Values& values) {
  std::vector<std::int32_t> result;
  for (std::int32_t v : values) result.push_back(v + 1);
  return result;
}

class Writers : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = SM::test_support::fresh_test_directory("sweep_io");
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string file(const std::string& name) const { return (fs::path(dir_) / name).string(); }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  std::string dir_;
};

TEST_F(Writers, vtu_and_vtk_read_back_identically_with_meshio_and_vtk) {
  const Mesh mesh = block_mesh();
  const SM::Cell_data data = quality_data(mesh);
  const std::vector<std::string> paths = {file("block.vtu"), file("block.vtk")};
  for (const std::string& path : paths) SM::write_hex_mesh(path, mesh, data);
  for (const std::string reader : {"meshio", "vtk"}) {
    const std::vector<Read_back> reads = read_back(reader, paths);
    for (std::size_t f = 0; f < paths.size(); ++f) {
      const std::string what = reader + " reading " + paths[f];
      const Read_back& read = reads[f];
      expect_same_hex_mesh(mesh, read, what);
      expect_array(read, "level", "point", mesh.node_level, "int32", what);
      expect_array(read, "layer", "cell", mesh.hex_layer, "int32", what);
      expect_array(read, "volume", "cell", mesh.hex_volume, "int32", what);
      expect_array(read, "scaled_jacobian", "cell", data[0].second, "float64", what);
      EXPECT_EQ(read.arrays.size(), 4u) << what;
    }
  }
}

// MSH groups the hexes by volume (stably): the order meshio reports them in.
std::vector<std::size_t> grouped_by_volume(const Mesh& mesh) {
  std::vector<std::size_t> order(mesh.hexes.size());
  for (std::size_t h = 0; h < order.size(); ++h) order[h] = h;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return mesh.hex_volume[a] < mesh.hex_volume[b]; });
  return order;
}

template <class Values>
Values permuted(const Values& values, const std::vector<std::size_t>& order) {
  Values result;
  for (std::size_t i : order) result.push_back(values[i]);
  return result;
}

TEST_F(Writers, msh_keeps_volumes_as_named_physical_groups_in_both_encodings) {
  const Mesh mesh = block_mesh();
  const SM::Cell_data data = quality_data(mesh);
  const std::vector<std::size_t> order = grouped_by_volume(mesh);
  ASSERT_FALSE(std::is_sorted(mesh.hex_volume.begin(), mesh.hex_volume.end()))
      << "the test mesh should interleave its volumes";
  Mesh grouped = mesh;
  grouped.hexes = permuted(mesh.hexes, order);
  grouped.hex_layer = permuted(mesh.hex_layer, order);
  grouped.hex_volume = permuted(mesh.hex_volume, order);
  SM::write_hex_mesh(file("binary.msh"), mesh, data);
  SM::write_hex_mesh(file("ascii.msh"), mesh, data, SM::Msh_encoding::ascii);
  EXPECT_EQ(read_file(file("binary.msh")).substr(0, 20), "$MeshFormat\n4.1 1 8\n");
  EXPECT_EQ(read_file(file("ascii.msh")).substr(0, 20), "$MeshFormat\n4.1 0 8\n");
  const std::vector<Read_back> reads = read_back("meshio", {file("binary.msh"), file("ascii.msh")});
  for (const Read_back& read : reads) {
    const std::string what = std::string("meshio reading ") + (&read == &reads[0] ? "binary.msh" : "ascii.msh");
    expect_same_hex_mesh(grouped, read, what);
    expect_array(read, "gmsh:physical", "cell", plus_one(grouped.hex_volume), "", what);
    expect_array(read, "gmsh:geometrical", "cell", plus_one(grouped.hex_volume), "", what);
    expect_array(read, "level", "point", mesh.node_level, "", what);
    expect_array(read, "layer", "cell", grouped.hex_layer, "", what);
    expect_array(read, "volume", "cell", grouped.hex_volume, "", what);
    expect_array(read, "scaled_jacobian", "cell", permuted(data[0].second, order), "", what);
    EXPECT_EQ(read.fields.at("volume_0"), (std::vector<double>{1, 3})) << what;
    EXPECT_EQ(read.fields.at("volume_1"), (std::vector<double>{2, 3})) << what;
  }
  // Sorted by volume, the hexes keep their order and element tags are index + 1.
  SM::write_msh(file("sorted.msh"), grouped, {}, SM::Msh_encoding::ascii);
  const std::string text = read_file(file("sorted.msh"));
  const std::size_t elements = text.find("$Elements\n");
  ASSERT_NE(elements, std::string::npos);
  std::istringstream in(text.substr(elements + 10));
  std::size_t blocks, count, min_tag, max_tag;
  in >> blocks >> count >> min_tag >> max_tag;
  EXPECT_EQ(blocks, 2u);
  EXPECT_EQ(count, mesh.hexes.size());
  std::size_t tag = 1;
  for (std::size_t b = 0; b < blocks; ++b) {
    int dim, entity, type;
    std::size_t in_block;
    in >> dim >> entity >> type >> in_block;
    EXPECT_EQ(dim, 3);
    EXPECT_EQ(type, 5);
    for (std::size_t e = 0; e < in_block; ++e, ++tag) {
      std::size_t element_tag, node;
      in >> element_tag;
      EXPECT_EQ(element_tag, tag);
      EXPECT_EQ(entity, grouped.hex_volume[tag - 1] + 1);
      for (int k = 0; k < 8; ++k) {
        in >> node;
        EXPECT_EQ(node, grouped.hexes[tag - 1][std::size_t(k)] + 1u) << "element " << tag;
      }
    }
  }
  EXPECT_EQ(tag, mesh.hexes.size() + 1);
}

// The hexahedra of an MSH 2.2 file as Gmsh saves it: tags and corner positions. Gmsh
// renumbers nodes and elements on saving, so elements are matched to ours by geometry.
struct Gmsh_element {
  int type;
  std::vector<long> tags;
  std::vector<std::array<double, 3>> corners;
};

std::vector<Gmsh_element> read_msh22(const std::string& path) {
  std::ifstream in(path);
  std::string word;
  std::map<std::size_t, std::array<double, 3>> nodes;
  std::vector<Gmsh_element> elements;
  while (in >> word) {
    if (word == "$Nodes") {
      std::size_t n, tag;
      in >> n;
      for (std::size_t i = 0; i < n; ++i) {
        in >> tag;
        in >> nodes[tag][0] >> nodes[tag][1] >> nodes[tag][2];
      }
    } else if (word == "$Elements") {
      std::size_t n, tag, count, node;
      in >> n;
      for (std::size_t e = 0; e < n; ++e) {
        Gmsh_element element;
        in >> tag >> element.type >> count;
        element.tags.resize(count);
        for (long& t : element.tags) in >> t;
        const int corners = element.type == 5 ? 8 : element.type == 3 ? 4 : 0;
        for (int k = 0; k < corners; ++k) {
          in >> node;
          element.corners.push_back(nodes.at(node));
        }
        elements.push_back(element);
      }
    }
  }
  return elements;
}

// Each of Gmsh's elements is one of our hexes, corner by corner in the same order (Gmsh prints
// coordinates with 16 digits: matched to 1e-12), in entity (and physical group) volume + 1.
void expect_gmsh_elements_are_the_hexes(const Mesh& mesh, const std::vector<Gmsh_element>& elements,
                                        bool physical_groups) {
  auto key = [](const std::array<double, 3>& p) {
    return std::array<long long, 3>{std::llround(p[0] * 1e9), std::llround(p[1] * 1e9), std::llround(p[2] * 1e9)};
  };
  std::map<std::vector<std::array<long long, 3>>, std::size_t> hex_at;
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    std::vector<std::array<long long, 3>> corners;
    for (std::uint32_t v : mesh.hexes[h]) corners.push_back(key({mesh.points[v].x(), mesh.points[v].y(), mesh.points[v].z()}));
    hex_at[corners] = h;
  }
  std::vector<int> seen(mesh.hexes.size(), 0);
  ASSERT_EQ(elements.size(), mesh.hexes.size());
  for (const Gmsh_element& e : elements) {
    ASSERT_EQ(e.type, 5);
    std::vector<std::array<long long, 3>> corners;
    for (const auto& c : e.corners) corners.push_back(key(c));
    const auto found = hex_at.find(corners);
    ASSERT_NE(found, hex_at.end()) << "Gmsh holds a hexahedron that is not ours (or reordered)";
    const std::size_t h = found->second;
    ++seen[h];
    for (int k = 0; k < 8; ++k) {
      const Point& p = mesh.points[mesh.hexes[h][std::size_t(k)]];
      EXPECT_NEAR(e.corners[std::size_t(k)][0], p.x(), 1e-12);
      EXPECT_NEAR(e.corners[std::size_t(k)][1], p.y(), 1e-12);
      EXPECT_NEAR(e.corners[std::size_t(k)][2], p.z(), 1e-12);
    }
    const long volume = mesh.hex_volume.empty() ? 0 : mesh.hex_volume[h];
    EXPECT_EQ(e.tags[0], physical_groups ? volume + 1 : 0) << "physical group of hex " << h;
    EXPECT_EQ(e.tags[1], volume + 1) << "elementary entity of hex " << h;
  }
  EXPECT_EQ(seen, std::vector<int>(mesh.hexes.size(), 1));
}

// Gmsh itself loads the file (nodes, hexahedra, the data views) and saves it as MSH 2.2.
void expect_gmsh_reads(const Mesh& mesh, const std::string& path, const std::string& out_path,
                       std::size_t views, double jacobian_min, double jacobian_max) {
  const std::string script = path + ".geo";
  {
    std::ofstream geo(script);
    geo << "Merge \"" << path << "\";\n"
        << "Printf(\"nodes %g\", Mesh.NbNodes);\n"
        << "Printf(\"hexahedra %g\", Mesh.NbHexahedra);\n"
        << "Printf(\"views %g\", PostProcessing.NbViews);\n"
        << "For i In {0:PostProcessing.NbViews-1}\n"
        << "  Printf(\"view %.17g %.17g\", View[i].Min, View[i].Max);\n"
        << "EndFor\n"
        << "Mesh.MshFileVersion = 2.2;\nSave \"" << out_path << "\";\n";
  }
  std::string output;
  ASSERT_EQ(run(shell_quote(SWEEP_MESHER_3_GMSH) + " " + shell_quote(script) + " -parse_and_exit 2>&1", output), 0)
      << output;
  EXPECT_EQ(output.find("Error"), std::string::npos) << output;
  EXPECT_NE(output.find("\nnodes " + std::to_string(mesh.points.size()) + "\n"), std::string::npos) << output;
  EXPECT_NE(output.find("\nhexahedra " + std::to_string(mesh.hexes.size()) + "\n"), std::string::npos) << output;
  EXPECT_NE(output.find("\nviews " + std::to_string(views) + "\n"), std::string::npos) << output;
  if (views > 0) {
    std::ostringstream expected;
    expected.precision(17);
    expected << "\nview " << jacobian_min << " " << jacobian_max << "\n";
    EXPECT_NE(output.find(expected.str()), std::string::npos) << "scaled_jacobian view\n" << output;
  }
  expect_gmsh_elements_are_the_hexes(mesh, read_msh22(out_path), true);
}

TEST_F(Writers, gmsh_loads_both_msh_encodings) {
  const Mesh mesh = block_mesh();
  const SM::Cell_data data = quality_data(mesh);
  const auto [low, high] = std::minmax_element(data[0].second.begin(), data[0].second.end());
  SM::write_msh(file("binary.msh"), mesh, data);
  expect_gmsh_reads(mesh, file("binary.msh"), file("binary_22.msh"), 4, *low, *high);
  SM::write_msh(file("ascii.msh"), mesh, data, SM::Msh_encoding::ascii);
  expect_gmsh_reads(mesh, file("ascii.msh"), file("ascii_22.msh"), 4, *low, *high);
}

TEST_F(Writers, msh_without_volumes_has_one_volume_entity) {
  Mesh mesh = block_mesh();
  mesh.hex_volume.clear();
  mesh.hex_layer.clear();
  mesh.node_level.clear();
  SM::write_msh(file("plain.msh"), mesh);
  const Read_back read = read_back("meshio", file("plain.msh"));
  expect_same_hex_mesh(mesh, read, "plain.msh");
  expect_array(read, "gmsh:physical", "cell", std::vector<int>(mesh.hexes.size(), 1), "", "plain.msh");
  EXPECT_EQ(read.fields.size(), 1u);
  EXPECT_EQ(read.fields.at("volume_0"), (std::vector<double>{1, 3}));
  expect_gmsh_reads(mesh, file("plain.msh"), file("plain_22.msh"), 0, 0, 0);
}

TEST_F(Writers, medit_refs_are_levels_and_volumes_and_gmsh_agrees_on_the_node_order) {
  const Mesh mesh = block_mesh();
  SM::write_hex_mesh(file("block.mesh"), mesh, quality_data(mesh));
  const Read_back read = read_back("meshio", file("block.mesh"));
  expect_same_hex_mesh(mesh, read, "meshio reading block.mesh");
  expect_array(read, "medit:ref", "point", mesh.node_level, "", "block.mesh");
  expect_array(read, "medit:ref", "cell", plus_one(mesh.hex_volume), "", "block.mesh");
  EXPECT_EQ(read_file(file("block.mesh")).substr(0, 36), "MeshVersionFormatted 2\n\nDimension 3\n");
  // Gmsh's Medit reader puts reference r into elementary entity r, without physical groups.
  std::string output;
  ASSERT_EQ(run(shell_quote(SWEEP_MESHER_3_GMSH) + " " + shell_quote(file("block.mesh")) +
                    " -save -format msh22 -o " + shell_quote(file("block_22.msh")) + " 2>&1",
                output),
            0)
      << output;
  expect_gmsh_elements_are_the_hexes(mesh, read_msh22(file("block_22.msh")), false);
}

TEST_F(Writers, exact_kernel_coordinates_are_written_as_nearest_doubles) {
  using EK = CGAL::Exact_predicates_exact_constructions_kernel;
  const Mesh inexact = block_mesh();
  SM::Hex_mesh<EK::Point_3> mesh;
  for (const Point& p : inexact.points) mesh.points.emplace_back(EK::FT(p.x()) / 3, EK::FT(p.y()) / 3, EK::FT(p.z()) / 3);
  mesh.hexes = inexact.hexes;
  SM::write_hex_mesh(file("exact.vtu"), mesh);
  SM::write_hex_mesh(file("exact.mesh"), mesh);
  for (const Read_back& read : read_back("meshio", {file("exact.vtu"), file("exact.mesh")})) {
    expect_same_points(mesh.points, read.points, "exact kernel");
    ASSERT_EQ(read.cells.size(), mesh.hexes.size());
    for (const auto& cell : read.cells) EXPECT_GT(signed_volume(read.points, cell), 0.0);
  }
}

// The bottom level of the block as a cap surface: quads counter-clockwise seen from above.
struct Surface {
  std::vector<Point> points;
  std::vector<std::array<std::uint32_t, 4>> quads;
  std::vector<std::int32_t> tag;
};

Surface bottom_surface() {
  const Mesh mesh = block_mesh();
  Surface s;
  s.points.assign(mesh.points.begin(), mesh.points.begin() + 12);
  for (std::size_t h = 0; h < 6; ++h) s.quads.push_back({mesh.hexes[h][0], mesh.hexes[h][1], mesh.hexes[h][2], mesh.hexes[h][3]});
  for (std::int32_t i = 0; i < 12; ++i) s.tag.push_back(i % 4 == 3 ? 7 : i % 2);
  return s;
}

void expect_same_surface(const Surface& s, const Read_back& read, const std::string& what) {
  expect_same_points(s.points, read.points, what);
  ASSERT_EQ(read.cells.size(), s.quads.size()) << what;
  for (std::size_t q = 0; q < s.quads.size(); ++q) {
    EXPECT_EQ(read.cell_types[q], "quad") << what;
    EXPECT_EQ(read.cells[q], std::vector<std::size_t>(s.quads[q].begin(), s.quads[q].end())) << what << " quad " << q;
    // Upward normal: the diagonals' cross product has positive z.
    const auto& c = read.cells[q];
    const auto d1 = minus(read.points[c[2]], read.points[c[0]]), d2 = minus(read.points[c[3]], read.points[c[1]]);
    EXPECT_GT(d1[0] * d2[1] - d1[1] * d2[0], 0.1) << what << " quad " << q;
  }
}

TEST_F(Writers, quad_surfaces_read_back_in_every_format) {
  const Surface s = bottom_surface();
  const SM::Point_data data = {{"tag", s.tag}};
  const std::vector<std::string> names = {"cap.vtu", "cap.vtk", "cap.msh", "cap_ascii.msh", "cap.mesh"};
  std::vector<std::string> paths;
  for (const std::string& name : names) {
    paths.push_back(file(name));
    SM::write_quad_surface(paths.back(), s.points, s.quads, data,
                           name == "cap_ascii.msh" ? SM::Msh_encoding::ascii : SM::Msh_encoding::binary);
  }
  const std::vector<Read_back> by_meshio = read_back("meshio", paths);
  const std::vector<Read_back> by_vtk = read_back("vtk", {paths[0], paths[1]});
  for (std::size_t f = 0; f < names.size() + by_vtk.size(); ++f) {
    const bool vtk = f >= names.size();
    const std::string& name = names[vtk ? f - names.size() : f];
    const Read_back& read = vtk ? by_vtk[f - names.size()] : by_meshio[f];
    const std::string what = (vtk ? "vtk reading " : "meshio reading ") + name;
    expect_same_surface(s, read, what);
    if (name == "cap.mesh") {
      expect_array(read, "medit:ref", "point", s.tag, "", what);
      expect_array(read, "medit:ref", "cell", std::vector<int>(s.quads.size(), 1), "", what);
    } else {
      expect_array(read, "tag", "point", s.tag, name.find(".msh") != std::string::npos ? "" : "int32", what);
    }
    if (name.find(".msh") != std::string::npos) {
      expect_array(read, "gmsh:physical", "cell", std::vector<int>(s.quads.size(), 1), "", what);
      EXPECT_EQ(read.fields.at("surface_0"), (std::vector<double>{1, 2})) << what;
    }
  }
  for (const std::string name : {"cap.msh", "cap_ascii.msh"}) {
    const std::string script = file(name) + ".geo";
    std::ofstream(script) << "Merge \"" << file(name) << "\";\n"
                          << "Printf(\"quadrangles %g nodes %g views %g\", Mesh.NbQuadrangles, Mesh.NbNodes, "
                             "PostProcessing.NbViews);\n";
    std::string output;
    ASSERT_EQ(run(shell_quote(SWEEP_MESHER_3_GMSH) + " " + shell_quote(script) + " -parse_and_exit 2>&1", output), 0)
        << output;
    EXPECT_NE(output.find("\nquadrangles 6 nodes 12 views 1\n"), std::string::npos) << "Gmsh reading " << name << "\n" << output;
  }
}

TEST_F(Writers, quad_surface_off_reads_back_with_cgal) {
  // meshio's OFF reader only takes triangles, so CGAL's reader checks this format.
  const Surface s = bottom_surface();
  SM::write_quad_surface(file("cap.off"), s.points, s.quads);
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> faces;
  ASSERT_TRUE(CGAL::IO::read_OFF(file("cap.off"), points, faces));
  ASSERT_EQ(points.size(), s.points.size());
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_EQ(points[i], s.points[i]) << "point " << i;
  ASSERT_EQ(faces.size(), s.quads.size());
  for (std::size_t q = 0; q < faces.size(); ++q)
    EXPECT_EQ(faces[q], std::vector<std::size_t>(s.quads[q].begin(), s.quads[q].end())) << "quad " << q;
}

TEST_F(Writers, surface_mesh_helper_writes_its_quads) {
  const Surface s = bottom_surface();
  CGAL::Surface_mesh<Point> sm;
  std::vector<CGAL::Surface_mesh<Point>::Vertex_index> v;
  for (const Point& p : s.points) v.push_back(sm.add_vertex(p));
  for (const auto& q : s.quads) ASSERT_TRUE(sm.add_face(v[q[0]], v[q[1]], v[q[2]], v[q[3]]).is_valid());
  SM::write_quad_mesh(file("sm.vtu"), sm, {{"tag", s.tag}});
  const Read_back read = read_back("vtk", file("sm.vtu"));
  expect_same_surface(s, read, "Surface_mesh to sm.vtu");
  expect_array(read, "tag", "point", s.tag, "int32", "sm.vtu");

  // A separate triangle: not a quad mesh any more.
  ASSERT_TRUE(sm.add_face(sm.add_vertex(Point(5, 0, 0)), sm.add_vertex(Point(6, 0, 0)),
                          sm.add_vertex(Point(5, 1, 0))).is_valid());
  try {
    SM::write_quad_mesh(file("tri.vtu"), sm);
    FAIL() << "a triangle was written";
  } catch (const SM::Sweep_error& e) {
    EXPECT_EQ(e.code(), SM::Error_code::invalid_mesh);
    EXPECT_NE(std::string(e.what()).find("3 vertices"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(file("tri.vtu")));
}

// --- boundary groups ---------------------------------------------------------------------

using SM::test_support::expect_error;


// The block with its boundary in six groups, one for each face of a hex (bottom 0, top 1,
// front 2, right 3, back 4, left 5), an interface between its two volumes, and the volumes
// named (mixed case and '-' are kept as given).
Mesh grouped_block_mesh() {
  Mesh mesh = block_mesh();
  const int nx = 3, ny = 2, nz = 2;
  using Kind = SM::Boundary_group::Kind;
  mesh.boundary_groups = {{"bottom", Kind::source_cap, {}},    {"top", Kind::target_cap, {}},
                          {"front", Kind::linking_side, {}},   {"right", Kind::linking_side, {}},
                          {"back", Kind::linking_side, {}},    {"left", Kind::linking_side, {}},
                          {"between", Kind::interface, {}}};
  auto& g = mesh.boundary_groups;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::uint32_t h = std::uint32_t(i + nx * (j + ny * k));
        if (k == 0) g[0].faces.push_back({h, 0});
        if (k == nz - 1) g[1].faces.push_back({h, 1});
        if (j == 0) g[2].faces.push_back({h, 2});
        if (i == nx - 1) g[3].faces.push_back({h, 3});
        if (j == ny - 1) g[4].faces.push_back({h, 4});
        if (i == 0) g[5].faces.push_back({h, 5});
        if (i == 1) g[6].faces.push_back({h, 3});  // hexes i = 1 (volume 0) touch i = 2 (volume 1)
      }
  mesh.volume_names = {"Left_part", "right-part"};
  return mesh;
}

std::vector<std::size_t> face_nodes(const Mesh& mesh, const SM::Hex_face& f) {
  std::vector<std::size_t> nodes;
  for (int k = 0; k < 4; ++k) nodes.push_back(mesh.hexes[f.hex][std::size_t(SM::outward_hex_faces[f.face][k])]);
  return nodes;
}

// Whether quad `q` of `points` faces away from the centroid of hex `h` of `mesh` (the
// diagonals' cross product against the offset from the centroid): orientation by geometry.
bool faces_out_of(const Mesh& mesh, std::size_t h, const std::vector<std::array<double, 3>>& points,
                  const std::vector<std::size_t>& q) {
  std::array<double, 3> centroid{0, 0, 0}, middle{0, 0, 0};
  for (std::uint32_t v : mesh.hexes[h])
    for (int d = 0; d < 3; ++d) centroid[std::size_t(d)] += CGAL::to_double(mesh.points[v][d]) / 8;
  for (std::size_t v : q)
    for (std::size_t d = 0; d < 3; ++d) middle[d] += points[v][d] / 4;
  const auto a = minus(points[q[2]], points[q[0]]), b = minus(points[q[3]], points[q[1]]);
  const std::array<double, 3> normal{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  const auto out = minus(middle, centroid);
  return normal[0] * out[0] + normal[1] * out[1] + normal[2] * out[2] > 0;
}

std::vector<std::array<double, 3>> as_arrays(const std::vector<Point>& points) {
  std::vector<std::array<double, 3>> result;
  for (const Point& p : points) result.push_back({p.x(), p.y(), p.z()});
  return result;
}

// `a` is `b` read from another start vertex (Exodus readers rebuild a side from their own tables).
bool same_cycle(std::vector<std::size_t> a, const std::vector<std::size_t>& b) {
  for (std::size_t turn = 0; turn < a.size(); ++turn) {
    if (a == b) return true;
    std::rotate(a.begin(), a.begin() + 1, a.end());
  }
  return false;
}

// The group's nodes, ascending and distinct; `base` 1 for 1-based numbers.
std::vector<long> group_nodes(const Mesh& mesh, const SM::Boundary_group& group, long base) {
  std::vector<long> nodes;
  for (const auto& f : group.faces)
    for (std::size_t v : face_nodes(mesh, f)) nodes.push_back(long(v) + base);
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

TEST_F(Writers, msh_carries_each_boundary_group_as_named_quads_and_the_volumes_by_name) {
  const Mesh mesh = grouped_block_mesh();
  const SM::Cell_data data = quality_data(mesh);
  const std::vector<std::size_t> order = grouped_by_volume(mesh);
  const auto hexes = permuted(mesh.hexes, order);
  const auto volumes = permuted(mesh.hex_volume, order);
  SM::write_msh(file("binary.msh"), mesh, data);
  SM::write_msh(file("ascii.msh"), mesh, data, SM::Msh_encoding::ascii);
  const std::vector<Read_back> reads = read_back("meshio", {file("binary.msh"), file("ascii.msh")});
  const std::size_t volume_tags = 2;  // the groups' physical tags follow the volumes'
  for (const Read_back& read : reads) {
    const std::string what = std::string("meshio reading ") + (&read == &reads[0] ? "binary.msh" : "ascii.msh");
    expect_same_points(mesh.points, read.points, what);
    std::size_t faces = 0;
    for (const auto& g : mesh.boundary_groups) faces += g.faces.size();
    ASSERT_EQ(read.cells.size(), hexes.size() + faces) << what;
    std::vector<std::int32_t> physical, layer;
    std::vector<double> jacobian;
    for (std::size_t h = 0; h < hexes.size(); ++h) {
      EXPECT_EQ(read.cells[h], std::vector<std::size_t>(hexes[h].begin(), hexes[h].end())) << what;
      physical.push_back(volumes[h] + 1);
      layer.push_back(mesh.hex_layer[order[h]]);
      jacobian.push_back(data[0].second[order[h]]);
    }
    std::size_t cell = hexes.size();
    for (std::size_t g = 0; g < mesh.boundary_groups.size(); ++g)
      for (const SM::Hex_face& f : mesh.boundary_groups[g].faces) {
        EXPECT_EQ(read.cell_types[cell], "quad") << what;
        EXPECT_EQ(read.cells[cell], face_nodes(mesh, f)) << what << " group " << g;
        EXPECT_TRUE(faces_out_of(mesh, f.hex, read.points, read.cells[cell])) << what << " group " << g;
        physical.push_back(std::int32_t(volume_tags + 1 + g));
        layer.push_back(mesh.hex_layer[f.hex]);  // a quad carries its hex's values
        jacobian.push_back(data[0].second[f.hex]);
        ++cell;
      }
    expect_array(read, "gmsh:physical", "cell", physical, "", what);
    expect_array(read, "gmsh:geometrical", "cell", physical, "", what);
    expect_array(read, "layer", "cell", layer, "", what);
    expect_array(read, "scaled_jacobian", "cell", jacobian, "", what);
    expect_array(read, "level", "point", mesh.node_level, "", what);
    EXPECT_EQ(read.fields.at("Left_part"), (std::vector<double>{1, 3})) << what;
    EXPECT_EQ(read.fields.at("right-part"), (std::vector<double>{2, 3})) << what;
    for (std::size_t g = 0; g < mesh.boundary_groups.size(); ++g)
      EXPECT_EQ(read.fields.at(mesh.boundary_groups[g].name), (std::vector<double>{double(volume_tags + 1 + g), 2}))
          << what;
    EXPECT_EQ(read.fields.size(), 2 + mesh.boundary_groups.size()) << what;
  }

  // Gmsh loads both and saves them as MSH 2.2 with the physical names; its quads are ours,
  // corner by corner, each in the physical group of its boundary group.
  for (const std::string name : {"binary.msh", "ascii.msh"}) {
    const std::string saved = file(name + ".22.msh");
    std::string output;
    ASSERT_EQ(run(shell_quote(SWEEP_MESHER_3_GMSH) + " " + shell_quote(file(name)) + " -save -format msh22 -o " +
                      shell_quote(saved) + " 2>&1",
                  output),
              0)
        << output;
    const std::string text = read_file(saved);
    for (std::size_t g = 0; g < mesh.boundary_groups.size(); ++g)
      EXPECT_NE(text.find("\n2 " + std::to_string(volume_tags + 1 + g) + " \"" + mesh.boundary_groups[g].name + "\"\n"),
                std::string::npos)
          << "Gmsh's " << saved << " lacks the physical name of group " << g;
    EXPECT_NE(text.find("\n3 1 \"Left_part\"\n"), std::string::npos) << saved;
    EXPECT_NE(text.find("\n3 2 \"right-part\"\n"), std::string::npos) << saved;
    std::map<std::vector<std::array<double, 3>>, std::size_t> group_of;  // a face's corners, in order
    for (std::size_t g = 0; g < mesh.boundary_groups.size(); ++g)
      for (const auto& f : mesh.boundary_groups[g].faces) {
        std::vector<std::array<double, 3>> corners;
        for (std::size_t v : face_nodes(mesh, f)) corners.push_back({mesh.points[v].x(), mesh.points[v].y(), mesh.points[v].z()});
        group_of[corners] = g;
      }
    std::vector<std::size_t> quads(mesh.boundary_groups.size(), 0);
    for (const Gmsh_element& e : read_msh22(saved)) {
      if (e.type != 3) continue;
      // Gmsh prints 16 digits: match to the nearest face of ours.
      std::size_t best = 0;
      double distance = HUGE_VAL;
      for (const auto& [corners, g] : group_of) {
        double d = 0;
        for (int k = 0; k < 4; ++k) d += std::hypot(corners[std::size_t(k)][0] - e.corners[std::size_t(k)][0],
                                                    corners[std::size_t(k)][1] - e.corners[std::size_t(k)][1],
                                                    corners[std::size_t(k)][2] - e.corners[std::size_t(k)][2]);
        if (d < distance) distance = d, best = g;
      }
      EXPECT_LT(distance, 1e-12) << "Gmsh holds a quad that is none of our faces (or reordered)";
      EXPECT_EQ(e.tags[0], long(volume_tags + 1 + best)) << "physical group of a quad of group " << best;
      ++quads[best];
    }
    for (std::size_t g = 0; g < mesh.boundary_groups.size(); ++g)
      EXPECT_EQ(quads[g], mesh.boundary_groups[g].faces.size()) << "Gmsh's quads of group " << g;
  }
}

TEST_F(Writers, vtk_formats_write_the_groups_beside_the_mesh_with_ids_names_and_node_numbers) {
  const Mesh mesh = grouped_block_mesh();
  EXPECT_EQ(SM::boundary_file_path("dir.v1/mesh.vtu"), "dir.v1/mesh_boundary.vtu");
  EXPECT_EQ(SM::boundary_file_path("dir.v1/mesh"), "dir.v1/mesh_boundary");
  const std::vector<std::string> paths = {file("block.vtu"), file("block.vtk")};
  for (const std::string& path : paths) SM::write_hex_mesh(path, mesh, quality_data(mesh));
  EXPECT_EQ(entries(), (std::vector<std::string>{"block.vtk", "block.vtu", "block_boundary.vtk", "block_boundary.vtu"}));
  const std::vector<std::string> boundaries = {file("block_boundary.vtu"), file("block_boundary.vtk")};
  for (const std::string reader : {"meshio", "vtk"}) {
    const std::vector<Read_back> volumes = read_back(reader, paths);
    for (std::size_t f = 0; f < paths.size(); ++f) expect_same_hex_mesh(mesh, volumes[f], reader + " reading " + paths[f]);
    const std::vector<Read_back> reads = read_back(reader, boundaries);
    for (std::size_t f = 0; f < reads.size(); ++f) {
      const Read_back& read = reads[f];
      const std::string what = reader + " reading " + boundaries[f];
      const auto id = read.arrays.find("point node_id");
      ASSERT_NE(id, read.arrays.end()) << what;
      EXPECT_EQ(id->second.dtype, "int32") << what;
      // The points are the nodes the groups use, ascending, at their coordinates.
      std::vector<long> used;
      for (const auto& group : mesh.boundary_groups)
        for (long v : group_nodes(mesh, group, 0)) used.push_back(v);
      std::sort(used.begin(), used.end());
      used.erase(std::unique(used.begin(), used.end()), used.end());
      ASSERT_EQ(id->second.values, std::vector<double>(used.begin(), used.end())) << what;
      std::vector<Point> points;
      for (long v : used) points.push_back(mesh.points[std::size_t(v)]);
      expect_same_points(points, read.points, what);
      std::vector<std::int32_t> group, hex;
      std::size_t cell = 0;
      for (std::size_t g = 0; g < mesh.boundary_groups.size(); ++g)
        for (const SM::Hex_face& face : mesh.boundary_groups[g].faces) {
          ASSERT_LT(cell, read.cells.size()) << what;
          EXPECT_EQ(read.cell_types[cell], "quad") << what;
          std::vector<std::size_t> nodes;
          for (std::size_t local : read.cells[cell]) nodes.push_back(std::size_t(id->second.values[local]));
          EXPECT_EQ(nodes, face_nodes(mesh, face)) << what << " group " << g;
          EXPECT_TRUE(faces_out_of(mesh, face.hex, read.points, read.cells[cell])) << what;
          group.push_back(std::int32_t(g));
          hex.push_back(std::int32_t(face.hex));
          ++cell;
        }
      EXPECT_EQ(cell, read.cells.size()) << what;
      expect_array(read, "group", "cell", group, "int32", what);
      expect_array(read, "hex", "cell", hex, "int32", what);
      ASSERT_EQ(read.fields.size(), mesh.boundary_groups.size()) << what;
      for (std::size_t g = 0; g < mesh.boundary_groups.size(); ++g)
        EXPECT_EQ(read.fields.at(mesh.boundary_groups[g].name), std::vector<double>{double(g)}) << what;
    }
  }
}

TEST_F(Writers, medit_holds_the_groups_as_quadrilaterals_referenced_by_group) {
  const Mesh mesh = grouped_block_mesh();
  SM::write_hex_mesh(file("block.mesh"), mesh);
  const Read_back read = read_back("meshio", file("block.mesh"));
  expect_same_points(mesh.points, read.points, "block.mesh");
  std::vector<std::int32_t> refs;
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    EXPECT_EQ(read.cells[h], std::vector<std::size_t>(mesh.hexes[h].begin(), mesh.hexes[h].end()));
    refs.push_back(mesh.hex_volume[h] + 1);
  }
  std::size_t cell = mesh.hexes.size();
  for (std::size_t g = 0; g < mesh.boundary_groups.size(); ++g)
    for (const SM::Hex_face& f : mesh.boundary_groups[g].faces) {
      ASSERT_LT(cell, read.cells.size());
      EXPECT_EQ(read.cell_types[cell], "quad");
      EXPECT_EQ(read.cells[cell], face_nodes(mesh, f)) << "group " << g;
      refs.push_back(std::int32_t(g + 1));
      ++cell;
    }
  EXPECT_EQ(cell, read.cells.size());
  expect_array(read, "medit:ref", "cell", refs, "", "block.mesh");
  const std::string text = read_file(file("block.mesh"));
  EXPECT_NE(text.find("# boundary group 7: between\n"), std::string::npos);
  EXPECT_NE(text.find("# volume 2: right-part\n"), std::string::npos);
  // Gmsh reads it too: reference r becomes elementary entity r, of quads and of hexes.
  std::string output;
  ASSERT_EQ(run(shell_quote(SWEEP_MESHER_3_GMSH) + " " + shell_quote(file("block.mesh")) + " -save -format msh22 -o " +
                    shell_quote(file("block_22.msh")) + " 2>&1",
                output),
            0)
      << output;
  std::vector<std::size_t> quads(mesh.boundary_groups.size() + 1, 0);
  for (const Gmsh_element& e : read_msh22(file("block_22.msh")))
    if (e.type == 3 && e.tags[1] >= 1 && std::size_t(e.tags[1]) <= mesh.boundary_groups.size()) ++quads[std::size_t(e.tags[1])];
  for (std::size_t g = 0; g < mesh.boundary_groups.size(); ++g)
    EXPECT_EQ(quads[g + 1], mesh.boundary_groups[g].faces.size()) << "Gmsh's quads of group " << g;
}

// The *SURFACE data lines of `name`: (element, label) as written.
std::vector<std::pair<long, std::string>> abaqus_surface(const std::string& text, const std::string& name) {
  std::vector<std::pair<long, std::string>> lines;
  const std::size_t start = text.find("*SURFACE, NAME=" + name + ", TYPE=ELEMENT\n");
  if (start == std::string::npos) return lines;
  std::istringstream in(text.substr(text.find('\n', start) + 1));
  std::string line;
  while (std::getline(in, line) && !line.empty() && line[0] != '*') {
    const std::size_t comma = line.find(',');
    lines.emplace_back(std::stol(line.substr(0, comma)), line.substr(comma + 2));
  }
  return lines;
}

TEST_F(Writers, abaqus_input_has_nodes_elements_and_the_sets_and_surfaces_of_each_group_and_volume) {
  Mesh mesh = grouped_block_mesh();
  // CalculiX reads 20 characters of a real: this one's shortest form has 23.
  mesh.points[7] = Point(-1.2345678901234567e-05, 0.7 - 2.0 / 7, 1e-3 * std::sqrt(2.0));
  SM::write_abaqus(file("block.inp"), mesh, "c3d8i");
  SM::write_hex_mesh(file("plain.inp"), mesh);
  const std::string text = read_file(file("block.inp"));
  EXPECT_NE(text.find("*ELEMENT, TYPE=C3D8I, ELSET=Left_part\n"), std::string::npos);
  EXPECT_NE(read_file(file("plain.inp")).find("*ELEMENT, TYPE=C3D8, ELSET=right-part\n"), std::string::npos);
  EXPECT_NE(text.find("\n8, -1.2345678901235e-05, "), std::string::npos) << "not cut to 20 characters";
  // Every real fits CalculiX's 20 characters: exact when its shortest form does.
  {
    std::istringstream nodes(text.substr(text.find("*NODE\n") + 6, text.find("*ELEMENT") - text.find("*NODE\n") - 6));
    std::string line;
    while (std::getline(nodes, line))
      for (std::size_t start = line.find(", "); start != std::string::npos; start = line.find(", ", start + 2)) {
        const std::size_t end = line.find(", ", start + 2);
        EXPECT_LE((end == std::string::npos ? line.size() : end) - start - 2, 20u) << line;
      }
  }
  const Read_back read = read_back("meshio", file("block.inp"));
  ASSERT_EQ(read.points.size(), mesh.points.size());
  std::size_t exact = 0;
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      const double x = mesh.points[i][d];
      char shortest[32];
      if (std::to_chars(shortest, shortest + 32, x).ptr - shortest <= 20) {
        EXPECT_EQ(read.points[i][std::size_t(d)], x) << "point " << i;
        ++exact;
      } else {
        EXPECT_NEAR(read.points[i][std::size_t(d)], x, 5e-14 * std::abs(x)) << "point " << i;
      }
    }
  EXPECT_GT(exact, mesh.points.size());
  // meshio numbers the cells in file order: volume after volume.
  const std::vector<std::size_t> order = grouped_by_volume(mesh);
  ASSERT_EQ(read.cells.size(), mesh.hexes.size());
  for (std::size_t c = 0; c < order.size(); ++c)
    EXPECT_EQ(read.cells[c], std::vector<std::size_t>(mesh.hexes[order[c]].begin(), mesh.hexes[order[c]].end()));
  for (std::size_t g = 0; g < mesh.boundary_groups.size(); ++g) {
    const SM::Boundary_group& group = mesh.boundary_groups[g];
    std::vector<std::vector<long>> nodes;
    for (long v : group_nodes(mesh, group, 0)) nodes.push_back({v});
    EXPECT_EQ(read.sets.at("points " + group.name), nodes) << group.name;
    const auto surface = abaqus_surface(text, group.name);
    ASSERT_EQ(surface.size(), group.faces.size()) << group.name;
    std::vector<long> elements;
    for (std::size_t i = 0; i < surface.size(); ++i) {
      EXPECT_EQ(surface[i].first, long(group.faces[i].hex) + 1) << group.name;
      EXPECT_EQ(surface[i].second, "S" + std::to_string(SM::abaqus_face_label[group.faces[i].face])) << group.name;
      elements.push_back(long(group.faces[i].hex));
    }
    std::sort(elements.begin(), elements.end());
    elements.erase(std::unique(elements.begin(), elements.end()), elements.end());
    std::vector<long> read_elements;  // meshio: (block, index in block)
    for (const auto& row : read.sets.at("cells " + group.name + "_elements"))
      read_elements.push_back(long(order[std::size_t(row[0] == 0 ? row[1] : row[1] + 8)]));
    std::sort(read_elements.begin(), read_elements.end());
    EXPECT_EQ(read_elements, elements) << group.name;
  }
  for (std::int32_t v = 0; v < 2; ++v) {
    std::vector<long> nodes;
    for (std::size_t h = 0; h < mesh.hexes.size(); ++h)
      if (mesh.hex_volume[h] == v) nodes.insert(nodes.end(), mesh.hexes[h].begin(), mesh.hexes[h].end());
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    std::vector<long> read_nodes;
    for (const auto& row : read.sets.at("points " + mesh.volume_names[std::size_t(v)])) read_nodes.push_back(row[0]);
    EXPECT_EQ(read_nodes, nodes) << mesh.volume_names[std::size_t(v)];
    EXPECT_EQ(read.sets.at("cells " + mesh.volume_names[std::size_t(v)]).size(), v == 0 ? 8u : 4u);
  }
  Mesh clash = mesh;  // group "right"'s element set against a volume's name
  clash.volume_names[0] = "right_elements";
  expect_error([&] { SM::write_abaqus(file("bad.inp"), clash); }, SM::Error_code::invalid_argument,
               "two element sets would be named 'RIGHT_ELEMENTS'");
  expect_error([&] { SM::write_abaqus(file("bad.inp"), mesh, "C3D20R"); }, SM::Error_code::invalid_argument,
               "Abaqus element type 'C3D20R' does not fit 8-node hexahedra");
  expect_error([&] { SM::write_abaqus(file("bad.inp"), mesh, "C3D8, X"); }, SM::Error_code::invalid_argument,
               "'C3D8, X'");
  EXPECT_FALSE(fs::exists(file("bad.inp")));
}

TEST_F(Writers, exodus_has_a_named_block_per_volume_and_a_named_side_set_and_node_set_per_group) {
#ifndef SWEEP_MESHER_3_WITH_EXODUS
  FAIL() << "built without the Exodus II library (Debian: libexodusii-dev): the Exodus writer is untested";
#else
  Mesh mesh = grouped_block_mesh();
  const std::string long_name(SM::internal::max_name_length - 5, 'n');
  mesh.boundary_groups[6].name = long_name + "_long";  // beyond Exodus's default of 32 characters
  const SM::Cell_data data = quality_data(mesh);
  SM::write_exodus(file("block.exo"), mesh, data);
  SM::write_hex_mesh(file("block.e"), mesh, data);
  const std::vector<Read_back> reads = read_back("exodus", {file("block.exo"), file("block.e")});
  const std::vector<std::size_t> order = grouped_by_volume(mesh);
  for (const Read_back& read : reads) {
    const std::string what = std::string("reading ") + (&read == &reads[0] ? "block.exo" : "block.e");
    expect_same_points(mesh.points, read.points, what);
    ASSERT_EQ(read.cells.size(), mesh.hexes.size()) << what;
    std::vector<long> position(mesh.hexes.size());  // Exodus's element number of each hex
    std::vector<std::vector<long>> element_map;
    for (std::size_t c = 0; c < order.size(); ++c) {
      EXPECT_EQ(read.cell_types[c], "hexahedron") << what;
      EXPECT_EQ(read.cells[c], std::vector<std::size_t>(mesh.hexes[order[c]].begin(), mesh.hexes[order[c]].end())) << what;
      position[order[c]] = long(c) + 1;
      element_map.push_back({long(order[c]) + 1});
    }
    EXPECT_EQ(read.sets.at("element_map -"), element_map) << what;
    std::string group_names;
    for (const auto& g : mesh.boundary_groups) group_names += (group_names.empty() ? "" : ",") + g.name;
    EXPECT_EQ(read.sets.count("names_blocks Left_part,right-part"), 1u) << what;
    EXPECT_EQ(read.sets.count("names_sidesets " + group_names), 1u) << what;
    EXPECT_EQ(read.sets.count("names_nodesets " + group_names), 1u) << what;
    for (const SM::Boundary_group& group : mesh.boundary_groups) {
      const auto& sides = read.sets.at("sides " + group.name);
      const auto& faces = read.sets.at("vtk_faces " + group.name);
      ASSERT_EQ(sides.size(), group.faces.size()) << what << " " << group.name;
      ASSERT_EQ(faces.size(), group.faces.size()) << what << " " << group.name;
      for (std::size_t i = 0; i < group.faces.size(); ++i) {
        const SM::Hex_face& f = group.faces[i];
        EXPECT_EQ(sides[i], (std::vector<long>{position[f.hex], SM::exodus_hex_side[f.face]})) << what;
        // VTK rebuilds the side from its own table: the same face, seen from outside.
        const std::vector<std::size_t> vtk_face(faces[i].begin(), faces[i].end());
        EXPECT_TRUE(same_cycle(vtk_face, face_nodes(mesh, f)))
            << what << " " << group.name << " face " << i << ": side " << sides[i][1] << " of element " << sides[i][0];
      }
      std::vector<std::vector<long>> nodes;
      for (long v : group_nodes(mesh, group, 0)) nodes.push_back({v});
      EXPECT_EQ(read.sets.at("nodeset " + group.name), nodes) << what;
    }
    expect_array(read, "level", "point", mesh.node_level, "float64", what);
    expect_array(read, "layer", "cell", permuted(mesh.hex_layer, order), "float64", what);
    expect_array(read, "scaled_jacobian", "cell", permuted(data[0].second, order), "float64", what);
  }
  // An unwritable place is an io_error naming the file, and leaves nothing behind.
  const std::vector<std::string> before = entries();
  const std::string missing = file("no_such_dir/block.exo");
  expect_error([&] { SM::write_exodus(missing, mesh); }, SM::Error_code::io_error,
               "cannot write '" + missing + "': No such file or directory");
  fs::create_directory(file("a_directory.exo"));
  expect_error([&] { SM::write_exodus(file("a_directory.exo"), mesh); }, SM::Error_code::io_error, "is a directory");
  fs::remove(file("a_directory.exo"));
  EXPECT_EQ(entries(), before);
#endif
}

TEST_F(Writers, bad_names_and_faces_are_rejected_by_every_writer_before_any_file_is_touched) {
  const Mesh good = grouped_block_mesh();
  std::vector<std::pair<Mesh, std::string>> bad;
  const auto with = [&](auto&& change, const std::string& message) {
    Mesh mesh = good;
    change(mesh);
    bad.emplace_back(mesh, message);
  };
  with([](Mesh& m) { m.boundary_groups[3].name = "top"; }, "boundary group 3 and boundary group 1 have the same name 'top'");
  with([](Mesh& m) { m.boundary_groups[3].name = "TOP"; }, "same name 'TOP' (names are compared ignoring case)");
  with([](Mesh& m) { m.boundary_groups[0].name = "left_PART"; },
       "boundary group 0 and volume 0 have the same name 'left_PART'");
  with([](Mesh& m) { m.volume_names[1] = "Left_part"; }, "volume 1 and volume 0 have the same name");
  with([](Mesh& m) { m.boundary_groups[2].name = "front face"; }, "boundary group 2 'front face' is not a valid name");
  with([](Mesh& m) { m.boundary_groups[2].name = "0front"; }, "'0front' is not a valid name: it must begin with a letter");
  with([](Mesh& m) { m.boundary_groups[2].name = ""; }, "boundary group 2 '' is not a valid name");
  with([](Mesh& m) { m.boundary_groups[2].name = "x\"y"; }, "is not a valid name");
  with([](Mesh& m) { m.boundary_groups[2].name = std::string(65, 'a'); }, "at most 64 characters");
  with([](Mesh& m) { m.volume_names.pop_back(); }, "the mesh names 1 volumes but its hexahedra lie in 2");
  with([](Mesh& m) { m.boundary_groups[4].faces[1].hex = 12; },
       "boundary group 'back': its face 1 (face 4 of hex 12) is not in the mesh, which has 12 hexahedra");
  with([](Mesh& m) { m.boundary_groups[4].faces[1].face = 6; }, "its face 1 (face 6 of hex 4) is not in the mesh");
  with([](Mesh& m) { m.boundary_groups[5].faces.push_back(m.boundary_groups[5].faces[2]); },
       "boundary group 'left' holds face 5 of hex 6 twice");
  std::vector<std::string> formats = {"mesh.vtu", "mesh.vtk", "mesh.msh", "mesh.mesh", "mesh.inp"};
#ifdef SWEEP_MESHER_3_WITH_EXODUS
  formats.push_back("mesh.exo");
#endif
  for (const auto& [mesh, message] : bad)
    for (const std::string& name : formats)
      expect_error([&, m = &mesh] { SM::write_hex_mesh(file(name), *m); }, SM::Error_code::invalid_argument, message);
  EXPECT_TRUE(entries().empty());
  // All writers accept the mesh itself, and a group without faces.
  Mesh with_empty_group = good;
  with_empty_group.boundary_groups.push_back({"empty", SM::Boundary_group::Kind::other, {}});
  for (const std::string& name : formats) {
    SM::write_hex_mesh(file(name), good);
    SM::write_hex_mesh(file("empty_" + name), with_empty_group);
  }
}

TEST_F(Writers, vtk_mesh_and_its_boundary_file_appear_together_or_not_at_all) {
  const Mesh mesh = grouped_block_mesh();
  fs::create_directory(file("mesh_boundary.vtu"));  // the boundary cannot be written
  expect_error([&] { SM::write_vtu(file("mesh.vtu"), mesh); }, SM::Error_code::io_error, "is a directory");
  EXPECT_EQ(entries(), std::vector<std::string>{"mesh_boundary.vtu"});
  Mesh no_groups = mesh;
  no_groups.boundary_groups.clear();
  SM::write_vtu(file("mesh.vtu"), no_groups);  // no groups, no boundary file
  EXPECT_EQ(entries(), (std::vector<std::string>{"mesh.vtu", "mesh_boundary.vtu"}));
}

TEST_F(Writers, a_level_surface_keeps_the_hex_meshs_node_numbers) {
  const Mesh mesh = block_mesh();
  for (int level = 0; level < 3; ++level) {
    const auto surface = SM::level_surface(mesh, level);
    ASSERT_EQ(surface.node_id.size(), surface.points.size());
    ASSERT_EQ(surface.points.size(), 12u);
    for (std::size_t i = 0; i < surface.points.size(); ++i) {
      EXPECT_EQ(surface.points[i], mesh.points[std::size_t(surface.node_id[i])]);
      EXPECT_EQ(mesh.node_level[std::size_t(surface.node_id[i])], level);
    }
    SM::write_quad_surface(file("level.vtu"), surface.points, surface.quads, {{"node_id", surface.node_id}});
    expect_array(read_back("vtk", file("level.vtu")), "node_id", "point", surface.node_id, "int32", "level.vtu");
  }
}

// --- failures ------------------------------------------------------------------------------

TEST_F(Writers, missing_directory_or_file_in_the_path_is_an_io_error_naming_the_path) {
  const Mesh mesh = block_mesh();
  for (const std::string ext : {".vtu", ".vtk", ".msh", ".mesh", ".inp"}) {
    const std::string path = file("no_such_dir/mesh" + ext);
    expect_error([&] { SM::write_hex_mesh(path, mesh); }, SM::Error_code::io_error,
                 "cannot write '" + path + "': No such file or directory");
  }
  std::ofstream(file("plain.txt")) << "x";
  const std::string under_file = file("plain.txt/mesh.vtu");
  expect_error([&] { SM::write_vtu(under_file, mesh); }, SM::Error_code::io_error,
               "cannot write '" + under_file + "': Not a directory");
  fs::create_directory(file("a_directory.vtu"));
  expect_error([&] { SM::write_vtu(file("a_directory.vtu"), mesh); }, SM::Error_code::io_error,
               "is a directory");
  EXPECT_EQ(entries(), (std::vector<std::string>{"a_directory.vtu", "plain.txt"}));
}

TEST_F(Writers, read_only_target_is_refused_and_kept) {
  const Mesh mesh = block_mesh();
  const std::string path = file("locked.msh");
  std::ofstream(path) << "old content";
  fs::permissions(path, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  expect_error([&] { SM::write_msh(path, mesh); }, SM::Error_code::io_error,
               "cannot write '" + path + "': the file is read-only");
  EXPECT_EQ(read_file(path), "old content");
  EXPECT_EQ(entries(), std::vector<std::string>{"locked.msh"});
}

TEST_F(Writers, replacing_a_file_keeps_its_permissions) {
  const Mesh mesh = block_mesh();
  const std::string path = file("shared.vtu");
  std::ofstream(path) << "old content";
  const fs::perms mode = fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read;
  fs::permissions(path, mode);
  SM::write_vtu(path, mesh);
  EXPECT_EQ(fs::status(path).permissions(), mode);
  EXPECT_EQ(read_file(path).substr(0, 21), "<?xml version=\"1.0\"?>");
  EXPECT_EQ(entries(), std::vector<std::string>{"shared.vtu"});
}

TEST_F(Writers, bad_input_is_rejected_before_any_file_is_touched) {
  const std::string path = file("target.vtu");
  std::ofstream(path) << "old content";
  const Mesh good = block_mesh();

  Mesh nan = good;
  nan.points[5] = Point(0, std::nan(""), 0);
  expect_error([&] { SM::write_hex_mesh(path, nan); }, SM::Error_code::invalid_argument,
               "point 5 has a non-finite coordinate");
  Mesh out_of_range = good;
  out_of_range.hexes[3][6] = 99;
  expect_error([&] { SM::write_hex_mesh(path, out_of_range); }, SM::Error_code::invalid_mesh,
               "hexahedron 3 refers to point 99 of 36");
  Mesh short_layer = good;
  short_layer.hex_layer.pop_back();
  expect_error([&] { SM::write_hex_mesh(path, short_layer); }, SM::Error_code::invalid_argument,
               "'layer' has 11 values for 12 hexahedra");
  Mesh negative_volume = good;
  negative_volume.hex_volume[2] = -1;
  expect_error([&] { SM::write_hex_mesh(path, negative_volume); }, SM::Error_code::invalid_argument,
               "hexahedron 2 has volume -1");
  expect_error([&] { SM::write_hex_mesh(path, good, {{"bad name", std::vector<double>(12, 1.0)}}); },
               SM::Error_code::invalid_argument, "'bad name'");
  expect_error([&] { SM::write_hex_mesh(path, good, {{"layer", std::vector<double>(12, 1.0)}}); },
               SM::Error_code::invalid_argument, "two data arrays are named 'layer'");
  std::vector<double> jacobian(12, 0.5);
  jacobian[4] = std::nan("");
  expect_error([&] { SM::write_hex_mesh(path, good, {{"scaled_jacobian", jacobian}}); },
               SM::Error_code::invalid_argument, "non-finite value at cell 4");
  expect_error([&] { SM::write_hex_mesh(file("mesh.stl"), good); }, SM::Error_code::invalid_argument,
               "unknown extension '.stl'; supported: .vtu, .vtk, .msh, .mesh, .inp");
  expect_error([&] { SM::write_quad_surface(file("cap.obj"), good.points, {}); },
               SM::Error_code::invalid_argument, "supported: .vtu, .vtk, .msh, .mesh, .off");
  EXPECT_EQ(read_file(path), "old content");
  EXPECT_EQ(entries(), std::vector<std::string>{"target.vtu"});
}

TEST_F(Writers, exception_while_filling_leaves_no_partial_file_and_the_target_unchanged) {
  const std::string path = file("target.msh");
  std::ofstream(path) << "old content";
  const std::string big(3 << 20, 'x');  // larger than the buffer, so it reaches the disk
  EXPECT_THROW(SM::internal::write_file_atomically(path,
                                                   [&](SM::internal::Atomic_file& f) {
                                                     f.write(big);
                                                     throw std::runtime_error("stop midway");
                                                   }),
               std::runtime_error);
  EXPECT_EQ(read_file(path), "old content");
  EXPECT_EQ(entries(), std::vector<std::string>{"target.msh"});
  EXPECT_THROW(SM::internal::write_file_atomically(file("fresh.msh"),
                                                   [&](SM::internal::Atomic_file& f) {
                                                     f.write(big);
                                                     throw std::runtime_error("stop midway");
                                                   }),
               std::runtime_error);
  EXPECT_EQ(entries(), std::vector<std::string>{"target.msh"});
}

TEST_F(Writers, write_error_midway_leaves_no_partial_file_and_the_target_unchanged) {
  // A file-size limit makes the disk refuse the rest of the file halfway (EFBIG).
  const Mesh mesh = block_mesh();
  Mesh big;
  for (int copy = 0; copy < 2000; ++copy) {
    const std::uint32_t offset = std::uint32_t(big.points.size());
    big.points.insert(big.points.end(), mesh.points.begin(), mesh.points.end());
    for (auto h : mesh.hexes) {
      for (auto& v : h) v += offset;
      big.hexes.push_back(h);
    }
  }
  const std::string path = file("target.vtu");
  std::ofstream(path) << "old content";
  rlimit saved;
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto previous_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit limited = saved;
  limited.rlim_cur = 1 << 20;  // 1 MiB; the file needs about 2.5 MiB
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limited), 0);
  for (const std::string name : {"target.vtu", "fresh.vtk", "fresh.msh"}) {
    const std::string target = file(name);
    expect_error([&] { SM::write_hex_mesh(target, big); }, SM::Error_code::io_error,
                 "cannot write '" + target + "': File too large");
  }
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous_handler);
  EXPECT_EQ(read_file(path), "old content");
  EXPECT_EQ(entries(), std::vector<std::string>{"target.vtu"});
  SM::write_hex_mesh(path, big);  // and it works once the limit is gone
  EXPECT_GT(fs::file_size(path), std::uintmax_t(1 << 20));
}

} // namespace
