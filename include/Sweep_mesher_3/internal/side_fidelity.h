// SPDX-License-Identifier: GPL-3.0-or-later
// How faithfully the level loops follow the volume's linking sides: the turn of each layer's
// cross-section about the sweep, accumulated along the true sides between levels, and the
// distance from each linking-side face's centre to the true side, relative to the face's size.
#ifndef SWEEP_MESHER_3_INTERNAL_SIDE_FIDELITY_H
#define SWEEP_MESHER_3_INTERNAL_SIDE_FIDELITY_H

#include <Sweep_mesher_3/Sweep_error.h>
#include <Sweep_mesher_3/Sweep_volume_3.h>
#include <Sweep_mesher_3/internal/quad_smoothing.h>
#include <Sweep_mesher_3/internal/transfinite.h>
#include <Sweep_mesher_3/mesh_linking_sides.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {
namespace internal {

using Side_vector = Xyz_3;

// The (s,t) of the linking sides' nodes at each level, as step 3 placed them, and the sides'
// surfaces evaluated in double.
template <class Kernel>
class Side_parameters {
public:
  using FT = typename Kernel::FT;

  Side_parameters(const Sweep_volume_3<Kernel>& volume, const Level_loops<Kernel>& loops)
    : volume_(volume), loops_(loops), r_(volume.levels.layers()) {
    std::size_t edge = 0;
    for (std::size_t l = 0; l < volume.chain_starts.size(); ++l) {
      first_edge_.push_back(edge);
      edge += volume.chain_starts[l].size();
    }
  }

  int layers() const { return r_; }
  // Nodes of chain c of loop l, its closing node (the next chain's first) included.
  std::size_t chain_nodes(std::size_t l, std::size_t c) const { return volume_.sides[l][c].source_s.size(); }

  // (s,t) of node i of chain c of loop l at level k, by step 3's transfinite rule.
  std::array<double, 2> st(std::size_t l, std::size_t c, std::size_t i, int k) const {
    const auto& side = volume_.sides[l][c];
    const std::size_t chains = volume_.chain_starts[l].size();
    const double left = loops_.edge_t[first_edge_[l] + c][std::size_t(k)];
    const double right = loops_.edge_t[first_edge_[l] + (c + 1) % chains][std::size_t(k)];
    if (i == 0) return {0.0, left};
    if (i + 1 == side.source_s.size()) return {1.0, right};
    double s, t;
    transfinite_parameters(CGAL::to_double(side.source_s[i]), CGAL::to_double(side.target_s[i]), left, right, s, t);
    if (k == 0) t = 0;
    if (k == r_) t = 1;
    return {s, t};
  }

  Side_vector point(std::size_t l, std::size_t c, const std::array<double, 2>& st) const {
    const auto p = volume_.sides[l][c].surface(FT(st[0]), FT(st[1]));
    return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  }

