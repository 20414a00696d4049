// SPDX-License-Identifier: GPL-3.0-or-later
// The CAD "sweep" feature as a Sweep_volume_3: a planar profile (p, q) carried along a path by
// its rotation-minimising frame turned by a twist law, X(t,p,q) = c(t) + p N'(t) + q B'(t),
// the profile scaled and blended towards a target profile along t, caps planar or lifted.
#ifndef SWEEP_MESHER_3_PROFILE_SWEEP_3_H
#define SWEEP_MESHER_3_PROFILE_SWEEP_3_H

#include <Sweep_mesher_3/Sweep_volume_3.h>
#include <Sweep_mesher_3/paths/Rotation_minimizing_frame.h>
#include <Sweep_mesher_3/paths/Sweep_path.h>
#include <Sweep_mesher_3/paths/Sweep_profile.h>
#include <algorithm>
#include <array>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Volumes
/// How a loop of a profile sweep's source corresponds to the same loop of its blend target.
enum class Blend_by {
  /// Piece by piece where the loop has as many pieces at both ends, else by arc length.
  automatic,
  /// Piece c into piece c at equal piece parameter s: each piece a linking side. The loops
  /// need as many pieces at both ends.
  piece,
  /// The whole loop at equal arc length from its first point, s in [0,1] the fraction of the
  /// loop's length at each end: the loop is one linking side. Any numbers of pieces.
  arc_length
};

/// \ingroup PkgSweepMesher3Volumes
/// What a profile sweep is made of, the CAD "sweep" feature: a planar profile (p, q) carried
/// along a path by its rotation-minimising frame turned by a twist law,
/// X(t,p,q) = c(t) + p N'(t) + q B'(t), scaled and blended towards a target profile along t.
/// make_sweep_volume() turns it into a Sweep_volume_3. Laws are functions of t in [0,1]; empty
/// ones are neutral. Lengths are the user's; angles are radians (the case files take degrees).
struct Profile_sweep_3 {
  using Vector_3 = Path_kernel::Vector_3;  ///< a vector of the path's space
  using Law = std::function<double(double)>;  ///< a function of t in [0,1]
  using Height = std::function<double(double, double)>;  ///< a function of (p, q)
  using Extent = std::function<bool(double, double)>;  ///< whether (p, q) is in a region

  Sweep_path path;  ///< the path c(t), t in [0,1] proportional to arc length
  Profile source;  ///< the profile at t = 0, in (p, q): outer loop then holes, in either direction
  /// A target with as many loops, each in the same direction:
  /// P_t(s) = (1 - w(t)) P_source(s) + w(t) P_target(s), s as `blend_by` says. By arc length,
  /// s runs from each loop's first point (the first vertex of a polygon) at both ends: the user
  /// aligns the two first points.
  std::optional<Profile> target;
  /// How the loops correspond to the target's: piece by piece or by arc length (Blend_by).
  /// By arc length, a loop's segment count is one end's given total, the sum of its pieces'
  /// counts (an end whose pieces all lack counts gives none; pieces lacking one at an end that
  /// gives counts take theirs from the element size); when both ends give totals they must be
  /// equal. Without any, the loop's mean length over the element size. Each end puts its nodes
  /// on its own pieces: its given counts, or the total split in proportion to the pieces'
  /// lengths by largest remainder, at least one segment each; so every piece start of either
  /// end is a node. Each piece spreads its nodes as its Node_distribution says; `as_source` on
  /// every target piece of a loop puts the target's nodes at the source's s.
  Blend_by blend_by = Blend_by::automatic;
  Law blend;  ///< w(t); empty: w = t
  Law scale;  ///< the profile scaled about (p,q) = (0,0), a positive factor; empty: 1
  Law twist;  ///< theta(t), radians, turning (N, B) about T; empty: 0
  /// N at t = 0 (projected orthogonal to the tangent); empty: the co-ordinate axis least aligned
  /// with the tangent, projected.
  std::optional<Vector_3> initial_normal;
  /** @{ */
  /// Caps lifted along T off their planes: h(p, q), with (p, q) the profile co-ordinates at
  /// t = 0 and at t = 1; empty: planar. The linking sides carry (1 - t) h_S + t h_T.
  Height source_height, target_height;
  /** @} */
  /** @{ */
  /// Where the heights are given (a control net's or a triangulated cap's extent,
  /// paths/Profile_cap.h): the profile at that end must lie inside; empty: everywhere.
  Extent source_extent, target_extent;
  /** @} */
  double element_size = 0;  ///< for pieces whose node count is 0, by arc length (the user's units)
  bool even_loops = false;  ///< make every loop's segment count even (unstructured cap meshing)
  Level_distribution levels = Level_distribution::uniform(1);  ///< the levels along the path
  std::size_t frame_samples = 2048;  ///< the samples of the rotation-minimising frame
};

/// \ingroup PkgSweepMesher3Volumes
/// The law t -> (1 - t) at_0 + t at_1, e.g. a twist from 0 to pi/2 radians.
inline Profile_sweep_3::Law linear_law(double at_0, double at_1) {
  return [at_0, at_1](double t) { return (1 - t) * at_0 + t * at_1; };
}

/// \ingroup PkgSweepMesher3Volumes
/// An end of a profile sweep: the source cap at t = 0 or the target cap at t = 1.
enum class Sweep_end { source, target };

/// \ingroup PkgSweepMesher3Volumes
/// The part of a Profile_sweep_3 that a Profile_sweep_error is about, for a reader to point at
/// the field the user wrote.
enum class Profile_sweep_part { path, twist, scale, blend, element_size, source_profile, target_profile, source_cap, target_cap };

