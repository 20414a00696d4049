// SPDX-License-Identifier: GPL-3.0-or-later
// A sweep volume built by hand: a plane source cap, a target cap given by the user's own model
// of ParametricSurface_3 (a saddle), and four ruled linking sides. Lengths are in millimetres
// (the package has no unit of its own: the output is in the input's units).
#include <Sweep_mesher_3/IO/write_hex_mesh.h>
#include <Sweep_mesher_3/mesh_cap_structured.h>
#include <Sweep_mesher_3/sweep.h>
#include <Sweep_mesher_3/surfaces/Function_surface_3.h>
#include <Sweep_mesher_3/surfaces/Plane_patch_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <array>
#include <iostream>
#include <vector>

namespace SM = Sweep_mesher_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using FT = K::FT;

// A model of ParametricSurface_3: z = h + c (u^2 - v^2) over [-10, 10]^2 (mm).
struct Saddle_3 {
  double h = 30, c = 0.02;
  K::Point_3 operator()(const FT& u, const FT& v) const { return K::Point_3(u, v, h + c * (u * u - v * v)); }
  K::Vector_3 du(const FT& u, const FT&) const { return K::Vector_3(1, 0, 2 * c * u); }
  K::Vector_3 dv(const FT&, const FT& v) const { return K::Vector_3(0, 1, -2 * c * v); }
  SM::Parameter_domain<FT> domain() const { return {-10, 10, -10, 10}; }
};

int main() {
  const int n = 8;       // segments per side of the square
  const int layers = 12;
  const SM::Plane_patch_3<K> plane(K::Point_3(0, 0, 0), K::Vector_3(1, 0, 0), K::Vector_3(0, 1, 0));
  const Saddle_3 saddle;

  // The square [-10, 10]^2, counter-clockwise, n nodes a side: the same (u,v) loop on both caps.
  const std::array<K::Point_2, 4> corner{{{-10, -10}, {10, -10}, {10, 10}, {-10, 10}}};
  std::vector<K::Point_2> loop;
  for (int c = 0; c < 4; ++c)
    for (int i = 0; i < n; ++i) loop.push_back(corner[c] + (corner[(c + 1) % 4] - corner[c]) * (FT(i) / n));

  SM::Sweep_volume_3<K> volume;
  volume.source.surface = SM::make_any_surface<K>(plane);
  volume.target.surface = SM::make_any_surface<K>(saddle);
  volume.source.loops = volume.target.loops = {loop};
  // One linking side per side of the square: s along it, t from the plane to the saddle.
  volume.chain_starts = {{0, std::size_t(n), std::size_t(2 * n), std::size_t(3 * n)}};
  volume.sides.resize(1);
  std::vector<FT> s_values;
  for (int i = 0; i <= n; ++i) s_values.push_back(FT(i) / n);
  for (int c = 0; c < 4; ++c) {
    const K::Point_2 a = corner[c], b = corner[(c + 1) % 4];
    const auto side = [=](const FT& s, const FT& t) {
      const K::Point_2 uv = a + (b - a) * s;
      return CGAL::barycenter(plane(uv.x(), uv.y()), 1 - t, saddle(uv.x(), uv.y()), t);
    };
    volume.sides[0].push_back({SM::Function_surface_3<K>(side, {0, 1, 0, 1}), s_values, s_values});
  }
  volume.levels = SM::Level_distribution::uniform(layers);
  volume.source_name = "floor";
  volume.target_name = "roof";
  volume.loop_names = {"wall"};

  const auto cap = SM::mesh_cap_structured<K>(plane, loop, {0, std::size_t(n), std::size_t(2 * n), std::size_t(3 * n)});
  const auto result = SM::sweep<K>(volume, cap);
  std::cout << SM::to_text(result.report) << SM::to_text(result.boundary);
  for (const auto& group : result.mesh.boundary_groups)
    std::cout << "boundary group " << group.name << ": " << group.faces.size() << " faces\n";
  SM::write_hex_mesh("saddle_block.vtu", result.mesh);
  return result.report.inverted == 0 && result.report.hexes == std::size_t(n * n * layers) ? 0 : 1;
}