  // The level loops' node of chain c of loop l, node i, at level k.
  Side_vector node(std::size_t l, std::size_t c, std::size_t i, int k, std::size_t offset) const {
    const std::size_t m = volume_.source.loops[l].size();
    const auto& p = loops_.points[std::size_t(k)][offset + (volume_.chain_starts[l][c] + i) % m];
    return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  }

private:
  const Sweep_volume_3<Kernel>& volume_;
  const Level_loops<Kernel>& loops_;
  int r_;
  std::vector<std::size_t> first_edge_;
};

// The angle (radians) that carries the cross-section `a` onto `b` about their loops' normal:
// the best-fitting rotation of the points about their centroids, projected normal to it. The
// first `outer` points are the outer loop, in order, for the normal (Newell's).
inline double section_rotation(const std::vector<Side_vector>& a, const std::vector<Side_vector>& b, std::size_t outer) {
  const auto newell = [outer](const std::vector<Side_vector>& p) {
    Side_vector n{0, 0, 0};
    for (std::size_t i = 0; i < outer; ++i) {
      const Side_vector& u = p[i];
      const Side_vector& v = p[(i + 1) % outer];
      n[0] += (u[1] - v[1]) * (u[2] + v[2]);
      n[1] += (u[2] - v[2]) * (u[0] + v[0]);
      n[2] += (u[0] - v[0]) * (u[1] + v[1]);
    }
    const double length = norm3(n);
    return length > 0 ? Side_vector{n[0] / length, n[1] / length, n[2] / length} : n;
  };
  const auto centroid = [](const std::vector<Side_vector>& p) {
    Side_vector c{0, 0, 0};
    for (const Side_vector& q : p)
      for (int j = 0; j < 3; ++j) c[std::size_t(j)] += q[std::size_t(j)] / double(p.size());
    return c;
  };
  const Side_vector na = newell(a), nb = newell(b);
  Side_vector n{na[0] + nb[0], na[1] + nb[1], na[2] + nb[2]};
  const double length = norm3(n);
  if (!(length > 0)) return 0;
  for (double& x : n) x /= length;
  const Side_vector ca = centroid(a), cb = centroid(b);
  double sine = 0, cosine = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    Side_vector u = sub3(a[i], ca), v = sub3(b[i], cb);
    const double un = dot3(u, n), vn = dot3(v, n);
    for (int j = 0; j < 3; ++j) u[std::size_t(j)] -= un * n[std::size_t(j)], v[std::size_t(j)] -= vn * n[std::size_t(j)];
    sine += dot3(cross3(u, v), n);
    cosine += dot3(u, v);
  }
  return std::atan2(sine, cosine);
}

// Per layer, the turn (degrees, signed) of the cross-section about the sweep from level k to
// level k + 1, accumulated over sub-levels on the true linking sides (the level loops alone
// cannot tell a turn of 270 degrees from one of -90). Up to 32 nodes per loop are followed;
// sub-levels are refined until no step turns by more than 30 degrees.
template <class Kernel>
std::vector<double> layer_turns(const Sweep_volume_3<Kernel>& volume, const Level_loops<Kernel>& loops) {
  const Side_parameters<Kernel> sides(volume, loops);
  struct Sample { std::size_t l, c, i; };
  std::vector<Sample> samples;
  std::size_t outer = 0;
  for (std::size_t l = 0; l < volume.chain_starts.size(); ++l) {
    const std::size_t m = volume.source.loops[l].size(), stride = std::max<std::size_t>(1, m / 32);
    const auto& starts = volume.chain_starts[l];
    for (std::size_t j = 0; j < m; j += stride) {
      const std::size_t c = std::size_t(std::upper_bound(starts.begin(), starts.end(), j) - starts.begin()) - 1;
      samples.push_back({l, c, j - starts[c]});
      if (l == 0) ++outer;
    }
  }
  const int r = sides.layers();
  std::vector<double> turns(std::size_t(r), 0.0);
  std::vector<std::array<double, 2>> from(samples.size()), to(samples.size());
  const auto section = [&](double lambda) {
    std::vector<Side_vector> points(samples.size());
    for (std::size_t j = 0; j < samples.size(); ++j) {
      const std::array<double, 2> st{(1 - lambda) * from[j][0] + lambda * to[j][0],
                                     (1 - lambda) * from[j][1] + lambda * to[j][1]};
      points[j] = sides.point(samples[j].l, samples[j].c, st);
    }
    return points;
  };
  constexpr double pi = 3.14159265358979323846, largest_step = pi / 6;
  for (int k = 0; k < r; ++k) {
    for (std::size_t j = 0; j < samples.size(); ++j) {
      from[j] = sides.st(samples[j].l, samples[j].c, samples[j].i, k);
      to[j] = sides.st(samples[j].l, samples[j].c, samples[j].i, k + 1);
    }
    for (int steps = 8;; steps *= 4) {
      double turn = 0, worst = 0;
      std::vector<Side_vector> previous = section(0);
      for (int q = 1; q <= steps; ++q) {
        std::vector<Side_vector> next = section(double(q) / steps);
        const double step = section_rotation(previous, next, outer);
        turn += step;
        worst = std::max(worst, std::abs(step));
        previous = std::move(next);
      }
      if (worst <= largest_step || steps >= 2048) {
        turns[std::size_t(k)] = turn * 180 / pi;
        break;
      }
    }
  }
  return turns;
}