/// \ingroup PkgSweepMesher3Volumes
/// The Sweep_error of a Profile_sweep_map: its message, and the part of the description at
/// fault with, for a profile, the loop (0 the outer loop, k hole k, as given; `whole_profile`:
/// the profile as a whole). Messages name pieces in the order the user gave them.
class Profile_sweep_error : public Sweep_error {
public:
  static constexpr std::size_t whole_profile = std::size_t(-1);  ///< loop(): no one loop
  /// An error of category `code` about loop `loop` of `part`.
  Profile_sweep_error(Error_code code, const std::string& message, Profile_sweep_part part, std::size_t loop)
    : Sweep_error(code, message), part_(part), loop_(loop) {}
  Profile_sweep_part part() const { return part_; }  ///< the part at fault
  std::size_t loop() const { return loop_; }  ///< the loop of a profile part, or whole_profile

private:
  Profile_sweep_part part_;
  std::size_t loop_;
};

/// \ingroup PkgSweepMesher3Volumes
/// The geometry of a Profile_sweep_3 in double precision, validated, loops oriented (outer
/// counter-clockwise, holes clockwise in (p,q)) and discretized. The surfaces of the
/// Sweep_volume_3 that make_sweep_volume() builds share one and evaluate it.
class Profile_sweep_map {
public:
  using Point_2 = Path_kernel::Point_2;  ///< a point in (p, q)
  using Point_3 = Path_kernel::Point_3;  ///< a point in space
  using Vector_3 = Path_kernel::Vector_3;  ///< a vector in space
  using Frame = Rotation_minimizing_frame::Frame;  ///< (T, N, B)

  /// Checks and discretizes `sweep`.
  /// \throws Sweep_error naming the problem: an empty or zero-length path, an initial normal
  /// that is not finite or is parallel to the path's tangent, a law that is not
  /// finite (or a scale that is not positive) at some t, a negative element size, a profile
  /// loop that encloses no area, a blend target with other loops or another direction, a piece
  /// without a node count when the sweep has no element size, node counts that differ between
  /// the ends (by arc length: totals that differ, fewer segments than an end has pieces,
  /// `as_source` on some target pieces of a loop only; by piece: loops of other pieces), more
  /// than 10^7 segments, a loop of fewer than 3 segments, a NaN node or cap height, a profile
  /// that leaves a cap's extent (`Error_code::invalid_surface`), or a profile that reaches the
  /// path's centre of curvature (the sweep would fold, `Error_code::invalid_surface`).
  /// `before_nodes`, when given, is called once the segment counts are known (segments()) and
  /// before any node is placed: a size guard that throws refuses a huge request at no cost.
  explicit Profile_sweep_map(const Profile_sweep_3& sweep,
                             const std::function<void(const Profile_sweep_map&)>& before_nodes = {})
    : d_(sweep), rmf_(checked_path(sweep.path), sweep.initial_normal, sweep.frame_samples)
  {
    check_laws();
    orient_and_check_profiles();
    close_frame();
    count_segments();
    if (before_nodes) before_nodes(*this);
    place_nodes();
    check_cap_extents();
    check_closure();
    check_curvature();
  }

  const Profile_sweep_3& description() const { return d_; }  ///< the sweep, as given
  const Sweep_path& path() const { return d_.path; }  ///< the path c(t)
  const Rotation_minimizing_frame& rotation_minimizing_frame() const { return rmf_; }  ///< the frame before the twist

  double twist(double t) const { return d_.twist ? d_.twist(t) : 0.0; }  ///< theta(t), radians
  /// Whether the path is closed (Sweep_path::closed()): the sweep is then a ring.
  bool closed() const { return closed_; }
  /// On a closed path, the angle (radians) by which the rotation-minimising frame comes back
  /// turned about T (its holonomy, 0 for a planar path); frame() turns back by t times it, so
  /// that the frame closes. 0 on an open path.
  double frame_holonomy() const { return holonomy_; }
  double scale(double t) const { return d_.scale ? d_.scale(t) : 1.0; }  ///< the scale factor at t
  double blend(double t) const { return d_.blend ? d_.blend(t) : t; }  ///< w(t)

  /// The rotation-minimising frame turned by the twist (and, on a closed path, back by its
  /// holonomy): (T, N', B').
  Frame frame(double t) const {
    const Frame f = rmf_(t);
    if (!d_.twist && holonomy_ == 0) return f;
    const double angle = twist(t) - holonomy_ * t;
    const double c = std::cos(angle), s = std::sin(angle);
    return Frame{f.T, c * f.N + s * f.B, c * f.B - s * f.N};
  }

  /// c(t) + p N' + q B' + height T.
  Point_3 point(double t, double p, double q, double height = 0) const {
    const Frame f = frame(t);
    const Point_3 c = d_.path.point(t);
    return Point_3(c.x() + p * f.N.x() + q * f.B.x() + height * f.T.x(),
                   c.y() + p * f.N.y() + q * f.B.y() + height * f.T.y(),
                   c.z() + p * f.N.z() + q * f.B.z() + height * f.T.z());
  }

  std::size_t number_of_loops() const { return source_.size(); }  ///< outer loop and holes
  /// The pieces of `loop`, each a linking side: 1 for a loop blended by arc length.
  std::size_t number_of_pieces(std::size_t loop) const { return source_.at(loop).size(); }
  /// Whether loop `loop` was reversed to orient it: its pieces are then the user's in reverse
  /// order, each run backwards.
  bool reversed(std::size_t loop) const { return reversed_.at(loop); }
  /// Whether loop `l` is blended by arc length (Blend_by): one piece through the whole loop.
  bool blended_by_arc_length(std::size_t l) const { return by_arc_length_.at(l); }
  /// Loop `l` of the profile at `end`, oriented (the source's without a blend target); for a
  /// loop blended by arc length, its one piece with s the fraction of the loop's length.
  const Profile_loop& loop(std::size_t l, Sweep_end end) const {
    return end == Sweep_end::target && target_.size() ? target_.at(l) : source_.at(l);
  }
  /// Loop `l` of the profile at `end`, oriented, in the user's pieces.
  const Profile_loop& user_loop(std::size_t l, Sweep_end end) const {
    return end == Sweep_end::target && target_.size() ? user_[1].at(l) : user_[0].at(l);
  }
  /// The index in loop_nodes(l, end) of the node at the start of each of the user's pieces of
  /// loop `l` at `end`, oriented (user_loop()): chain_starts(l) when blended piece by piece.
  /// A target whose nodes are the source's (`as_source`) has the source's.
  const std::vector<std::size_t>& piece_start_nodes(std::size_t l, Sweep_end end) const {
    return starts_[end == Sweep_end::source ? 0 : 1].at(l);
  }

