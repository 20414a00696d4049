// SPDX-License-Identifier: GPL-3.0-or-later
// What the pipeline did to one sweep volume, step by step: counts the quality report does not
// give (folds in the parameter planes, fallbacks of the fits, the corrections' residuals and
// smoothing) and the time of each step.
#ifndef SWEEP_MESHER_3_SWEEP_STATISTICS_H
#define SWEEP_MESHER_3_SWEEP_STATISTICS_H

#include <cstddef>
#include <limits>

namespace Sweep_mesher_3 {

/// What the pipeline did to one sweep volume.
struct Sweep_statistics {
  /// Linking-side quads folded in (s,t) (the one fold rule, internal/folded_quads.h).
  std::size_t folded_side_quads = 0;
  /// The worst linking-side quad's scaled Jacobian (NaN when not computed).
  double min_side_quad_scaled_jacobian = std::numeric_limits<double>::quiet_NaN();
  /// Level maps that fell back from the chosen fit to the normal-constrained one (planar loops).
  std::size_t normal_constrained_fits = 0;
  /// The source faces ran against the sweep and were reversed for positive hexes.
  bool reversed_source_faces = false;
  /// Sweep_method::corrected: the largest misfit of the affine maps at the loops, in (u,v) for
  /// the target cap and in space for the levels.
  double cap_residual = 0, level_residual = 0;
  /// Target cap quads folded in (u,v) before and after the cap smoothing (equal when the cap
  /// was not smoothed), with the orientation of the source cap as the reference.
  std::size_t folded_target_quads_before = 0, folded_target_quads = 0;
  bool smoothed_target_cap = false, smoothed_hexes = false;
  /// When the hexes were smoothed: the inverted hexes and the minimum scaled Jacobian before.
  std::size_t inverted_before_smoothing = 0;
  double min_scaled_jacobian_before_smoothing = std::numeric_limits<double>::quiet_NaN();
  /// Seconds per step; the cap's corrections count in seconds_target, the levels' in
  /// seconds_layers.
  double seconds_target = 0, seconds_sides = 0, seconds_layers = 0, seconds_hexes = 0, seconds_quality = 0;
  double seconds_hex_smoothing = 0;
  double seconds_meshing() const {
    return seconds_target + seconds_sides + seconds_layers + seconds_hexes + seconds_hex_smoothing;
  }
};

} // namespace Sweep_mesher_3

#endif
