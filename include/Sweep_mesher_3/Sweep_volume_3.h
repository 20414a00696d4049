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

/// \ingroup PkgSweepMesher3Volumes
/// One linking side of a sweep volume, a four-sided surface on [0,1]^2: surface(s, 0) runs
/// along the source chain of loop nodes, surface(s, 1) along the target chain, surface(0, t)
/// and surface(1, t) are the side's two edges along the sweep (Fig. 1a). Step 3 meshes it by
/// transfinite interpolation in (s,t).
/// \tparam Kernel a model of `SweepTraits_3`
template <class Kernel>
struct Linking_side_3 {
  using FT = typename Kernel::FT;  ///< the number type
  /// The side's surface on [0,1]^2, (s,t) as above.
  Function_surface_3<Kernel> surface;
  /** @{ */
  /// s of the chain's loop nodes at t = 0 and at t = 1, from 0 (the chain's first node) to 1
  /// (the next chain's first node, which closes this chain), increasing: one value per node of
  /// the chain, its closing node included.
  std::vector<FT> source_s, target_s;
  /** @} */
};

/// \ingroup PkgSweepMesher3Volumes
/// The input of a sweep (Fig. 1a): a source and a target cap, trimmed parametric surfaces
/// with corresponding (u,v) loops (check_loop_correspondence()), and, per loop, the linking
/// sides between the caps, one per chain of loop nodes, with the levels along the sweep. Built
/// by hand, by make_sweep_volume() from a Profile_sweep_3, or by make_cap_to_cap_volume().
/// Co-ordinates are in the user's units. sweep() checks what it relies on and throws Sweep_error
/// naming what does not fit.
/// \tparam Kernel a model of `SweepTraits_3`
template <class Kernel>
struct Sweep_volume_3 {
  using FT = typename Kernel::FT;  ///< the number type
  using Point_3 = typename Kernel::Point_3;  ///< a point in space
  using Surface = Function_surface_3<Kernel>;  ///< every surface of the volume, any model wrapped by make_any_surface()

  /** @{ */
  /// The caps: node i of source loop l corresponds to node i of target loop l.
  Cap_3<Kernel, Surface> source, target;
  /** @} */
  /// Per loop: the index of the first loop node of each chain, increasing, the first 0. Chain c
  /// covers nodes chain_starts[l][c] .. chain_starts[l][c+1] (cyclically); sides[l][c] is its side.
  std::vector<std::vector<std::size_t>> chain_starts;
  /// Per loop, per chain: the linking side over that chain.
  std::vector<std::vector<Linking_side_3<Kernel>>> sides;
  /// Where the r + 1 levels sit along the sweep (r layers of hexes).
  Level_distribution levels = Level_distribution::uniform(1);
  /// Optional: a curve through the volume along the sweep, t in [0,1] (a profile sweep's path).
  /// The edge mesher that follows the opposite edge (Edge_nodes::follow) takes it as the edge
  /// to follow; without it, the first edge along the sweep.
  std::function<Point_3(double)> spine;
  /** @{ */
  /// Optional names of the boundary groups the sweep makes (Hex_mesh::boundary_groups) for the
  /// caps: "source" and "target" when empty.
  std::string source_name, target_name;
  /** @} */
  /// Optional names of the loops, for the groups of their linking sides: per loop, "side_<l>_<c>"
  /// for chain c of loop l when empty; the loop's name alone for a loop of one chain, else
  /// "<name>_<c>". Names pass through solver_name().
  std::vector<std::string> loop_names;
};

} // namespace Sweep_mesher_3

#endif