  /// The point at s of piece c of loop l of the profile at t:
  /// P_t(s) = scale(t) ((1 - w(t)) P_source(s) + w(t) P_target(s)).
  Point_2 profile_point(std::size_t l, std::size_t c, double s, double t) const {
    const Point_2 a = source_[l].pieces()[c](s);
    const double k = scale(t);
    if (target_.empty()) return Point_2(k * a.x(), k * a.y());
    const Point_2 b = target_[l].pieces()[c](s);
    const double w = blend(t);
    return Point_2(k * ((1 - w) * a.x() + w * b.x()), k * ((1 - w) * a.y() + w * b.y()));
  }

  /// The lift along T at t: (1 - t) h_S(p,q) + t h_T(p,q).
  double height(double t, double p, double q) const {
    double h = 0;
    if (d_.source_height) h = (1 - t) * d_.source_height(p, q);
    if (d_.target_height) h = h + t * d_.target_height(p, q);
    return h;
  }

  /// The linking side of piece c of loop l at (s, t).
  Point_3 side_point(std::size_t l, std::size_t c, double s, double t) const {
    const Point_2 p = profile_point(l, c, s, t);
    return point(t, p.x(), p.y(), height(t, p.x(), p.y()));
  }
  /// The caps, (u, v) = (p, q) at t = 0 and t = 1, lifted by their heights.
  Point_3 cap_point(Sweep_end end, double u, double v) const {
    if (end == Sweep_end::source) return point(0.0, u, v, d_.source_height ? d_.source_height(u, v) : 0.0);
    return point(1.0, u, v, d_.target_height ? d_.target_height(u, v) : 0.0);
  }

  /// The number of segments of piece c of loop l (the same at both ends).
  std::size_t segments(std::size_t l, std::size_t c) const { return counts_.at(l).at(c); }
  /// The s of the nodes of piece c of loop l at `end`, from 0 to 1 (the next piece's first node).
  const std::vector<double>& node_parameters(std::size_t l, std::size_t c, Sweep_end end) const {
    return (end == Sweep_end::source ? source_s_ : target_s_).at(l).at(c);
  }
  /// The nodes of loop l in (p, q), the (u,v) of the cap at `end`; each piece's last node left
  /// to the next.
  std::vector<Point_2> loop_nodes(std::size_t l, Sweep_end end) const {
    const double t = end == Sweep_end::source ? 0.0 : 1.0;
    std::vector<Point_2> nodes;
    for (std::size_t c = 0; c < number_of_pieces(l); ++c) {
      const auto& s = node_parameters(l, c, end);
      for (std::size_t k = 0; k + 1 < s.size(); ++k) nodes.push_back(profile_point(l, c, s[k], t));
    }
    return nodes;
  }
  /// The index of the first node of each piece of loop l: Sweep_volume_3::chain_starts.
  std::vector<std::size_t> chain_starts(std::size_t l) const {
    std::vector<std::size_t> starts;
    std::size_t n = 0;
    for (std::size_t c = 0; c < number_of_pieces(l); ++c) {
      starts.push_back(n);
      n += source_s_[l][c].size() - 1;
    }
    return starts;
  }

private:
  using Part = Profile_sweep_part;
  [[noreturn]] static void fail(const std::string& m, Part part, std::size_t loop = Profile_sweep_error::whole_profile,
                                Error_code code = Error_code::invalid_argument) {
    throw Profile_sweep_error(code, "profile sweep: " + m, part, loop);
  }
  // Piece c of oriented loop l, numbered as the user gave the loop's pieces.
  std::string piece_name(std::size_t l, std::size_t c) const {
    return loop_name(l) + ", piece " + std::to_string(reversed_[l] ? source_[l].size() - 1 - c : c);
  }
  // Six significant digits: 1e-09, not 0.000000.
  static std::string number_text(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", x);
    return text;
  }
  static std::string loop_name(std::size_t l) { return l == 0 ? "the outer loop" : "hole loop " + std::to_string(l); }

  static const Sweep_path& checked_path(const Sweep_path& path) {
    if (path.empty()) fail("no path", Part::path);
    if (!(path.length() > 0) || !std::isfinite(path.length())) fail("the path's length is zero or not finite", Part::path);
    return path;
  }

  void check_laws() const {
    for (int k = 0; k <= 16; ++k) {
      const double t = k / 16.0;
      if (!std::isfinite(twist(t))) fail("the twist law is NaN or infinite at t = " + std::to_string(t), Part::twist);
      if (!std::isfinite(blend(t))) fail("the blend law is NaN or infinite at t = " + std::to_string(t), Part::blend);
      if (!(scale(t) > 0) || !std::isfinite(scale(t)))
        fail("the scale law must be positive and finite, it is " + std::to_string(scale(t)) + " at t = " + std::to_string(t),
             Part::scale);
    }
    if (d_.element_size < 0 || !std::isfinite(d_.element_size)) fail("the element size must be a positive number", Part::element_size);
  }

