// SPDX-License-Identifier: GPL-3.0-or-later
// The choices a caller has at each step of the sweep, passed as named parameters.
#ifndef SWEEP_MESHER_3_SWEEP_OPTIONS_H
#define SWEEP_MESHER_3_SWEEP_OPTIONS_H

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Sweep
/// Step 4: how a level's least-squares affine map is fitted (`parameters::layer_fit()`). `knupp` and `centred` fall back
/// to `normal_constrained` where their system is singular or nearly so (planar loops).
enum class Layer_fit {
  /// The paper's fit in Knupp's co-ordinates, eq. (18)-(24): a linear map between shifted
  /// points; exact for translations, not for rotations about an axis away from the loops.
  knupp,
  /// The least-squares affine map between the centred loops: exact for every affine image of
  /// loops that do not lie in one plane (a revolve's, for one).
  centred,
  /// `centred`, with the loops' area vectors mapped onto each other as an extra condition,
  /// which fixes the direction planar loops leave free: exact for rigid images.
  normal_constrained
};

/// \ingroup PkgSweepMesher3Sweep
/// Step 2: how the target cap's interior nodes are placed (`parameters::cap_projection()`).
enum class Cap_projection {
  /// The paper's least-squares affine map in (u,v), eq. (14), lifted by the target's
  /// parameterization, eq. (15): no root finding.
  least_squares_uv,
  /// The classic procedure the paper argues against: a 3D least-squares map of the loops, then
  /// the closest point on the target surface by Gauss-Newton steps.
  closest_point
};

/// \ingroup PkgSweepMesher3Sweep
/// Step 3: how the nodes of the linking sides' edges along the sweep are placed
/// (`parameters::edge_nodes()`). The edges along the sweep are side(0, t) of each linking side.
enum class Edge_nodes {
  /// The edge mesher of Section 3: node k of an edge is where it crosses the plane through
  /// node k of the followed edge (the volume's spine, or its first edge), normal to that edge,
  /// found by bisection between samples; the followed edge's own nodes lie by the level
  /// distribution over its arc length. An edge that crosses no such plane ahead takes
  /// equidistant nodes.
  follow,
  /// The level distribution over each edge's own arc length.
  equidistant,
  /// At the linking sides' own parameter t = t_k (exact for exact kernels).
  parameter
};

/// \ingroup PkgSweepMesher3Sweep
/// Step 4: the weight w_k of the map from the target in eq. (26) (`parameters::blend_weight()`):
/// level k is (1 - w_k) phi_k^0(p) + w_k phi_k^r(psi~0(p)).
enum class Blend_weight {
  /// The paper's k / r.
  level_ratio,
  /// The mean arc length from level 0 to level k along the edges along the sweep, over their
  /// whole length.
  arc_length
};

/// \ingroup PkgSweepMesher3Sweep
/// What runs around the paper's steps (`parameters::method()`; the tool's `--method`).
enum class Sweep_method {
  /// Exactly as published: eq. (14)-(15) for the target cap, eq. (24)-(26) for the levels,
  /// Knupp's fit, nothing else.
  paper,
  /// The default: the misfit of those affine maps at the loop nodes carried into the interior
  /// (a harmonic extension, exact for affine data, so affine volumes are untouched), the
  /// target cap smoothed and untangled in (u,v) where it is folded or poor, the hexes
  /// untangled and smoothed, boundary fixed, where any is inverted or poor; the centred fit.
  corrected
};

} // namespace Sweep_mesher_3

#endif
