// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of build_linear_cell_complex: cell and attribute counts, validity, 3-free faces against
// the mesh's own boundary, point positions, per-cell volumes and orientation, and the errors
// on non-manifold or inconsistently oriented input.
#include <Sweep_mesher_3/Linear_cell_complex_builder.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using Sweep_mesher_3::Error_code;
using Sweep_mesher_3::Hex_mesh;
using Sweep_mesher_3::Sweep_error;

// An nx*ny*nz block of unit cells whose level k is turned by twist*k radians about the z axis
// through the block's centre (twist 0: a plain grid with integer coordinates).
template <class K>
Hex_mesh<typename K::Point_3> block(int nx, int ny, int nz, double twist = 0) {
  Hex_mesh<typename K::Point_3> mesh;
  auto id = [&](int i, int j, int k) { return std::uint32_t((k * (ny + 1) + j) * (nx + 1) + i); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        if (twist == 0) {
          mesh.points.emplace_back(i, j, k);
        } else {
          const double x = i - nx / 2.0, y = j - ny / 2.0, a = twist * k;
          mesh.points.emplace_back(x * std::cos(a) - y * std::sin(a),
                                   x * std::sin(a) + y * std::cos(a), k);
        }
      }
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        mesh.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                              id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                              id(i, j + 1, k + 1)});
  return mesh;
}