  // Outer loop counter-clockwise, holes clockwise (Cap_3's convention), the target alike.
  void orient_and_check_profiles() {
    source_ = d_.source.loops;
    if (source_.empty()) fail("the source profile has no loop", Part::source_profile);
    if (d_.target) {
      target_ = d_.target->loops;
      if (target_.size() != source_.size())
        fail("the blend target has " + std::to_string(target_.size()) + " loops, the source " +
             std::to_string(source_.size()), Part::target_profile, Profile_sweep_error::whole_profile,
             Error_code::loop_mismatch);
      if (d_.blend_by == Blend_by::piece)
        for (std::size_t l = 0; l < source_.size(); ++l)
          if (target_[l].size() != source_[l].size())
            fail(loop_name(l) + " of the blend target has " + std::to_string(target_[l].size()) +
                 " pieces, the source's " + std::to_string(source_[l].size()) +
                 "; a blend by piece needs the same pieces (Blend_by::arc_length blends any)",
                 Part::target_profile, l, Error_code::loop_mismatch);
    }
    reversed_.assign(source_.size(), false);
    for (std::size_t l = 0; l < source_.size(); ++l) {
      const double area = source_[l].signed_area();
      if (!(std::abs(area) > 0)) fail(loop_name(l) + " of the source profile encloses no area", Part::source_profile, l);
      const bool want_positive = l == 0;
      if ((area > 0) != want_positive) {
        reversed_[l] = true;
        source_[l] = source_[l].reversed();
        if (!target_.empty()) target_[l] = target_[l].reversed();
      }
      if (!target_.empty() && (target_[l].signed_area() > 0) != want_positive)
        fail(loop_name(l) + " of the blend target runs the other way round from the source's", Part::target_profile, l,
             Error_code::loop_mismatch);
    }
    user_[0] = source_;
    user_[1] = target_;
    by_arc_length_.assign(source_.size(), false);
    breaks_[0].assign(source_.size(), {});
    breaks_[1].assign(source_.size(), {});
    for (std::size_t l = 0; l < target_.size(); ++l) {
      by_arc_length_[l] = d_.blend_by == Blend_by::arc_length ||
                          (d_.blend_by == Blend_by::automatic && target_[l].size() != source_[l].size());
      if (!by_arc_length_[l]) continue;
      source_[l] = Profile_loop({arc_length_piece(user_[0][l], breaks_[0][l])});
      target_[l] = Profile_loop({arc_length_piece(user_[1][l], breaks_[1][l])});
    }
  }

  // One piece through the whole of `loop`, s the fraction of its length from its first point;
  // `starts` gets the s of each piece's start, then 1. At a start's s it gives the piece's first
  // point exactly, so that the corners of a polygon are exact nodes.
  static Profile_piece arc_length_piece(const Profile_loop& loop, std::vector<double>& starts) {
    double length = 0;
    for (const auto& piece : loop.pieces()) length += piece.length();
    starts.assign(1, 0.0);
    double run = 0;
    for (std::size_t c = 0; c + 1 < loop.size(); ++c) {
      run += loop.pieces()[c].length();
      starts.push_back(run / length);
    }
    starts.push_back(1.0);
    const auto pieces = std::make_shared<const Profile_loop>(loop);
    return Profile_piece([pieces, starts](double s) {
      const std::size_t c = std::size_t(std::upper_bound(starts.begin() + 1, starts.end() - 1, s) - (starts.begin() + 1));
      const double f = std::min(std::max((s - starts[c]) / (starts[c + 1] - starts[c]), 0.0), 1.0);
      const Profile_piece& piece = pieces->pieces()[c];
      return piece(piece.parameter_at_length_fraction(f));
    }, Node_distribution{}, true);
  }

  // The segments of a piece or loop of `length` at the element size, bounded like a given count
  // (the case file's limit) before any allocation.
  std::size_t segments_for_length(double length, const std::string& name, std::size_t l) const {
    if (!(d_.element_size > 0)) fail(name + " has no node count and the sweep no element size", Part::source_profile, l);
    // Bounded like a given count (the case file's limit), before any allocation.
    const double n = length / d_.element_size;
    if (!(n <= 1e7))
      fail(name + ": its length " + number_text(length) + " over the element size " + number_text(d_.element_size) +
               " asks for more than 10^7 segments",
           Part::element_size);
    return std::max<std::size_t>(1, std::size_t(std::lround(n)));
  }

  // One more segment where the segments are longest, preferring counts not given.
  static void add_a_segment(std::vector<std::size_t>& count, const std::vector<bool>& given,
                            const std::vector<double>& length) {
    const std::size_t pieces = count.size();
    std::size_t best = pieces;
    for (int pass = 0; pass < 2 && best == pieces; ++pass)
      for (std::size_t c = 0; c < pieces; ++c)
        if ((pass == 1 || !given[c]) && (best == pieces || length[c] / count[c] > length[best] / count[best]))
          best = c;
    ++count[best];
  }

  // `total` segments over pieces of `length` in proportion, by largest remainder, at least one
  // each (total >= the pieces).
  static std::vector<std::size_t> split_by_length(std::size_t total, const std::vector<double>& length) {
    double sum = 0;
    for (double x : length) sum += x;
    std::vector<double> quota;
    std::vector<std::size_t> count;
    std::size_t given = 0;
    for (double x : length) {
      quota.push_back(double(total) * x / sum);
      count.push_back(std::max<std::size_t>(1, std::size_t(std::floor(quota.back()))));
      given += count.back();
    }
    const auto remainder = [&](std::size_t c) { return quota[c] - double(count[c]); };
    for (; given < total; ++given) {
      std::size_t best = 0;
      for (std::size_t c = 1; c < count.size(); ++c)
        if (remainder(c) > remainder(best)) best = c;
      ++count[best];
    }
    for (; given > total; --given) {  // the pieces raised to one segment took too many
      std::size_t best = count.size();
      for (std::size_t c = 0; c < count.size(); ++c)
        if (count[c] > 1 && (best == count.size() || remainder(c) < remainder(best))) best = c;
      --count[best];
    }
    return count;
  }

