// SPDX-License-Identifier: GPL-3.0-or-later
// The input of a sweep (Fig. 1a): a source and a target cap (trimmed parametric surfaces with
// corresponding (u,v) loops) and the linking sides, each a four-sided surface on [0,1]^2 (s
// along a chain of loop edges, t along the sweep), with the levels along the sweep.
#ifndef SWEEP_MESHER_3_SWEEP_VOLUME_3_H
#define SWEEP_MESHER_3_SWEEP_VOLUME_3_H

#include <Sweep_mesher_3/Cap_3.h>
#include <Sweep_mesher_3/Level_distribution.h>
#include <Sweep_mesher_3/surfaces/Function_surface_3.h>
#include <functional>
#include <vector>

namespace Sweep_mesher_3 {

// One linking side: surface(s, 0) runs along the source chain, surface(s, 1) along the target
// chain, surface(0, t) and surface(1, t) are the side's two edges along the sweep.
template <class Kernel>
struct Linking_side_3 {
  using FT = typename Kernel::FT;
  Function_surface_3<Kernel> surface;
  // s of the chain's loop nodes at t = 0 and at t = 1, from 0 (the chain's first node) to 1
  // (the next chain's first node, which closes this chain), increasing.
  std::vector<FT> source_s, target_s;
};

template <class Kernel>
struct Sweep_volume_3 {
  using FT = typename Kernel::FT;
  using Point_3 = typename Kernel::Point_3;
  using Surface = Function_surface_3<Kernel>;

  Cap_3<Kernel, Surface> source, target;
  // Per loop: the index of the first loop node of each chain, increasing, the first 0. Chain c
  // covers nodes chain_starts[l][c] .. chain_starts[l][c+1] (cyclically); sides[l][c] is its side.
  std::vector<std::vector<std::size_t>> chain_starts;
  std::vector<std::vector<Linking_side_3<Kernel>>> sides;
  Level_distribution levels = Level_distribution::uniform(1);
  // Optional: a curve through the volume along the sweep, t in [0,1] (a profile sweep's path).
  // The edge mesher that follows the opposite edge takes it as the edge to follow.
  std::function<Point_3(double)> spine;
  // Optional names of the boundary groups the sweep makes (Hex_mesh::boundary_groups): the
  // caps ("source" and "target" when empty) and, per loop, its linking sides ("side_<l>_<c>"
  // for chain c of loop l when empty; the loop's name alone for a loop of one chain, else
  // "<name>_<c>").
  std::string source_name, target_name;
  std::vector<std::string> loop_names;
};

} // namespace Sweep_mesher_3

#endif