// Whether the target nodes lie on the source nodes, node for node, to 1e-9 of the source's
// extent: a closed sweep (a revolve by 360 degrees, a closed path), meshed as one ring.
template <class Point_3>
bool caps_coincide(const std::vector<Point_3>& source, const std::vector<Point_3>& target) {
  if (source.empty() || source.size() != target.size()) return false;
  const auto at = [](const Point_3& p) {
    return Side_vector{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  };
  double extent = 0, gap = 0;
  const Side_vector o = at(source[0]);
  for (std::size_t i = 0; i < source.size(); ++i) {
    extent = std::max(extent, norm3(sub3(at(source[i]), o)));
    gap = std::max(gap, norm3(sub3(at(source[i]), at(target[i]))));
  }
  return gap <= 1e-9 * extent;
}

// Sweep_error for a front-end that meshes no closed sweep (`front_end` says which).
[[noreturn]] inline void refuse_closed_sweep(const std::string& front_end) {
  throw Sweep_error(Error_code::invalid_argument,
                    front_end + ": the target cap lies on the source cap (a closed sweep: a revolve by 360 degrees or a "
                                "closed path), which " + front_end + " does not mesh; mesh it alone and in memory (sweep(), "
                                "or sweep_mesh without --stream), as one ring");
}

// A number of degrees as the messages print it.
inline std::string degrees_text(double degrees) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", degrees);
  return text;
}

// Sweep_error when a layer turns by 180 degrees or more: its hexes' straight edges would join
// each node to the image of a different turn (270 degrees meshes as -90, 360 as none).
inline void check_layer_turns(const std::vector<double>& turns) {
  std::size_t worst = 0;
  for (std::size_t k = 0; k < turns.size(); ++k)
    if (std::abs(turns[k]) > std::abs(turns[worst])) worst = k;
  if (turns.empty() || std::abs(turns[worst]) < 180 * (1 - 1e-9)) return;
  // The layers at which the worst layer's share would turn by less than 180.
  const double r = double(turns.size());
  const double needed = std::floor(std::abs(turns[worst]) * r / 180 + 1e-6) + 1;
  throw Layer_turn_error("layer " + std::to_string(worst) + " turns by " + degrees_text(std::abs(turns[worst])) +
                             " degrees about the sweep (a layer must turn by less than 180); " +
                             std::to_string(static_cast<long long>(needed)) + " layers or more would mesh this twist",
                         static_cast<long long>(needed));
}