  void check_nodes(std::size_t l, std::size_t c) const {
    for (const auto end : {Sweep_end::source, Sweep_end::target}) {
      const double t = end == Sweep_end::source ? 0.0 : 1.0;
      for (double s : node_parameters(l, c, end)) {
        const Point_2 p = profile_point(l, c, s, t);
        const double h = height(t, p.x(), p.y());
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(h))
          fail(piece_name(l, c) + ": a NaN or infinite node or cap height at t = " + std::to_string(t),
               !std::isfinite(p.x()) || !std::isfinite(p.y())
                   ? (end == Sweep_end::target && !target_.empty() ? Part::target_profile : Part::source_profile)
                   : (end == Sweep_end::source ? Part::source_cap : Part::target_cap),
               l);
      }
    }
  }

  // Node counts per piece: given, or from the element size; the same at both ends. A loop
  // blended by arc length gets its nodes here too (its count comes from both ends' pieces).
  void count_segments() {
    counts_.resize(source_.size());
    source_s_.resize(source_.size());
    target_s_.resize(source_.size());
    starts_[0].resize(source_.size());
    starts_[1].resize(source_.size());
    for (std::size_t l = 0; l < source_.size(); ++l) {
      if (by_arc_length_[l]) {
        discretize_by_arc_length(l);
        continue;
      }
      const std::size_t pieces = source_[l].size();
      std::vector<std::size_t> count(pieces);
      std::vector<bool> given(pieces);
      std::vector<double> mean_length(pieces);
      for (std::size_t c = 0; c < pieces; ++c) {
        const Profile_piece& a = source_[l].pieces()[c];
        const Profile_piece& b = loop(l, Sweep_end::target).pieces()[c];
        const std::size_t na = a.nodes.segments, nb = target_.empty() ? na : b.nodes.segments;
        const std::string name = piece_name(l, c);
        if (na > 0 && nb > 0 && na != nb)
          fail(name + ": the source has " + std::to_string(na) + " segments, the blend target " + std::to_string(nb) +
               "; both ends need the same count", Part::target_profile, l, Error_code::loop_mismatch);
        mean_length[c] = 0.5 * (scale(0) * a.length() + scale(1) * b.length());
        given[c] = na > 0 || nb > 0;
        count[c] = given[c] ? std::max(na, nb) : segments_for_length(mean_length[c], name, l);
      }
      std::size_t total = 0;
      for (auto n : count) total += n;
      if (d_.even_loops && total % 2 == 1) {
        add_a_segment(count, given, mean_length);
        total += 1;
      }
      if (total < 3)
        fail(loop_name(l) + " has " + std::to_string(total) + " segments; at least 3 are needed", Part::source_profile, l);
      counts_[l] = std::move(count);
    }
  }

  // The node parameters at each end of the loops blended piece by piece.
  void place_nodes() {
    for (std::size_t l = 0; l < source_.size(); ++l) {
      if (by_arc_length_[l]) continue;  // placed with its count
      const auto& count = counts_[l];
      for (std::size_t c = 0; c < count.size(); ++c) {
        const Profile_piece& a = source_[l].pieces()[c];
        source_s_[l].push_back(a.node_parameters(count[c]));
        if (target_.empty()) target_s_[l].push_back(source_s_[l].back());
        else {
          const Profile_piece& b = target_[l].pieces()[c];
          target_s_[l].push_back(b.nodes.spacing == Node_spacing::as_source ? source_s_[l].back()
                                                                            : b.node_parameters(count[c]));
        }
        check_nodes(l, c);
      }
      starts_[0][l] = starts_[1][l] = chain_starts(l);
    }
  }

  // Loop l as one chain: its segment count n, each end's nodes on its own pieces
  // (Profile_sweep_3::blend_by says how), their s the fraction of the loop's length.
  void discretize_by_arc_length(std::size_t l) {
    const std::string name = loop_name(l);
    const char* end_name[2] = {"the source", "the blend target"};
    std::array<std::vector<std::size_t>, 2> count;
    std::array<std::vector<bool>, 2> given;
    std::array<std::vector<double>, 2> length;
    std::array<bool, 2> counted{false, false};
    std::array<std::size_t, 2> total{0, 0};
    std::size_t as_source = 0;
    for (int e = 0; e < 2; ++e)
      for (const auto& piece : user_[e][l].pieces()) {
        length[e].push_back(scale(double(e)) * piece.length());
        given[e].push_back(piece.nodes.segments > 0);
        counted[e] = counted[e] || given[e].back();
        if (e == 1 && piece.nodes.spacing == Node_spacing::as_source) ++as_source;
      }
    if (as_source != 0 && as_source != user_[1][l].size())
      fail(name + ": " + std::to_string(as_source) + " of the blend target's " + std::to_string(user_[1][l].size()) +
               " pieces take the source's node parameters; blended by arc length, the whole loop takes them or none",
           Part::target_profile, l);
    for (int e = 0; e < 2; ++e) {
      if (!counted[e]) continue;
      for (std::size_t c = 0; c < length[e].size(); ++c) {
        const std::size_t n = user_[e][l].pieces()[c].nodes.segments;
        count[e].push_back(n > 0 ? n : segments_for_length(length[e][c], name + " of " + end_name[e] + ", piece " + std::to_string(c), l));
        total[e] += count[e].back();
      }
    }
    if (counted[0] && counted[1] && total[0] != total[1])
      fail(name + ": the source's pieces have " + std::to_string(total[0]) + " segments in all, the blend target's " +
               std::to_string(total[1]) + "; blended by arc length, the loop has one count: give it at one end, or the same "
               "total at both",
           Part::target_profile, l, Error_code::loop_mismatch);
    std::size_t n = counted[0] ? total[0] : total[1];
    if (!counted[0] && !counted[1]) {
      double mean = 0;
      for (int e = 0; e < 2; ++e)
        for (double x : length[e]) mean += 0.5 * x;
      n = segments_for_length(mean, name, l);
    }
    if (d_.even_loops && n % 2 == 1) {
      ++n;
      for (int e = 0; e < 2; ++e)
        if (counted[e]) add_a_segment(count[e], given[e], length[e]);
    }
    if (n < 3) fail(name + " has " + std::to_string(n) + " segments; at least 3 are needed", Part::source_profile, l);
    for (int e = 0; e < 2; ++e) {
      if (counted[e] || (e == 1 && as_source)) continue;
      if (n < length[e].size())
        fail(name + " of " + end_name[e] + " has " + std::to_string(length[e].size()) + " pieces but the loop " +
                 std::to_string(n) + " segments; blended by arc length, each piece needs one at least",
             e == 0 ? Part::source_profile : Part::target_profile, l);
      count[e] = split_by_length(n, length[e]);
    }
    std::array<std::vector<double>, 2> s;
    for (int e = 0; e < 2; ++e) {
      if (e == 1 && as_source) {
        s[1] = s[0];
        starts_[1][l] = starts_[0][l];
        continue;
      }
      const auto& b = breaks_[e][l];
      for (std::size_t c = 0; c < count[e].size(); ++c) {
        const Profile_piece& piece = user_[e][l].pieces()[c];
        const std::vector<double> u = piece.node_parameters(count[e][c]);
        starts_[e][l].push_back(s[e].size());
        for (std::size_t k = 0; k < count[e][c]; ++k) s[e].push_back(b[c] + piece.length_fraction(u[k]) * (b[c + 1] - b[c]));
      }
      s[e].push_back(1.0);
    }
    source_s_[l] = {s[0]};
    target_s_[l] = {s[1]};
    counts_[l] = {n};
    check_nodes(l, 0);
  }

  // Where check_curvature() looks at a piece of loop l: 32 points, and for a loop blended by arc
  // length 32 per user's piece and both ends' piece starts (the blended outline's corners).
  std::vector<double> curvature_samples(std::size_t l) const {
    const std::size_t n = by_arc_length_[l] ? 32 * std::max(user_[0][l].size(), user_[1][l].size()) : 32;
    std::vector<double> s;
    for (std::size_t m = 0; m < n; ++m) s.push_back(double(m) / double(n));
    if (by_arc_length_[l])
      for (int e = 0; e < 2; ++e) s.insert(s.end(), breaks_[e][l].begin(), breaks_[e][l].end());
    return s;
  }

  // A closed path: the frame's holonomy, measured once, and a kink at the closure refused.
  void close_frame() {
    const Sweep_path& path = d_.path;
    const bool ends_meet = internal::norm(path.point(1) - path.point(0)) <= 1e-9 * path.length();
    if (!ends_meet) return;
    closed_ = path.closed();
    if (!closed_) {
      const double kink = std::acos(std::clamp(path.tangent(0) * path.tangent(1), -1.0, 1.0)) * 180 / std::acos(-1.0);
      fail("the path ends where it starts but its tangent turns there by " + number_text(kink) +
               " degrees: the sweep's ends would cross; close the path smoothly (a closed spline, an arc of 360 degrees)",
           Part::path);
    }
    const Frame f0 = rmf_(0), f1 = rmf_(1);
    holonomy_ = std::atan2(f1.N * f0.B, f1.N * f0.N);
  }

  // On a closed path the section at t = 1 must be the one at t = 0, node for node, for the ends
  // to join into a ring: the same scale, profile, cap heights at the loops, and whole turns of
  // twist.
  void check_closure() const {
    if (!closed_) return;
    const double pi = std::acos(-1.0), turns = (twist(1) - twist(0)) / (2 * pi);
    if (std::abs(turns - std::round(turns)) > 1e-9)
      fail("the path is closed, so the twist must be a whole number of turns for the ends to meet; it turns by " +
               number_text(turns * 360) + " degrees",
           Part::twist);
    double extent = 0, gap = 0;
    std::string where;
    const Point_3 origin = side_point(0, 0, 0.0, 0.0);
    for (std::size_t l = 0; l < source_.size(); ++l)
      for (std::size_t c = 0; c < source_[l].size(); ++c) {
        const auto& s0 = node_parameters(l, c, Sweep_end::source);
        const auto& s1 = node_parameters(l, c, Sweep_end::target);
        for (std::size_t k = 0; k < s0.size(); ++k) {
          const Point_3 a = side_point(l, c, s0[k], 0.0), b = side_point(l, c, s1[k], 1.0);
          extent = std::max(extent, internal::norm(a - origin));
          const double d = internal::norm(b - a);
          if (d > gap) gap = d, where = piece_name(l, c);
        }
      }
    if (gap > 1e-9 * extent)
      fail("the path is closed, but the section at t = 1 lies up to " + number_text(gap) + " from the one at t = 0 (" +
               where + "): the ends would overlap; a closed sweep needs the same scale, profile, nodes and cap heights at "
               "both ends",
           !target_.empty() ? Part::target_profile : scale(1) != scale(0) ? Part::scale : Part::path);
  }

  // The profile at each end, its nodes and 128 points a piece, under the cap of that end.
  void check_cap_extents() const {
    for (const auto end : {Sweep_end::source, Sweep_end::target}) {
      const Profile_sweep_3::Extent& extent = end == Sweep_end::source ? d_.source_extent : d_.target_extent;
      if (!extent) continue;
      const double t = end == Sweep_end::source ? 0.0 : 1.0;
      for (std::size_t l = 0; l < source_.size(); ++l)
        for (std::size_t c = 0; c < source_[l].size(); ++c) {
          std::vector<double> s = node_parameters(l, c, end);
          for (int k = 0; k < 128; ++k) s.push_back(k / 128.0);
          for (double x : s) {
            const Point_2 p = profile_point(l, c, x, t);
            if (!extent(p.x(), p.y()))
              fail(std::string(end == Sweep_end::source ? "the source" : "the target") + " cap does not reach over " +
                       piece_name(l, c) + ", at (p, q) = (" + number_text(p.x()) + ", " + number_text(p.y()) +
                       "); a cap given by a surface or a mesh must lie over the whole profile",
                   end == Sweep_end::source ? Part::source_cap : Part::target_cap, l, Error_code::invalid_surface);
          }
        }
    }
  }

  // X = c + o with o = p N' + q B' has dX/ds = T (1 - kappa . o) + (normal terms): the sweep
  // folds where a profile point reaches the path's centre of curvature (kappa . o >= 1).
  // Sampled per piece of the path (a joint may turn the tangent), kappa by central differences.
  void check_curvature() const {
    const std::size_t samples = 512;
    const double h = 0.25 / samples, length = d_.path.length();
    const std::vector<double> joints = d_.path.joints();
    std::vector<std::vector<double>> profile_samples;
    for (std::size_t l = 0; l < source_.size(); ++l) profile_samples.push_back(curvature_samples(l));
    for (std::size_t i = 0; i < samples; ++i) {
      const double t = (i + 0.5) / samples;
      if (std::any_of(joints.begin(), joints.end(), [&](double j) { return std::abs(j - t) < 2 * h; })) continue;
      const Vector_3 kappa = (d_.path.tangent(t + h) - d_.path.tangent(t - h)) / (2 * h * length);
      const double k = std::sqrt(kappa.squared_length());
      if (!(k * length > 1e-9)) continue;
      const Frame f = frame(t);
      double reach = 0;
      for (std::size_t l = 0; l < source_.size(); ++l)
        for (std::size_t c = 0; c < source_[l].size(); ++c)
          for (double s : profile_samples[l]) {
            const Point_2 p = profile_point(l, c, s, t);
            reach = std::max(reach, (p.x() * f.N + p.y() * f.B) * kappa / k);
          }
      if (reach * k >= 1)
        fail("at t = " + std::to_string(t) + " the profile reaches " + std::to_string(reach) +
                 " towards the path's centre of curvature, whose radius there is " + std::to_string(1 / k) +
                 ": the sweep would fold over itself; make the profile smaller or the path bend less",
             Part::path, Profile_sweep_error::whole_profile, Error_code::invalid_surface);
    }
  }

  Profile_sweep_3 d_;
  Rotation_minimizing_frame rmf_;
  std::vector<Profile_loop> source_, target_;  // oriented; target_ empty without a blend
  std::array<std::vector<Profile_loop>, 2> user_;  // source_ and target_ in the user's pieces
  std::vector<bool> reversed_, by_arc_length_;
  std::array<std::vector<std::vector<double>>, 2> breaks_;  // by arc length: the s of each user piece's start, 1
  std::array<std::vector<std::vector<std::size_t>>, 2> starts_;  // piece_start_nodes()
  std::vector<std::vector<std::size_t>> counts_;
  std::vector<std::vector<std::vector<double>>> source_s_, target_s_;
  bool closed_ = false;
  double holonomy_ = 0;
};

