// SPDX-License-Identifier: GPL-3.0-or-later
// Interval assignment for swept B-rep solids: a node count per edge such that opposite
// logical sides of every linking face (and of a structured source cap) get equal totals,
// every column of a solid the same number of layers, and an unstructured cap's loops even
// totals; counts near length / element size. Solids that share edges share their counts.
#ifndef SWEEP_MESHER_3_SWEEP_INTERVALS_H
#define SWEEP_MESHER_3_SWEEP_INTERVALS_H

#include <Sweep_mesher_3/Brep_view.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <Sweep_mesher_3/sweep_detection.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

// Integer counts x_e >= minimum_e on edges under constraints on sums of them: two sums equal,
// a sum even, a sum at least m, a sum fixed. Edges that two single-edge sums make equal form
// one group (Tam and Armstrong's interval matching, as Interval_matching of Assembly_3.h does)
// whose count starts at its mean length over the element size; the sums are then met by
// raising the count of the group, on the smaller side, with the longest intervals, until every
// constraint holds (Mitchell's heuristic for interval assignment, without the linear program).
class Interval_assignment {
public:
  Interval_assignment(std::vector<double> lengths, std::vector<std::size_t> minimum)
    : length_(std::move(lengths)), minimum_(std::move(minimum)), parent_(length_.size()) {
    if (minimum_.size() != length_.size())
      throw Sweep_error(Error_code::invalid_argument, "interval assignment: one minimum per edge is needed");
    std::iota(parent_.begin(), parent_.end(), std::size_t(0));
  }

  // sum(a) == sum(b); `reason` names the face whose sides they are, for the error message.
  void equal(std::vector<std::size_t> a, std::vector<std::size_t> b, std::string reason) {
    if (a.size() == 1 && b.size() == 1) unite(a[0], b[0]);
    constraints_.push_back({Kind::equal, std::move(a), std::move(b), 0, std::move(reason)});
  }
  void even(std::vector<std::size_t> a, std::string reason) {
    constraints_.push_back({Kind::even, std::move(a), {}, 0, std::move(reason)});
  }
  void at_least(std::vector<std::size_t> a, std::size_t m, std::string reason) {
    constraints_.push_back({Kind::at_least, std::move(a), {}, m, std::move(reason)});
  }
  // sum(a) == n: the edges get n split by their lengths, and keep it.
  void total(std::vector<std::size_t> a, std::size_t n, std::string reason) {
    constraints_.push_back({Kind::total, std::move(a), {}, n, std::move(reason)});
  }