// Per layer, the largest distance from a linking-side face's centre (the mean of its corners)
// to the true side surface, relative to the mean length of its two edges along the loops: the
// nearest point of the side is sought by Gauss-Newton in (s,t) inside the face's parameter box.
template <class Kernel>
std::vector<double> side_deviation(const Sweep_volume_3<Kernel>& volume, const Level_loops<Kernel>& loops) {
  const Side_parameters<Kernel> sides(volume, loops);
  const int r = sides.layers();
  std::vector<double> deviation(std::size_t(r), 0.0);
  std::size_t offset = 0;
  for (std::size_t l = 0; l < volume.chain_starts.size(); ++l) {
    for (std::size_t c = 0; c < volume.chain_starts[l].size(); ++c) {
      const std::size_t nodes = sides.chain_nodes(l, c);
      for (int k = 1; k <= r; ++k)
        for (std::size_t i = 0; i + 1 < nodes; ++i) {
          const std::array<std::pair<std::size_t, int>, 4> corner{{{i, k - 1}, {i + 1, k - 1}, {i + 1, k}, {i, k}}};
          Side_vector centre{0, 0, 0};
          std::array<double, 2> st{0, 0}, lo{1, 1}, hi{0, 0};
          std::array<Side_vector, 4> p;
          for (int q = 0; q < 4; ++q) {
            p[std::size_t(q)] = sides.node(l, c, corner[std::size_t(q)].first, corner[std::size_t(q)].second, offset);
            const auto a = sides.st(l, c, corner[std::size_t(q)].first, corner[std::size_t(q)].second);
            for (int j = 0; j < 3; ++j) centre[std::size_t(j)] += p[std::size_t(q)][std::size_t(j)] / 4;
            for (int j = 0; j < 2; ++j) {
              st[std::size_t(j)] += a[std::size_t(j)] / 4;
              lo[std::size_t(j)] = std::min(lo[std::size_t(j)], a[std::size_t(j)]);
              hi[std::size_t(j)] = std::max(hi[std::size_t(j)], a[std::size_t(j)]);
            }
          }
          // The element size across the side: the face's two edges along the loops (its edges
          // along the sweep are chords, as long as the layer and its turn make them).
          const double size = (norm3(sub3(p[1], p[0])) + norm3(sub3(p[2], p[3]))) / 2;
          if (!(size > 0)) continue;
          // Gauss-Newton from `from` for the nearest point of the side to the centre.
          const auto nearest = [&](std::array<double, 2> st) {
            Side_vector x = sides.point(l, c, st);
            for (int iteration = 0; iteration < 8; ++iteration) {
              const double hs = std::max(1e-7, 1e-3 * (hi[0] - lo[0])), ht = std::max(1e-7, 1e-3 * (hi[1] - lo[1]));
              const Side_vector xs = sub3(sides.point(l, c, {st[0] + hs, st[1]}), x);
              const Side_vector xt = sub3(sides.point(l, c, {st[0], st[1] + ht}), x);
              const Side_vector e = sub3(centre, x);
              const double a = dot3(xs, xs), b = dot3(xs, xt), d = dot3(xt, xt), det = a * d - b * b;
              if (!(det > 0)) break;
              const double es = dot3(xs, e), et = dot3(xt, e);
              std::array<double, 2> next{st[0] + hs * (d * es - b * et) / det, st[1] + ht * (a * et - b * es) / det};
              for (int j = 0; j < 2; ++j) next[std::size_t(j)] = std::min(std::max(next[std::size_t(j)], lo[std::size_t(j)]), hi[std::size_t(j)]);
              const Side_vector y = sides.point(l, c, next);
              if (!(norm3(sub3(centre, y)) < norm3(e))) break;
              const bool settled = std::abs(next[0] - st[0]) <= 1e-9 * hs && std::abs(next[1] - st[1]) <= 1e-9 * ht;
              st = next;
              x = y;
              if (settled) break;
            }
            return norm3(sub3(centre, x));
          };
          double distance = nearest(st);
          // Far from the side (a strong turn), the search may rest in a local minimum: restart
          // from the best of a 5 x 5 grid over the face's parameter box.
          if (distance > 0.05 * size) {
            std::array<double, 2> start = st;
            double closest = distance;
            for (int i = 0; i <= 4; ++i)
              for (int j = 0; j <= 4; ++j) {
                const std::array<double, 2> g{lo[0] + (hi[0] - lo[0]) * i / 4, lo[1] + (hi[1] - lo[1]) * j / 4};
                const double to_g = norm3(sub3(centre, sides.point(l, c, g)));
                if (to_g < closest) closest = to_g, start = g;
              }
            distance = std::min(distance, nearest(start));
          }
          double& worst = deviation[std::size_t(k - 1)];
          worst = std::max(worst, distance / size);
        }
    }
    offset += volume.source.loops[l].size();
  }
  return deviation;
}

} // namespace internal
} // namespace Sweep_mesher_3

#endif