namespace internal {

template <class Kernel>
typename Kernel::Point_3 to_kernel(const Path_kernel::Point_3& p) {
  using FT = typename Kernel::FT;
  return typename Kernel::Point_3(FT(p.x()), FT(p.y()), FT(p.z()));
}
template <class Kernel>
typename Kernel::Vector_3 to_kernel(const Path_kernel::Vector_3& v) {
  using FT = typename Kernel::FT;
  return typename Kernel::Vector_3(FT(v.x()), FT(v.y()), FT(v.z()));
}

// The cap's loops in (u,v) and a bounding box of the loops (densely sampled) with a margin.
template <class Kernel>
std::pair<std::vector<std::vector<typename Kernel::Point_2>>, Parameter_domain<typename Kernel::FT>>
cap_loops(const Profile_sweep_map& map, Sweep_end end) {
  using FT = typename Kernel::FT;
  std::vector<std::vector<typename Kernel::Point_2>> loops;
  double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
  const double t = end == Sweep_end::source ? 0.0 : 1.0;
  for (std::size_t l = 0; l < map.number_of_loops(); ++l) {
    loops.emplace_back();
    for (const auto& p : map.loop_nodes(l, end)) loops.back().emplace_back(FT(p.x()), FT(p.y()));
    for (std::size_t c = 0; c < map.number_of_pieces(l); ++c)
      for (int k = 0; k <= 128; ++k) {
        const auto p = map.profile_point(l, c, k / 128.0, t);
        lo[0] = std::min(lo[0], p.x()), hi[0] = std::max(hi[0], p.x());
        lo[1] = std::min(lo[1], p.y()), hi[1] = std::max(hi[1], p.y());
      }
  }
  const double margin = 0.1 * std::max(hi[0] - lo[0], hi[1] - lo[1]);
  return {loops, Parameter_domain<FT>{FT(lo[0] - margin), FT(hi[0] + margin), FT(lo[1] - margin), FT(hi[1] + margin)}};
}

} // namespace internal