// Faces of the hex array met once, counted without the builder's tables.
template <class Mesh>
std::size_t count_boundary_faces(const Mesh& mesh) {
  static const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                  {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::map<std::vector<std::uint32_t>, int> count;
  for (const auto& hex : mesh.hexes)
    for (const auto& f : faces) {
      std::vector<std::uint32_t> key{hex[f[0]], hex[f[1]], hex[f[2]], hex[f[3]]};
      std::sort(key.begin(), key.end());
      ++count[key];
    }
  std::size_t n = 0;
  for (const auto& [key, c] : count) n += (c == 1);
  return n;
}

// Signed volume enclosed by outward faces, each split into four triangles at its vertex
// average, so that the value does not depend on where a face's cycle starts.
template <class K>
typename K::FT polyhedron_volume(const std::vector<std::vector<typename K::Point_3>>& faces) {
  typename K::FT v = 0;
  for (const auto& f : faces) {
    typename K::Vector_3 c = CGAL::NULL_VECTOR;
    for (const auto& p : f) c = c + (p - CGAL::ORIGIN);
    const typename K::Point_3 m = CGAL::ORIGIN + c / typename K::FT(int(f.size()));
    for (std::size_t i = 0; i < f.size(); ++i) {
      const typename K::Vector_3 a = f[i] - CGAL::ORIGIN, b = f[(i + 1) % f.size()] - CGAL::ORIGIN,
                                 e = m - CGAL::ORIGIN;
      v = v + CGAL::determinant(a, b, e) / 6;
    }
  }
  return v;
}

// Volume of the 3-cell of dart d. CGAL's make_hexahedron runs beta1 clockwise seen from
// outside on a positive hexahedron, so the face cycles are reversed.
template <class K, class LCC>
typename K::FT cell_volume(LCC& lcc, typename LCC::Dart_handle d) {
  std::vector<std::vector<typename K::Point_3>> faces;
  for (auto f = lcc.template one_dart_per_incident_cell<2, 3>(d).begin(),
            end = lcc.template one_dart_per_incident_cell<2, 3>(d).end();
       f != end; ++f) {
    std::vector<typename K::Point_3> face;
    const typename LCC::Dart_handle start = f;
    typename LCC::Dart_handle e = start;
    do {
      face.push_back(lcc.point(e));
      e = lcc.beta(e, 0);
    } while (e != start);
    faces.push_back(face);
  }
  return polyhedron_volume<K>(faces);
}

template <class K, class Mesh>
typename K::FT hex_volume(const Mesh& mesh, std::size_t h) {
  static const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                  {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::vector<std::vector<typename K::Point_3>> fs;
  for (const auto& f : faces)
    fs.push_back({mesh.points[mesh.hexes[h][f[0]]], mesh.points[mesh.hexes[h][f[1]]],
                  mesh.points[mesh.hexes[h][f[2]]], mesh.points[mesh.hexes[h][f[3]]]});
  return polyhedron_volume<K>(fs);
}

// Everything the builder promises, checked on `mesh`; returns the per-cell volumes, matched
// to the hexes through the cells' point sets.
template <class K, class LCC>
std::vector<typename K::FT> check_complex(const Hex_mesh<typename K::Point_3>& mesh, LCC& lcc) {
  EXPECT_TRUE(lcc.is_valid());
  EXPECT_EQ(lcc.template one_dart_per_cell<3>().size(), mesh.hexes.size());
  EXPECT_EQ(lcc.number_of_vertex_attributes(), mesh.points.size());
  EXPECT_EQ(lcc.template one_dart_per_cell<0>().size(), mesh.points.size());
  EXPECT_EQ(lcc.number_of_darts(), 24 * mesh.hexes.size());

  std::size_t free_faces = 0, faces = 0;
  for (auto d = lcc.template one_dart_per_cell<2>().begin(),
            end = lcc.template one_dart_per_cell<2>().end();
       d != end; ++d) {
    ++faces;
    free_faces += lcc.template is_free<3>(d);
  }
  const std::size_t boundary = count_boundary_faces(mesh);
  EXPECT_EQ(free_faces, boundary);
  EXPECT_EQ(faces, (6 * mesh.hexes.size() + boundary) / 2);

  // Attributes come in point order and carry the mesh's exact positions.
  std::size_t p = 0;
  for (auto a = lcc.vertex_attributes().begin(); a != lcc.vertex_attributes().end(); ++a, ++p)
    EXPECT_TRUE(a->point() == mesh.points[p]) << "point " << p;

  std::map<typename K::Point_3, std::uint32_t> index;
  for (std::uint32_t i = 0; i < mesh.points.size(); ++i) index[mesh.points[i]] = i;
  std::map<std::vector<std::uint32_t>, std::size_t> hex_of;
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    std::vector<std::uint32_t> key(mesh.hexes[h].begin(), mesh.hexes[h].end());
    std::sort(key.begin(), key.end());
    hex_of[key] = h;
  }
  std::vector<typename K::FT> volumes(mesh.hexes.size(), -1);
  for (auto d = lcc.template one_dart_per_cell<3>().begin(),
            end = lcc.template one_dart_per_cell<3>().end();
       d != end; ++d) {
    std::vector<std::uint32_t> key;
    for (auto v = lcc.template one_dart_per_incident_cell<0, 3>(d).begin(),
              vend = lcc.template one_dart_per_incident_cell<0, 3>(d).end();
         v != vend; ++v)
      key.push_back(index.at(lcc.point(v)));
    std::sort(key.begin(), key.end());
    auto h = hex_of.find(key);
    EXPECT_TRUE(h != hex_of.end()) << "a 3-cell whose 8 points are no hexahedron of the mesh";
    if (h != hex_of.end()) volumes[h->second] = cell_volume<K>(lcc, d);
  }
  return volumes;
}

TEST(Linear_cell_complex_builder, make_hexahedron_argument_order_from_vtk) {
  // The convention the builder follows: CGAL's constructor on a VTK-ordered unit cube,
  // permuted as (v0,v1,v2,v3,v7,v4,v5,v6), gives a cell of volume +1 under cell_volume.
  const auto cube = block<Epick>(1, 1, 1);
  const auto& v = cube.points;
  const auto& n = cube.hexes[0];
  Sweep_mesher_3::Hex_linear_cell_complex<Epick> lcc;
  auto d = lcc.make_hexahedron(v[n[0]], v[n[1]], v[n[2]], v[n[3]], v[n[7]], v[n[4]], v[n[5]],
                               v[n[6]]);
  EXPECT_DOUBLE_EQ(cell_volume<Epick>(lcc, d), 1.0);
  // The same cube from the builder: same orientation.
  Sweep_mesher_3::Hex_linear_cell_complex<Epick> built;
  Sweep_mesher_3::build_linear_cell_complex(cube, built);
  EXPECT_DOUBLE_EQ(cell_volume<Epick>(built, built.darts().begin()), 1.0);
}

TEST(Linear_cell_complex_builder, block_3x3x3) {
  const auto mesh = block<Epick>(3, 3, 3);
  Sweep_mesher_3::Hex_linear_cell_complex<Epick> lcc;
  Sweep_mesher_3::build_linear_cell_complex(mesh, lcc);
  EXPECT_EQ(count_boundary_faces(mesh), 54u);
  const auto volumes = check_complex<Epick>(mesh, lcc);
  for (std::size_t h = 0; h < volumes.size(); ++h) EXPECT_DOUBLE_EQ(volumes[h], 1.0) << h;
  // Interior vertices are shared by the 8 hexes around them: 24 darts, one 0-cell.
  const auto a = std::next(lcc.vertex_attributes().begin(), 1 + 4 + 16);  // point (1,1,1)
  ASSERT_TRUE(a->point() == Epick::Point_3(1, 1, 1));
  EXPECT_EQ(lcc.template darts_of_cell<0>(lcc.template dart_of_attribute<0>(a)).size(), 24u);
}

TEST(Linear_cell_complex_builder, twisted_block) {
  const auto mesh = block<Epick>(3, 2, 4, 0.25);
  Sweep_mesher_3::Hex_linear_cell_complex<Epick> lcc;
  Sweep_mesher_3::build_linear_cell_complex(mesh, lcc);
  const auto volumes = check_complex<Epick>(mesh, lcc);
  for (std::size_t h = 0; h < volumes.size(); ++h) {
    EXPECT_GT(volumes[h], 0.5) << h;
    EXPECT_NEAR(volumes[h], hex_volume<Epick>(mesh, h), 1e-12) << h;
  }
}

TEST(Linear_cell_complex_builder, exact_kernel) {
  const auto mesh = block<Epeck>(2, 1, 2);
  Sweep_mesher_3::Hex_linear_cell_complex<Epeck> lcc;
  Sweep_mesher_3::build_linear_cell_complex(mesh, lcc);
  const auto volumes = check_complex<Epeck>(mesh, lcc);
  for (const auto& v : volumes) EXPECT_TRUE(v == 1);
}

// A complex whose vertices and volumes carry an index: the builder fills them in.
struct Indexed_items {
  template <class LCC>
  struct Dart_wrapper {
    using Vertex_attribute = CGAL::Cell_attribute_with_point<LCC, std::uint32_t>;
    using Volume_attribute = CGAL::Cell_attribute<LCC, std::size_t>;
    using Attributes = std::tuple<Vertex_attribute, void, void, Volume_attribute>;
  };
};

TEST(Linear_cell_complex_builder, indices_in_attribute_infos) {
  using LCC = CGAL::Linear_cell_complex_for_combinatorial_map<
      3, 3, CGAL::Linear_cell_complex_traits<3, Epick>, Indexed_items>;
  const auto mesh = block<Epick>(2, 2, 1, 0.1);
  LCC lcc;
  Sweep_mesher_3::build_linear_cell_complex(mesh, lcc);
  ASSERT_TRUE(lcc.is_valid());
  for (auto a = lcc.vertex_attributes().begin(); a != lcc.vertex_attributes().end(); ++a)
    EXPECT_TRUE(a->point() == mesh.points.at(a->info()));
  ASSERT_EQ(lcc.attributes<3>().size(), mesh.hexes.size());
  for (auto d = lcc.darts().begin(); d != lcc.darts().end(); ++d) {
    const std::size_t h = lcc.attribute<3>(d)->info();
    const auto& hex = mesh.hexes.at(h);
    EXPECT_NE(std::find(hex.begin(), hex.end(), lcc.vertex_attribute(d)->info()), hex.end());
  }
}

// Expects build_linear_cell_complex to throw invalid_mesh with `text` in its message and to
// leave the complex empty.
void expect_invalid(const Hex_mesh<Epick::Point_3>& mesh, const std::string& text) {
  Sweep_mesher_3::Hex_linear_cell_complex<Epick> lcc;
  try {
    Sweep_mesher_3::build_linear_cell_complex(mesh, lcc);
    ADD_FAILURE() << "no error; expected: " << text;
  } catch (const Sweep_error& e) {
    EXPECT_EQ(e.code(), Error_code::invalid_mesh);
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
  EXPECT_EQ(lcc.number_of_darts(), 0u);
  EXPECT_EQ(lcc.number_of_vertex_attributes(), 0u);
}

TEST(Linear_cell_complex_builder, face_shared_by_three_hexes_is_an_error) {
  auto mesh = block<Epick>(1, 1, 2);  // hexes 0 and 1 share face (4,5,6,7)
  const std::uint32_t base = std::uint32_t(mesh.points.size());
  for (std::uint32_t i = 4; i < 8; ++i)
    mesh.points.emplace_back(mesh.points[i].x() + 0.5, mesh.points[i].y(), 3);
  mesh.hexes.push_back({4, 5, 6, 7, base, base + 1, base + 2, base + 3});
  expect_invalid(mesh, "face (4,5,6,7) is shared by more than two hexahedra (0, 1 and 2)");
}

TEST(Linear_cell_complex_builder, other_bad_meshes_are_errors) {
  auto reversed = block<Epick>(1, 1, 2);
  auto& h = reversed.hexes[1];
  std::swap_ranges(h.begin(), h.begin() + 4, h.begin() + 4);  // upside down
  expect_invalid(reversed, "inconsistently oriented");

  // A second cube on [-1,0]x[1,2]x[1,2] touches the first only at point 6 = (0,1,1).
  auto corner = block<Epick>(1, 1, 1);
  const std::uint32_t b = std::uint32_t(corner.points.size());
  for (auto [x, y, z] : {std::array<int, 3>{-1, 1, 1}, {0, 2, 1}, {-1, 2, 1}, {-1, 1, 2},
                         {0, 1, 2}, {0, 2, 2}, {-1, 2, 2}})
    corner.points.emplace_back(x, y, z);
  corner.hexes.push_back({b, 6, b + 1, b + 2, b + 3, b + 4, b + 5, b + 6});
  expect_invalid(corner, "around point 6 are not connected through faces");

  auto out_of_range = block<Epick>(1, 1, 1);
  out_of_range.hexes[0][5] = 8;
  expect_invalid(out_of_range, "hexahedron 0 has node index 8 but the mesh has 8 points");

  auto repeated = block<Epick>(1, 1, 1);
  repeated.hexes[0][6] = repeated.hexes[0][2];  // node 3
  expect_invalid(repeated, "hexahedron 0 repeats node 3");
}

} // namespace
