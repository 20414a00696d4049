// SPDX-License-Identifier: GPL-3.0-or-later
// Where the r+1 levels of a sweep sit along the sweep, as fractions 0 = t_0 < ... < t_r = 1:
// uniform (exactly k/r in FT), geometric (each layer `ratio` times the one before), or given.
#ifndef SWEEP_MESHER_3_LEVEL_DISTRIBUTION_H
#define SWEEP_MESHER_3_LEVEL_DISTRIBUTION_H

#include <Sweep_mesher_3/Sweep_error.h>
#include <cmath>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Volumes
/// Where the r + 1 levels of a sweep sit along the sweep, as fractions
/// 0 = t_0 < ... < t_r = 1 (the level k of eq. (16)-(26)); r is the number of layers of hexes.
/// Step 3 places the nodes of the edges along the sweep at these fractions of their length
/// (or of the followed edge's, or of t: see Edge_nodes).
class Level_distribution {
public:
  /// How the levels were given: uniform(), geometric() or given().
  enum class Kind { uniform, geometric, given };

  /// `layers` equal layers: t_k = k / r, exactly in FT.
  /// \throws Sweep_error (`Error_code::invalid_argument`) when `layers` < 1.
  static Level_distribution uniform(int layers) { return Level_distribution(Kind::uniform, layers, 1.0, {}); }
  /// `layers` layers, each `ratio` times as thick as the one before (ratio > 1 refines towards
  /// the source): t_k = (ratio^k - 1) / (ratio^r - 1).
  /// \throws Sweep_error (`Error_code::invalid_argument`) when `layers` < 1 or `ratio` is not
  /// a positive finite number.
  static Level_distribution geometric(int layers, double ratio) {
    if (!(ratio > 0) || !std::isfinite(ratio))
      throw Sweep_error(Error_code::invalid_argument,
                        "geometric level distribution: the ratio must be a positive number");
    return Level_distribution(Kind::geometric, layers, ratio, {});
  }
  /// The levels `levels`: r + 1 increasing values, the first 0 and the last 1.
  /// \throws Sweep_error (`Error_code::invalid_argument`) naming the level that does not fit.
  static Level_distribution given(std::vector<double> levels) {
    if (levels.size() < 2)
      throw Sweep_error(Error_code::invalid_argument, "given level distribution: at least 2 levels (0 and 1) are needed");
    if (levels.front() != 0.0 || levels.back() != 1.0)
      throw Sweep_error(Error_code::invalid_argument, "given level distribution: the first level must be 0 and the last 1");
    for (std::size_t k = 1; k < levels.size(); ++k)
      if (!(levels[k - 1] < levels[k]))
        throw Sweep_error(Error_code::invalid_argument,
                          "given level distribution: level " + std::to_string(k) + " does not increase");
    const int layers = int(levels.size()) - 1;
    return Level_distribution(Kind::given, layers, 1.0, std::move(levels));
  }

  int layers() const { return layers_; }  ///< r, the number of layers
  Kind kind() const { return kind_; }  ///< how the levels were given
  double ratio() const { return ratio_; }  ///< the geometric ratio (1 for the other kinds)

  /// t_0..t_r in FT; exactly k/r for the uniform kind (and a geometric ratio of 1), exactly 0
  /// and 1 at the ends.
  template <class FT>
  std::vector<FT> levels() const {
    std::vector<FT> t(layers_ + 1);
    for (int k = 0; k <= layers_; ++k) {
      if (kind_ == Kind::uniform) t[k] = FT(k) / FT(layers_);
      else if (kind_ == Kind::given) t[k] = FT(given_[k]);
      else if (ratio_ == 1.0) t[k] = FT(k) / FT(layers_);
      else t[k] = FT((std::pow(ratio_, k) - 1.0) / (std::pow(ratio_, layers_) - 1.0));
    }
    t.front() = FT(0);
    t.back() = FT(1);
    return t;
  }

private:
  Level_distribution(Kind kind, int layers, double ratio, std::vector<double> given)
    : kind_(kind), layers_(layers), ratio_(ratio), given_(std::move(given))
  {
    if (layers < 1)
      throw Sweep_error(Error_code::invalid_argument,
                        "the number of layers must be at least 1, got " + std::to_string(layers));
  }
  Kind kind_;
  int layers_;
  double ratio_;
  std::vector<double> given_;
};

} // namespace Sweep_mesher_3

#endif
