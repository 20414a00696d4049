// SPDX-License-Identifier: GPL-3.0-or-later
// With an exact kernel the pipeline is exact: a sweep between a plane and a Bezier patch
// whose (u,v) loops are affine images of each other puts every target node exactly on the
// Bezier patch at the affine image of its source (u,v), eq. (14)-(15).
#include <Sweep_mesher_3/mesh_cap_structured.h>
#include <Sweep_mesher_3/project_cap_mesh.h>
#include <Sweep_mesher_3/surfaces/Bezier_patch_3.h>
#include <Sweep_mesher_3/surfaces/Plane_patch_3.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <iostream>

namespace SM = Sweep_mesher_3;
using K = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = K::FT;

int main() {
  const SM::Plane_patch_3<K> source_surface(K::Point_3(0, 0, 0), K::Vector_3(1, 0, 0), K::Vector_3(0, 1, 0));
  std::vector<std::vector<K::Point_3>> net(3, std::vector<K::Point_3>(3));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) net[i][j] = K::Point_3(FT(i) / 2, FT(j) / 2, FT(i == 1 && j == 1 ? 2 : 1));
  const SM::Bezier_patch_3<K> target_surface(net);

  // The unit square's boundary, 4 x 5 nodes, and its image under u -> (u/2 + 1/4, v/2 + 1/4).
  std::vector<K::Point_2> loop;
  for (int i = 0; i < 5; ++i) loop.emplace_back(FT(i) / 5, 0);
  for (int i = 0; i < 5; ++i) loop.emplace_back(1, FT(i) / 5);
  for (int i = 0; i < 5; ++i) loop.emplace_back(1 - FT(i) / 5, 1);
  for (int i = 0; i < 5; ++i) loop.emplace_back(0, 1 - FT(i) / 5);
  std::vector<K::Point_2> target_loop;
  const auto image = [](const K::Point_2& p) { return K::Point_2(p.x() / 2 + FT(1) / 4, p.y() / 2 + FT(1) / 4); };
  for (const auto& p : loop) target_loop.push_back(image(p));

  const auto source = SM::mesh_cap_structured<K>(source_surface, loop, {0, 5, 10, 15});
  const auto target = SM::project_cap_mesh<K>(source, {loop}, {target_loop}, target_surface);
  const auto suv = SM::uv_map<K>(source);
  const auto tuv = SM::uv_map<K>(target);
  std::size_t exact = 0;
  for (auto v : target.vertices())
    exact += (tuv[v] == image(suv[v]) && target.point(v) == target_surface(tuv[v].x(), tuv[v].y())) ? 1 : 0;
  std::cout << exact << " of " << target.number_of_vertices() << " target nodes exactly where eq. (15) puts them\n";
  return exact == target.number_of_vertices() ? 0 : 1;
}
