// SPDX-License-Identifier: GPL-3.0-or-later
// Caps given as triangle meshes, as a CGAL application holds them: a flat disk and a domed disk
// 40 mm above it, built here as CGAL::Surface_mesh (read_triangle_mesh reads OFF, STL, PLY and
// OBJ files alike). The volume between them has ruled sides; the source cap gets an
// unstructured quad mesh. Lengths in millimetres.
#include <Sweep_mesher_3/Cap_to_cap_volume_3.h>
#include <Sweep_mesher_3/IO/write_hex_mesh.h>
#include <Sweep_mesher_3/sweep.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <cmath>
#include <functional>
#include <iostream>
#include <vector>

namespace SM = Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle_mesh = CGAL::Surface_mesh<K::Point_3>;

// A disk of radius 10 in rings of triangles, lifted by `height` (mm).
Triangle_mesh disk(const std::function<double(double, double)>& height) {
  const double pi = std::acos(-1.0);
  const int rings = 6, per_ring = 36;
  Triangle_mesh mesh;
  std::vector<std::vector<Triangle_mesh::Vertex_index>> ring(rings + 1);
  ring[0].push_back(mesh.add_vertex(K::Point_3(0, 0, height(0, 0))));
  for (int r = 1; r <= rings; ++r)
    for (int i = 0; i < per_ring; ++i) {
      const double rho = 10.0 * r / rings, a = 2 * pi * i / per_ring;
      const double x = rho * std::cos(a), y = rho * std::sin(a);
      ring[r].push_back(mesh.add_vertex(K::Point_3(x, y, height(x, y))));
    }
  for (int i = 0; i < per_ring; ++i) mesh.add_face(ring[0][0], ring[1][i], ring[1][(i + 1) % per_ring]);
  for (int r = 1; r < rings; ++r)
    for (int i = 0; i < per_ring; ++i) {
      const int j = (i + 1) % per_ring;
      mesh.add_face(ring[r][i], ring[r + 1][i], ring[r + 1][j]);
      mesh.add_face(ring[r][i], ring[r + 1][j], ring[r][j]);
    }
  return mesh;
}

int main() {
  const SM::Triangle_mesh_surface_3<K> bottom(disk([](double, double) { return 0.0; }));
  const SM::Triangle_mesh_surface_3<K> top(disk([](double x, double y) { return 40 + 4 * std::exp(-(x * x + y * y) / 50); }));
  const auto v = SM::make_cap_to_cap_volume<K>(bottom, top, 16, SM::parameters::element_size(1.5));
  std::cout << v.note << "\n";
  const auto cap = SM::mesh_source_cap(v);
  const auto result = SM::sweep<K>(v.volume, cap);
  std::cout << SM::to_text(result.report);
  SM::write_hex_mesh("domed_cylinder.vtu", result.mesh);
  return result.report.inverted == 0 ? 0 : 1;
}