/// \ingroup PkgSweepMesher3Volumes
/// The Sweep_volume_3 of a profile sweep: caps with (u,v) = (p,q), one linking side per profile
/// piece on [0,1]^2 (s along the piece, t along the path), the path as spine. Planar caps have
/// analytic derivatives; lifted caps and the sides use Function_surface_3's central differences.
/// The volume's surfaces share `map`.
/// \tparam Kernel a model of `SweepTraits_3`
/// \throws Sweep_error when the loops do not correspond (check_loop_correspondence()).
template <class Kernel>
Sweep_volume_3<Kernel> make_sweep_volume(std::shared_ptr<const Profile_sweep_map> map) {
  using FT = typename Kernel::FT;
  using Vector_3 = typename Kernel::Vector_3;
  using Surface = Function_surface_3<Kernel>;
  const auto cap = [&map](Sweep_end end) {
    auto [loops, domain] = internal::cap_loops<Kernel>(*map, end);
    const bool lifted = end == Sweep_end::source ? bool(map->description().source_height)
                                                 : bool(map->description().target_height);
    const auto f = map->frame(end == Sweep_end::source ? 0.0 : 1.0);
    typename Surface::Vector_function du, dv;
    if (!lifted) {
      const Vector_3 n = internal::to_kernel<Kernel>(f.N), b = internal::to_kernel<Kernel>(f.B);
      du = [n](const FT&, const FT&) { return n; };
      dv = [b](const FT&, const FT&) { return b; };
    }
    Surface s([map, end](const FT& u, const FT& v) {
      return internal::to_kernel<Kernel>(map->cap_point(end, CGAL::to_double(u), CGAL::to_double(v)));
    }, domain, du, dv);
    return Cap_3<Kernel, Surface>{s, loops};
  };
  Sweep_volume_3<Kernel> volume{cap(Sweep_end::source), cap(Sweep_end::target), {}, {}, map->description().levels, {}};
  for (std::size_t l = 0; l < map->number_of_loops(); ++l) {
    volume.chain_starts.push_back(map->chain_starts(l));
    volume.sides.emplace_back();
    for (std::size_t c = 0; c < map->number_of_pieces(l); ++c) {
      Surface s([map, l, c](const FT& s, const FT& t) {
        return internal::to_kernel<Kernel>(map->side_point(l, c, CGAL::to_double(s), CGAL::to_double(t)));
      }, Parameter_domain<FT>{FT(0), FT(1), FT(0), FT(1)});
      std::vector<FT> source_s, target_s;
      for (double x : map->node_parameters(l, c, Sweep_end::source)) source_s.push_back(FT(x));
      for (double x : map->node_parameters(l, c, Sweep_end::target)) target_s.push_back(FT(x));
      volume.sides.back().push_back(Linking_side_3<Kernel>{s, source_s, target_s});
    }
  }
  volume.spine = [map](double t) { return internal::to_kernel<Kernel>(map->path().point(t)); };
  check_loop_correspondence<Kernel>(volume.source.loops, volume.target.loops);
  return volume;
}

