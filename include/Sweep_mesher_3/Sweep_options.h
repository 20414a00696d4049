// SPDX-License-Identifier: GPL-3.0-or-later
// The choices a caller has at each step of the sweep, passed as named parameters.
#ifndef SWEEP_MESHER_3_SWEEP_OPTIONS_H
#define SWEEP_MESHER_3_SWEEP_OPTIONS_H

#include <Sweep_mesher_3/Least_squares_affine_map.h>

namespace Sweep_mesher_3 {

// Step 2: the paper's least-squares map in (u,v) lifted by phi_T, eq. (15), or the classic
// procedure it argues against: a 3D least-squares map, then closest-point projection (Newton).
enum class Cap_projection { least_squares_uv, closest_point };

// Step 3: how the nodes of the linking sides' edges along the sweep are placed. `follow`: the
// edge mesher of Section 3, each node the point nearest to its partner on the edge it follows;
// `equidistant`: the level distribution over each edge's own arc length; `parameter`: at the
// linking sides' own parameter t = t_k (exact for exact kernels).
enum class Edge_nodes { follow, equidistant, parameter };

// Step 4: the weight of the map from the target in eq. (26): the paper's k/r, or the mean
// arc length from level 0 to level k along the linking sides' edges over their whole length.
enum class Blend_weight { level_ratio, arc_length };

// What runs around the paper's steps. `paper`: exactly as published, eq. (14)-(15) for the
// target cap, eq. (24)-(26) for the levels, nothing else. `corrected` (the default): the misfit
// of those affine maps at the loop nodes carried into the interior (a harmonic extension,
// exact for affine data, so affine volumes are untouched), the target cap smoothed and
// untangled in (u,v) where it is folded or poor, the hexes untangled and smoothed, boundary
// fixed, where any is inverted or poor.
enum class Sweep_method { paper, corrected };

} // namespace Sweep_mesher_3

#endif