  // The count of every edge (0 for edges no constraint mentions). Throws Sweep_error naming
  // the constraint that cannot be met.
  std::vector<std::size_t> solve(double element_size) {
    if (!(element_size > 0) || !std::isfinite(element_size))
      throw Sweep_error(Error_code::invalid_argument, "interval assignment: the element size must be a positive number");
    const std::size_t n = length_.size();
    std::vector<bool> used(n, false);
    for (const auto& c : constraints_) {
      for (std::size_t e : c.a) used.at(e) = true;
      for (std::size_t e : c.b) used.at(e) = true;
    }
    // Groups: mean length and largest minimum.
    std::vector<double> sum(n, 0);
    std::vector<std::size_t> members(n, 0), minimum(n, 1), count(n, 0);
    for (std::size_t e = 0; e < n; ++e) {
      if (!used[e]) continue;
      const std::size_t g = find(e);
      sum[g] += length_[e];
      ++members[g];
      minimum[g] = std::max(minimum[g], minimum_[e]);
    }
    std::vector<bool> fixed(n, false);
    for (std::size_t g = 0; g < n; ++g)
      if (members[g] > 0) count[g] = std::max(minimum[g], std::size_t(std::lround(sum[g] / members[g] / element_size)));
    // Fixed totals first, split by length (largest remainders).
    for (const auto& c : constraints_) {
      if (c.kind != Kind::total) continue;
      const auto groups = group_multiplicities(c.a);
      double length = 0;
      for (const auto& [g, m] : groups) length += m * sum[g] / members[g];
      std::size_t given = 0;
      std::vector<std::pair<double, std::size_t>> remainders;
      for (const auto& [g, m] : groups) {
        const double ideal = double(c.n) * (sum[g] / members[g]) / length;
        if (fixed[g]) {  // by an earlier total
          given += count[g] * m;
          continue;
        }
        const std::size_t k = std::max<std::size_t>(1, std::size_t(std::floor(ideal)));
        count[g] = k;
        given += k * m;
        remainders.push_back({ideal - double(k), g});
      }
      std::sort(remainders.rbegin(), remainders.rend());
      for (const auto& r : remainders) {
        const std::size_t m = multiplicity(groups, r.second);
        if (fixed[r.second]) continue;
        if (given + m > c.n) continue;
        ++count[r.second];
        given += m;
      }
      for (const auto& [g, m] : groups) fixed[g] = true;
      if (total_of(c.a, count) != c.n)
        throw Sweep_error(Error_code::not_sweepable,
                          "interval assignment: " + c.reason + " cannot take " + std::to_string(c.n) + " intervals");
    }
    // One interval at a time, so that a deficit spreads over the longest intervals.
    const std::size_t passes = 1000 * (constraints_.size() + 1);
    for (std::size_t pass = 0;; ++pass) {
      if (pass == passes)
        throw Sweep_error(Error_code::not_sweepable, "interval assignment: the counts do not settle; the sides of " +
                                                         last_reason_ + " cannot be made to agree");
      bool changed = false;
      for (const auto& c : constraints_) {
        last_reason_ = c.reason;
        if (c.kind == Kind::equal) {
          const std::size_t sa = total_of(c.a, count), sb = total_of(c.b, count);
          if (sa == sb) continue;
          raise(sa < sb ? c.a : c.b, 1, count, fixed, sum, members, c.reason);
          changed = true;
        } else if (c.kind == Kind::even) {
          if (total_of(c.a, count) % 2 == 0) continue;
          const auto groups = group_multiplicities(c.a);
          std::size_t best = n;
          for (const auto& [g, m] : groups)
            if (m % 2 == 1 && !fixed[g] && (best == n || sum[g] / members[g] / count[g] > sum[best] / members[best] / count[best]))
              best = g;
          if (best == n)
            throw Sweep_error(Error_code::not_sweepable, "interval assignment: " + c.reason + " cannot get an even number of intervals");
          ++count[best];
          changed = true;
        } else if (c.kind == Kind::at_least) {
          const std::size_t s = total_of(c.a, count);
          if (s >= c.n) continue;
          raise(c.a, 1, count, fixed, sum, members, c.reason);
          changed = true;
        }
      }
      if (!changed) break;
      for (std::size_t g = 0; g < n; ++g)
        if (count[g] > 100000000)
          throw Sweep_error(Error_code::not_sweepable, "interval assignment: the counts grow without bound; the sides of " +
                                                           last_reason_ + " cannot be made to agree");
    }
    std::vector<std::size_t> result(n, 0);
    for (std::size_t e = 0; e < n; ++e)
      if (used[e]) result[e] = count[find(e)];
    return result;
  }

private:
  enum class Kind { equal, even, at_least, total };
  struct Constraint {
    Kind kind;
    std::vector<std::size_t> a, b;
    std::size_t n;
    std::string reason;
  };