/// \ingroup PkgSweepMesher3Volumes
/// The Sweep_volume_3 of the profile sweep `sweep` (the README's example): make_sweep_volume()
/// of its Profile_sweep_map.
/// \tparam Kernel a model of `SweepTraits_3`
/// \throws Sweep_error as the Profile_sweep_map constructor does.
template <class Kernel>
Sweep_volume_3<Kernel> make_sweep_volume(const Profile_sweep_3& sweep) {
  return make_sweep_volume<Kernel>(std::make_shared<const Profile_sweep_map>(sweep));
}

/// \ingroup PkgSweepMesher3Volumes
/// The volume the profile sweep `map` encloses, computed from its description, not from a mesh:
/// with X = c + p N' + q B', det(X_t, X_p, X_q) = L (1 - k . (p N' + q B')) (L the path's
/// length, k its curvature vector), so V = L int_0^1 (A(t) - k . (M_p N' + M_q B')) dt, A(t) and
/// (M_p, M_q) the area and first moments of the section at t (the scaled, blended profile, by
/// Green's theorem on chords of each piece, m and m/2 of them extrapolated (Richardson: the
/// chords' error goes as 1/m^2), m = 1024 shared among the pieces, at least 16 each), by 5-point
/// Gauss-Legendre on 32 intervals of t split at the path's joints. The relative error is about
/// 1e-9 for a circle, rounding for polygons. NaN when the volume is not known this way: lifted
/// caps, or a joint where the path's tangent jumps.
inline double profile_sweep_volume(const Profile_sweep_map& map) {
  const auto& d = map.description();
  if (d.source_height || d.target_height) return std::numeric_limits<double>::quiet_NaN();
  const Sweep_path& path = map.path();
  std::vector<double> ends{0.0};
  for (double j : path.joints()) {
    if (internal::norm(path.tangent(j + 1e-9) - path.tangent(j - 1e-9)) > 1e-6) return std::numeric_limits<double>::quiet_NaN();
    ends.push_back(j);
  }
  ends.push_back(1.0);
  static const double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640, 0.9061798459386640};
  static const double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891, 0.2369268850561891};
  std::size_t pieces = 0;
  for (std::size_t l = 0; l < map.number_of_loops(); ++l) pieces += map.number_of_pieces(l);
  const int intervals = 32, chords = 2 * std::max<int>(8, int(512 / std::max<std::size_t>(pieces, 1)));
  const double length = path.length();
  // Area and first moments of the section at t on n chords a piece.
  const auto section = [&map](double t, int n) {
    std::array<double, 3> sums{0, 0, 0};
    for (std::size_t l = 0; l < map.number_of_loops(); ++l)
      for (std::size_t c = 0; c < map.number_of_pieces(l); ++c)
        for (int k = 0; k < n; ++k) {
          const auto p0 = map.profile_point(l, c, double(k) / n, t), p1 = map.profile_point(l, c, double(k + 1) / n, t);
          const double cross = p0.x() * p1.y() - p1.x() * p0.y();
          sums[0] += cross / 2;
          sums[1] += (p0.x() + p1.x()) * cross / 6;
          sums[2] += (p0.y() + p1.y()) * cross / 6;
        }
    return sums;
  };
  double volume = 0;
  for (std::size_t e = 0; e + 1 < ends.size(); ++e)
    for (int i = 0; i < intervals; ++i) {
      const double a = ends[e] + (ends[e + 1] - ends[e]) * i / intervals;
      const double b = ends[e] + (ends[e + 1] - ends[e]) * (i + 1) / intervals;
      for (int g = 0; g < 5; ++g) {
        const double t = 0.5 * (a + b) + 0.5 * (b - a) * x[g];
        const auto fine = section(t, chords), coarse = section(t, chords / 2);
        const double area = (4 * fine[0] - coarse[0]) / 3, mp = (4 * fine[1] - coarse[1]) / 3,
                     mq = (4 * fine[2] - coarse[2]) / 3;
        const double h = 1e-5;
        const auto kappa = (path.tangent(std::min(t + h, b)) - path.tangent(std::max(t - h, a))) /
                           ((std::min(t + h, b) - std::max(t - h, a)) * length);
        const auto f = map.frame(t);
        volume += 0.5 * (b - a) * w[g] * length * (area - kappa * (mp * f.N + mq * f.B));
      }
    }
  return volume;
}

} // namespace Sweep_mesher_3

#endif
