// SPDX-License-Identifier: GPL-3.0-or-later
// A sweep volume with the meshing choices of its case (built in, from a case file, or between
// two triangle-mesh caps), and step 1 for it: the source cap's quad mesh, structured by
// transfinite interpolation when the cap has four logical sides, unstructured otherwise.
#ifndef SWEEP_MESH_SWEEP_CASE_H
#define SWEEP_MESH_SWEEP_CASE_H

#include <Sweep_mesher_3/Quad_mesh.h>
#include <Sweep_mesher_3/Sweep_options.h>
#include <Sweep_mesher_3/Sweep_volume_3.h>

#include <array>
#include <functional>
#include <limits>
#include <string>

namespace Sweep_mesher_3 {

template <class Kernel>
struct Sweep_case {
  std::string name, about;           // about: one line, from cases.md
  Sweep_volume_3<Kernel> volume;
  bool structured_cap = false;       // four-sided outer loop, no holes: mesh the cap by TFI
  std::array<std::size_t, 4> cap_corners{};  // loop-0 node indices of the 4 corners (counter-clockwise) when structured
  double element_size = 0;           // for the unstructured cap mesher otherwise
  Edge_nodes edge_nodes = Edge_nodes::follow;
  std::size_t paper_hexes = 0;       // the paper's element count (cases.md); 0: not a paper case
  // The volume the description encloses (profile_sweep_volume), NaN when not known.
  double exact_volume = std::numeric_limits<double>::quiet_NaN();
};

// A size guard: told the cap quads a cap mesher would make (estimated from the segment counts
// and the profile's area, before any node is placed) and the layers; it throws to refuse. Its
// Sweep_error reaches the caller as it is.
using Case_size_guard = std::function<void(double cap_quads, int layers)>;

// Defined for CGAL::Epick and CGAL::Epeck (Sweep_case.cpp).
template <class Kernel>
Quad_mesh<Kernel> mesh_source_cap(const Sweep_case<Kernel>& c);

} // namespace Sweep_mesher_3

#endif