  std::size_t find(std::size_t e) {
    while (parent_[e] != e) e = parent_[e] = parent_[parent_[e]];
    return e;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
  std::vector<std::pair<std::size_t, std::size_t>> group_multiplicities(const std::vector<std::size_t>& edges) {
    std::vector<std::pair<std::size_t, std::size_t>> groups;
    for (std::size_t e : edges) {
      const std::size_t g = find(e);
      auto it = std::find_if(groups.begin(), groups.end(), [g](const auto& x) { return x.first == g; });
      if (it == groups.end()) groups.push_back({g, 1});
      else ++it->second;
    }
    return groups;
  }
  static std::size_t multiplicity(const std::vector<std::pair<std::size_t, std::size_t>>& groups, std::size_t g) {
    for (const auto& x : groups)
      if (x.first == g) return x.second;
    return 0;
  }
  std::size_t total_of(const std::vector<std::size_t>& edges, const std::vector<std::size_t>& count) {
    std::size_t s = 0;
    for (std::size_t e : edges) s += count[find(e)];
    return s;
  }
  // Raises the side `edges` by at least `deficit`, on its group with the longest intervals.
  void raise(const std::vector<std::size_t>& edges, std::size_t deficit, std::vector<std::size_t>& count,
             const std::vector<bool>& fixed, const std::vector<double>& sum, const std::vector<std::size_t>& members,
             const std::string& reason) {
    const auto groups = group_multiplicities(edges);
    std::size_t best = count.size(), best_m = 0;
    for (const auto& [g, m] : groups)
      if (!fixed[g] && (best == count.size() || sum[g] / members[g] / count[g] > sum[best] / members[best] / count[best])) {
        best = g;
        best_m = m;
      }
    if (best == count.size())
      throw Sweep_error(Error_code::not_sweepable,
                        "interval assignment: the sides of " + reason + " cannot be made to agree (their counts are fixed)");
    count[best] += (deficit + best_m - 1) / best_m;
  }

  std::vector<double> length_;
  std::vector<std::size_t> minimum_;
  std::vector<std::size_t> parent_;
  std::vector<Constraint> constraints_;
  std::string last_reason_;
};

namespace internal {

inline std::vector<std::size_t> side_edges(const Brep_view& view, std::size_t face, const Logical_side& side) {
  std::vector<std::size_t> edges;
  for (const auto& p : side) edges.push_back(view.faces[face].loops[0].coedges[p.coedge].edge);
  return edges;
}

} // namespace internal

// Node counts (intervals) of the edges of `view` for the sweeps `sweeps` (one per solid, which
// may share edges): every edge of a linking face gets a count, other edges 0. `layers` > 0
// fixes each solid's number of layers; otherwise the edges along the sweep are sized by
// `element_size` too. A source cap is meshed structured when four-sided with one loop, else
// unstructured: even loops, at least 4 nodes (6 next to other loops).
inline std::vector<std::size_t> assign_sweep_intervals(const Brep_view& view, const std::vector<Sweep_detection>& sweeps,
                                                       double element_size, int layers = 0) {
  std::vector<double> length(view.edges.size());
  std::vector<std::size_t> minimum(view.edges.size(), 1);
  for (std::size_t e = 0; e < view.edges.size(); ++e) {
    length[e] = std::max(view.edges[e].length, 1e-300);
    // A closed edge (a circle) needs three segments to enclose anything.
    if (view.edges[e].source == view.edges[e].target && !view.edges[e].degenerate) minimum[e] = 3;
  }
  Interval_assignment a(length, minimum);
  for (const auto& d : sweeps) {
    const std::string solid = view.solid_name(d.solid);
    std::vector<std::size_t> first_column;
    for (std::size_t l = 0; l < d.chains.size(); ++l)
      for (const auto& chain : d.chains[l]) {
        std::vector<std::size_t> column_left;
        for (const auto& cf : chain.column) {
          const std::string name = view.face_name(cf.face) + " of " + solid;
          // Opposite sides of as many edges match edge by edge, so that rows of faces beside
          // them (stacked faces) stay level across the face; otherwise their totals match.
          const auto opposite = [&](const Logical_side& x, const Logical_side& y, const std::string& what) {
            const auto ex = internal::side_edges(view, cf.face, x), ey = internal::side_edges(view, cf.face, y);
            if (ex.size() == ey.size() && ex.size() > 1)
              for (std::size_t i = 0; i < ex.size(); ++i) a.equal({ex[i]}, {ey[i]}, name + " (" + what + ", edge by edge)");
            a.equal(ex, ey, name + " (" + what + ")");
          };
          opposite(cf.bottom, cf.top, "its sides along the caps");
          opposite(cf.left, cf.right, "its sides along the sweep");
          const auto left = internal::side_edges(view, cf.face, cf.left);
          column_left.insert(column_left.end(), left.begin(), left.end());
        }
        if (layers > 0) a.total(column_left, std::size_t(layers), "the column over " + view.face_name(chain.column[0].face) + " of " + solid);
        if (first_column.empty()) first_column = column_left;
        else a.equal(first_column, column_left, "the columns of " + solid + " (every column has the solid's layers)");
      }
    const auto& source = view.faces[d.source];
    if (d.source_four_sided && source.loops.size() == 1) {
      std::array<std::vector<std::size_t>, 4> sides;
      for (int k = 0; k < 4; ++k) {
        const std::size_t end = k == 3 ? d.source_loops[0].size() : d.source_corners[k + 1];
        for (std::size_t i = d.source_corners[k]; i < end; ++i)
          sides[k].push_back(source.loops[0].coedges[d.source_loops[0][i].coedge].edge);
        if (k == 3)
          for (std::size_t i = 0; i < d.source_corners[0]; ++i)
            sides[k].push_back(source.loops[0].coedges[d.source_loops[0][i].coedge].edge);
      }
      const std::string name = "the source " + view.face_name(d.source) + " of " + solid + ", meshed structured";
      a.equal(sides[0], sides[2], name);
      a.equal(sides[1], sides[3], name);
    } else {
      for (std::size_t l = 0; l < source.loops.size(); ++l) {
        std::vector<std::size_t> edges;
        for (const auto& c : source.loops[l].coedges) edges.push_back(c.edge);
        const std::string name = (l == 0 ? "the outer loop" : "hole loop " + std::to_string(l)) + " of the source " +
                                 view.face_name(d.source) + " of " + solid;
        a.even(edges, name + " (an all-quad cap needs an even number of boundary edges)");
        a.at_least(edges, source.loops.size() > 1 ? 6 : 4, name);
      }
    }
  }
  return a.solve(element_size);
}

} // namespace Sweep_mesher_3

#endif
