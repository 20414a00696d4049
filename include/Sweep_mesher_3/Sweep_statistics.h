// SPDX-License-Identifier: GPL-3.0-or-later
// What the pipeline did to one sweep volume, step by step: counts the quality report does not
// give (folds in the parameter planes, fallbacks of the fits, the corrections' residuals and
// smoothing) and the time of each step.
#ifndef SWEEP_MESHER_3_SWEEP_STATISTICS_H
#define SWEEP_MESHER_3_SWEEP_STATISTICS_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Sweep
/// What the pipeline did to one sweep volume, step by step, and the time of each step: the
/// counts the quality report does not give. `Sweep_result::statistics`, and per volume of an
/// assembly `Assembly_volume_statistics::statistics`.
struct Sweep_statistics {
  /// Linking-side quads folded in (s,t) (the one fold rule of the package: a corner that does
  /// not turn the way the grid does).
  std::size_t folded_side_quads = 0;
  /// The worst linking-side quad's scaled Jacobian in 3D (NaN when not computed, as with
  /// `compute_quality(false)`).
  double min_side_quad_scaled_jacobian = std::numeric_limits<double>::quiet_NaN();
  /// Per layer: the turn of the cross-section about the sweep from level k to level k + 1, in
  /// degrees, followed along the true linking sides; sweep() refuses a layer of 180 or more.
  std::vector<double> layer_turn_degrees;
  /// The largest turn of a layer, in degrees (0 when not known).
  double max_layer_turn_degrees() const {
    double largest = 0;
    for (double turn : layer_turn_degrees) largest = std::max(largest, std::abs(turn));
    return largest;
  }
  /// Per layer: the largest distance from a linking-side face's centre to the true side
  /// surface, relative to the mean length of the face's two edges along the loops (the element
  /// size across the side; empty with `compute_quality(false)`).
  std::vector<double> side_deviation;
  /// The largest of `side_deviation` (NaN when not computed).
  double max_side_deviation = std::numeric_limits<double>::quiet_NaN();
  /// The caps' faces against the true cap surfaces: the largest distance from a face's centre
  /// (the mean of its corners) to the surface at the mean of its corners' (u,v), an upper bound
  /// of its distance to the surface, relative to the mean length of the face's edges, over both
  /// caps (NaN when not computed).
  double max_cap_deviation = std::numeric_limits<double>::quiet_NaN();
  /// Level maps that fell back from the chosen fit to the normal-constrained one (planar loops).
  std::size_t normal_constrained_fits = 0;
  /// The source faces ran against the sweep and were reversed for positive hexes.
  bool reversed_source_faces = false;
  /// A closed sweep (a revolve by 360 degrees, a closed path): the target cap lies on the source
  /// cap, so the mesh is one ring whose last layer ends on level 0; it has r levels, no caps.
  bool closed = false;
  /** @{ */
  /// Sweep_method::corrected: the largest misfit of the affine maps at the loop nodes, in (u,v)
  /// for the target cap (eq. (14)) and in space for the levels (eq. (26)), in the user's units.
  double cap_residual = 0, level_residual = 0;
  /** @} */
  /** @{ */
  /// Target cap quads folded in (u,v) before and after the cap smoothing (equal when the cap
  /// was not smoothed), with the orientation of the source cap as the reference.
  std::size_t folded_target_quads_before = 0, folded_target_quads = 0;
  /** @} */
  /** @{ */
  /// Sweep_method::corrected: whether the target cap was smoothed in (u,v), and whether the
  /// hexes were smoothed in 3D.
  bool smoothed_target_cap = false, smoothed_hexes = false;
  /** @} */
  /// When the hexes were smoothed: the inverted hexes before.
  std::size_t inverted_before_smoothing = 0;
  /// When the hexes were smoothed: the smoother's iterate kept, the best by the gate's measure
  /// (Hex_smoothing_result::kept_iterate; 0: smoothing would have made the mesh worse).
  int smoothing_kept_iterate = -1;
  /// When the hexes were smoothed: the minimum scaled Jacobian before.
  double min_scaled_jacobian_before_smoothing = std::numeric_limits<double>::quiet_NaN();
  /** @{ */
  /// Seconds per step (wall-clock): the target cap (with its corrections and smoothing), the
  /// linking sides, the inner levels (with their corrections), the hexes and the quality report
  /// with the boundary test.
  double seconds_target = 0, seconds_sides = 0, seconds_layers = 0, seconds_hexes = 0, seconds_quality = 0;
  /** @} */
  /// Seconds of the hex smoothing and of the test whether it is needed (corrected method).
  double seconds_hex_smoothing = 0;
  /// Seconds of meshing: every step but the quality report.
  double seconds_meshing() const {
    return seconds_target + seconds_sides + seconds_layers + seconds_hexes + seconds_hex_smoothing;
  }
};

} // namespace Sweep_mesher_3

#endif
