// SPDX-License-Identifier: GPL-3.0-or-later
// Assemblies of sweep volumes meshed into one conforming hex mesh: caps and linking sides
// shared by two volumes are meshed once and carry the same global node ids in both, and an
// interval-matching pass chooses the node counts that shared edges must agree on.
#ifndef SWEEP_MESHER_3_ASSEMBLY_3_H
#define SWEEP_MESHER_3_ASSEMBLY_3_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/Named_parameters.h>
#include <Sweep_mesher_3/Sweep_volume_3.h>
#include <Sweep_mesher_3/boundary_check.h>
#include <Sweep_mesher_3/internal/Volume_sweep.h>
#include <Sweep_mesher_3/quality.h>
#include <Sweep_mesher_3/smoothing.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include <memory>
#include <queue>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Sweep
/// Node counts on edges that must agree (Tam & Armstrong's interval assignment, reduced to its
/// equality constraints): edges joined by match() form a group that gets one count, the count
/// fixed on one of its edges, or its mean length over the element size, made even where a
/// group edge bounds an unstructured all-quad cap, and at least the largest minimum of the
/// group. The assembly case files choose their loops' node counts with it.
class Interval_matching {
public:
  /// Adds the edge `name` of length `length` (the user's units); returns its index.
  /// \throws Sweep_error (`Error_code::invalid_argument`) when the length is not positive and
  /// finite or the name is taken.
  std::size_t add_edge(const std::string& name, double length) {
    if (!(length > 0) || !std::isfinite(length))
      throw Sweep_error(Error_code::invalid_argument,
                        "interval matching: edge '" + name + "' needs a positive finite length");
    if (find(name) != npos)
      throw Sweep_error(Error_code::invalid_argument, "interval matching: edge '" + name + "' is added twice");
    edges_.push_back({name, length});
    links_.emplace_back();
    return edges_.size() - 1;
  }
  /// Fixes the count of `edge` to `count` intervals.
  /// \throws Sweep_error (`Error_code::invalid_argument`) when `count` is 0 or there is no such edge.
  void fix(std::size_t edge, std::size_t count) {
    if (count == 0)
      throw Sweep_error(Error_code::invalid_argument,
                        "interval matching: edge '" + at(edge).name + "' cannot be fixed to 0 intervals");
    at(edge).fixed = count;
  }
  /// `edge` bounds an unstructured all-quad cap: its group's count must be even.
  void require_even(std::size_t edge) { at(edge).even = true; }
  /// `edge` needs at least `count` intervals (at least 1).
  void set_minimum(std::size_t edge, std::size_t count) { at(edge).minimum = std::max<std::size_t>(count, 1); }
  /// Edges a and b must get the same count; `reason` says why (it appears in conflict messages).
  /// \throws Sweep_error (`Error_code::invalid_argument`) when there is no such edge.
  void match(std::size_t a, std::size_t b, const std::string& reason) {
    at(a);
    at(b);
    links_[a].push_back({b, reason});
    links_[b].push_back({a, reason});
  }

  /// What find() returns for a name it does not know.
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();
  /// The index of the edge named `name`, or npos.
  std::size_t find(const std::string& name) const {
    for (std::size_t e = 0; e < edges_.size(); ++e)
      if (edges_[e].name == name) return e;
    return npos;
  }
  /// The index of the edge named `name`.
  /// \throws Sweep_error (`Error_code::invalid_argument`) listing the names when there is none.
  std::size_t edge(const std::string& name) const {
    const std::size_t e = find(name);
    if (e != npos) return e;
    std::string known;
    for (const auto& x : edges_) known += (known.empty() ? "'" : ", '") + x.name + "'";
    throw Sweep_error(Error_code::invalid_argument,
                      "interval matching: no edge is named '" + name + "'; the edges are " + known);
  }
  const std::string& name(std::size_t edge) const { return edges_.at(edge).name; }  ///< the name of `edge`
  std::size_t size() const { return edges_.size(); }  ///< the number of edges

  /// One count per edge, in the order they were added: per group, the count fixed on one of its
  /// edges, or its mean length over `element_size` rounded (made even where required, at least
  /// the group's minimum).
  /// \throws Sweep_error (`Error_code::invalid_argument`) naming the edges and the chain of
  /// constraints between them when two fixed counts disagree, a fixed count is odd in an even
  /// group or below the group's minimum, or a group has no fixed count and `element_size` is
  /// not a positive number.
  std::vector<std::size_t> solve(double element_size) const {
    std::vector<std::size_t> group(edges_.size(), npos), result(edges_.size(), 0);
    for (std::size_t seed = 0; seed < edges_.size(); ++seed) {
      if (group[seed] != npos) continue;
      std::vector<std::size_t> members{seed};
      group[seed] = seed;
      for (std::size_t i = 0; i < members.size(); ++i)
        for (const auto& l : links_[members[i]])
          if (group[l.to] == npos) { group[l.to] = seed; members.push_back(l.to); }

      std::size_t fixed_by = npos, even_by = npos, minimum = 1;
      double length = 0;
      for (std::size_t e : members) {
        const Edge& x = edges_[e];
        length += x.length / double(members.size());
        minimum = std::max(minimum, x.minimum);
        if (x.even && even_by == npos) even_by = e;
        if (x.fixed == 0) continue;
        if (fixed_by == npos) fixed_by = e;
        else if (edges_[fixed_by].fixed != x.fixed)
          throw Sweep_error(Error_code::invalid_argument,
                            "interval matching: edge '" + edges_[fixed_by].name + "' is fixed to " +
                                std::to_string(edges_[fixed_by].fixed) + " intervals and edge '" + x.name +
                                "' to " + std::to_string(x.fixed) + ", but they must agree: " + chain(fixed_by, e));
      }
      std::size_t count = 0;
      if (fixed_by != npos) {
        count = edges_[fixed_by].fixed;
        if (even_by != npos && count % 2 == 1)
          throw Sweep_error(Error_code::invalid_argument,
                            "interval matching: edge '" + edges_[fixed_by].name + "' is fixed to " +
                                std::to_string(count) + " intervals, but edge '" + edges_[even_by].name +
                                "' bounds an unstructured quad cap and needs an even count" +
                                (fixed_by == even_by ? std::string() : ": " + chain(fixed_by, even_by)));
        if (count < minimum)
          throw Sweep_error(Error_code::invalid_argument,
                            "interval matching: edge '" + edges_[fixed_by].name + "' is fixed to " +
                                std::to_string(count) + " intervals, fewer than the " + std::to_string(minimum) +
                                " its group needs");
      } else {
        if (!(element_size > 0) || !std::isfinite(element_size))
          throw Sweep_error(Error_code::invalid_argument,
                            "interval matching: edge '" + edges_[seed].name +
                                "' has no fixed count and the element size is not a positive number");
        const double ideal = length / element_size;
        count = std::max<std::size_t>(minimum, std::size_t(std::lround(ideal)));
        if (even_by != npos && count % 2 == 1)
          count = (double(count) < ideal || count == 1 || count - 1 < minimum) ? count + 1 : count - 1;
      }
      for (std::size_t e : members) result[e] = count;
    }
    return result;
  }

private:
  struct Edge {
    std::string name;
    double length;
    std::size_t fixed = 0;
    bool even = false;
    std::size_t minimum = 1;
  };
  struct Link {
    std::size_t to;
    std::string reason;
  };
  Edge& at(std::size_t e) {
    if (e >= edges_.size())
      throw Sweep_error(Error_code::invalid_argument, "interval matching: no edge " + std::to_string(e));
    return edges_[e];
  }
  // The shortest chain of constraints from a to b, for the message.
  std::string chain(std::size_t a, std::size_t b) const {
    std::vector<std::size_t> from(edges_.size(), npos);
    std::vector<const std::string*> why(edges_.size(), nullptr);
    std::queue<std::size_t> queue;
    queue.push(a);
    from[a] = a;
    while (!queue.empty() && from[b] == npos) {
      const std::size_t e = queue.front();
      queue.pop();
      for (const auto& l : links_[e])
        if (from[l.to] == npos) { from[l.to] = e; why[l.to] = &l.reason; queue.push(l.to); }
    }
    std::vector<std::string> steps;
    for (std::size_t e = b; e != a; e = from[e])
      steps.push_back("'" + edges_[from[e]].name + "' = '" + edges_[e].name + "' (" + *why[e] + ")");
    std::string text;
    for (std::size_t i = steps.size(); i-- > 0;) text += steps[i] + (i ? "; " : "");
    return text;
  }
  std::vector<Edge> edges_;
  std::vector<std::vector<Link>> links_;
};

/// \ingroup PkgSweepMesher3Sweep
/// What the pipeline did to one volume of an assembly.
struct Assembly_volume_statistics {
  std::string name;  ///< the volume's name
  /** @{ */
  /// The volume's hexes and the quads of its source cap.
  std::size_t hexes = 0, cap_quads = 0;
  /** @} */
  int layers = 0;  ///< r, its layers
  std::size_t shared_sides = 0;  ///< linking sides taken from a volume meshed before
  Sweep_statistics statistics;   ///< the volume's steps, as sweep() reports them
};

/// \ingroup PkgSweepMesher3Sweep
/// What Assembly_3::mesh() returns: one conforming hex mesh of every volume, its quality
/// report and boundary test, and what was done to each volume.
/// \tparam Kernel a model of `SweepTraits_3`
template <class Kernel>
struct Assembly_result {
  /// The hexes of every volume, with global node numbers: hex_volume[h], the index of h's volume
  /// in `volumes`; hex_layer[h], its layer in that volume; node_level[v], v's level in the first
  /// volume that placed it. The boundary groups: each cap by its name, each linking side as
  /// "side_<loop>_<loop>" (the assembly loops it runs between; "_<c>" after it for chain c of a
  /// loop of several chains), a group two volumes meet as an interface; volume_names the
  /// volumes' names (solver_name()).
  Hex_mesh<typename Kernel::Point_3> mesh;
  Quality_report report;  ///< left empty with compute_quality(false)
  std::vector<Assembly_volume_statistics> volumes;  ///< per volume, in the order they were added
  /// Interval counts chosen per named edge (filled by callers that run an Interval_matching).
  std::vector<std::pair<std::string, std::size_t>> intervals;
  Boundary_check boundary;  ///< not computed with compute_quality(false)
  bool smoothed_hexes = false;  ///< corrected method: the hexes were smoothed, every volume's boundary fixed
  std::size_t inverted_before_smoothing = 0;  ///< when the hexes were smoothed: the inverted hexes before
  /// When the hexes were smoothed: the minimum scaled Jacobian before.
  double min_scaled_jacobian_before_smoothing = std::numeric_limits<double>::quiet_NaN();
  double seconds_meshing = 0;      ///< Assembly_3::mesh: projections, sides, layers, hexes, smoothing
  double seconds_cap_meshing = 0;  ///< the caps a caller meshed before (filled by the caller)
};

/// \ingroup PkgSweepMesher3Sweep
/// Sweep volumes with shared faces, meshed into one conforming hex mesh. Loops are closed chains
/// of nodes that caps share (a hole of a plate and the rim of the pin in it); caps are quad
/// meshes meshed once, each of their boundary loops bound to an assembly loop; a volume sweeps
/// its source cap onto its target cap. Two volumes whose loop l runs between the same two
/// assembly loops share that linking side. Each volume goes through the pipeline of sweep(),
/// with the same named parameters.
/// \tparam Kernel a model of `SweepTraits_3`
template <class Kernel>
class Assembly_3 {
public:
  using FT = typename Kernel::FT;  ///< the number type
  using Point_2 = typename Kernel::Point_2;  ///< a point in (u,v)
  using Point_3 = typename Kernel::Point_3;  ///< a point in space
  using Mesh = Quad_mesh<Kernel>;  ///< a cap mesh
  using Index = typename Hex_mesh<Point_3>::Index;  ///< a global node index

  /// The binding of a cap's loop to an assembly loop: cap loop node i is assembly loop node i,
  /// or node (n - i) mod n when `reversed` (a hole runs clockwise, the rim of the disk that fills
  /// it counter-clockwise).
  struct Loop_use {
    std::size_t loop;  ///< the assembly loop, as add_loop() numbered it
    bool reversed = false;  ///< whether the cap walks the loop the other way
  };

  /// Adds the loop `name`; returns its index. Its nodes are those of the first cap that binds it.
  std::size_t add_loop(const std::string& name) {
    loops_.push_back({name});
    return loops_.size() - 1;
  }
  /// Adds a cap meshed by the caller: `mesh` (with "v:uv") whose boundary runs through
  /// `uv_loops` (outer loop first, as in Cap_3), each bound to an assembly loop by `uses`;
  /// returns its index.
  /// \throws Sweep_error when `uses` is empty, names a loop that does not exist, or does not
  /// have one binding per loop, or the mesh is not all quads.
  std::size_t add_cap(const std::string& name, Mesh mesh, std::vector<std::vector<Point_2>> uv_loops,
                      std::vector<Loop_use> uses) {
    check_uses(name, uses);
    if (uses.size() != uv_loops.size())
      throw Sweep_error(Error_code::invalid_argument, "assembly: cap '" + name + "' has " +
                                                          std::to_string(uv_loops.size()) + " loops but " +
                                                          std::to_string(uses.size()) + " loop bindings");
    check_all_quads<Kernel>(mesh, "assembly: cap '" + name + "'");
    caps_.push_back({name, std::make_shared<const Mesh>(std::move(mesh)), std::move(uv_loops), std::move(uses)});
    return caps_.size() - 1;
  }
  /// Adds a cap meshed by projection (step 2) from the first volume that has it as target, its
  /// loops bound by `uses`; returns its index.
  /// \throws Sweep_error when `uses` is empty or names a loop that does not exist.
  std::size_t add_cap(const std::string& name, std::vector<Loop_use> uses) {
    check_uses(name, uses);
    caps_.push_back({name, nullptr, {}, std::move(uses)});
    return caps_.size() - 1;
  }
  /// Adds the volume `name`, `volume` swept from the cap `source_cap` to the cap `target_cap`
  /// (loop l of the volume's caps is loop l of those caps); returns its index. Volumes are meshed
  /// in the order they are added, so a volume whose source cap is projected comes after the one
  /// that projects it.
  /// \throws Sweep_error when the caps do not exist or are the same.
  std::size_t add_volume(const std::string& name, Sweep_volume_3<Kernel> volume, std::size_t source_cap,
                         std::size_t target_cap) {
    if (source_cap >= caps_.size() || target_cap >= caps_.size() || source_cap == target_cap)
      throw Sweep_error(Error_code::invalid_argument, "assembly: volume '" + name +
                                                          "' needs two different caps of the assembly");
    volumes_.push_back({name, std::move(volume), source_cap, target_cap});
    return volumes_.size() - 1;
  }

  const std::string& loop_name(std::size_t l) const { return loops_.at(l).name; }  ///< the name of loop `l`
  const std::string& cap_name(std::size_t c) const { return caps_.at(c).name; }  ///< the name of cap `c`
  std::size_t number_of_volumes() const { return volumes_.size(); }  ///< the volumes added

  /// One Hex_mesh with global node numbers: each volume through the pipeline of sweep(), its
  /// caps and the sides it shares with a volume meshed before held as they are; with the
  /// corrected method, the hexes smoothed where needed with every volume's boundary fixed, so
  /// that shared interfaces stay conforming. The named parameters are those of sweep(), with the
  /// same meaning and defaults.
  ///
  /// \param np an optional sequence of named parameters among the ones listed below
  ///
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{method}
  ///     \cgalParamDescription{the published method alone, or with our corrections}
  ///     \cgalParamType{`Sweep_method`}
  ///     \cgalParamDefault{`Sweep_method::corrected`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{cap_projection}
  ///     \cgalParamDescription{step 2: how the projected caps' interior nodes are placed}
  ///     \cgalParamType{`Cap_projection`}
  ///     \cgalParamDefault{`Cap_projection::least_squares_uv`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{edge_nodes}
  ///     \cgalParamDescription{step 3: the nodes of the linking sides' edges along the sweep}
  ///     \cgalParamType{`Edge_nodes`}
  ///     \cgalParamDefault{`Edge_nodes::follow`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{layer_fit}
  ///     \cgalParamDescription{step 4: the levels' least-squares fit}
  ///     \cgalParamType{`Layer_fit`}
  ///     \cgalParamDefault{`Layer_fit::centred`; `Layer_fit::knupp` with `Sweep_method::paper`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{blend_weight}
  ///     \cgalParamDescription{step 4: the weight of eq. (26)}
  ///     \cgalParamType{`Blend_weight`}
  ///     \cgalParamDefault{`Blend_weight::level_ratio`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{threads}
  ///     \cgalParamDescription{threads for the levels of each volume (exact kernels use one)}
  ///     \cgalParamType{an integer >= 0}
  ///     \cgalParamDefault{`0`: every core}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{compute_quality}
  ///     \cgalParamDescription{whether to compute the quality report, the boundary test and the
  ///       linking sides' statistics}
  ///     \cgalParamType{`bool`}
  ///     \cgalParamDefault{`true`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{progress}
  ///     \cgalParamDescription{told the name of each step of each volume as it starts, and the
  ///       levels' progress}
  ///     \cgalParamType{a callable `void(const std::string& step, double fraction)`}
  ///     \cgalParamDefault{none}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{cap_smoothing_threshold}
  ///     \cgalParamDescription{corrected method: a projected cap is smoothed when a quad folds in
  ///       (u,v) or its scaled Jacobian is below this}
  ///     \cgalParamType{a number}
  ///     \cgalParamDefault{`0.3`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{hex_smoothing_threshold}
  ///     \cgalParamDescription{corrected method: the hexes are smoothed, every volume's boundary
  ///       fixed, when one is inverted or its scaled Jacobian is below this}
  ///     \cgalParamType{a number}
  ///     \cgalParamDefault{`0.2`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{newton_tolerance}
  ///     \cgalParamDescription{`Cap_projection::closest_point`: the relative step at which the
  ///       search stops}
  ///     \cgalParamType{a number > 0}
  ///     \cgalParamDefault{`1e-12`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{newton_max_iterations}
  ///     \cgalParamDescription{`Cap_projection::closest_point`: the iteration limit}
  ///     \cgalParamType{an integer >= 1}
  ///     \cgalParamDefault{`50`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{sparse_linear_solver}
  ///     \cgalParamDescription{the sparse solver of the residual correction's harmonic extension}
  ///     \cgalParamType{a model of `SparseLinearAlgebraWithFactorTraits_d`}
  ///     \cgalParamDefault{`Default_sparse_solver`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{geom_traits}
  ///     \cgalParamDescription{the traits object}
  ///     \cgalParamType{`Kernel`}
  ///     \cgalParamDefault{`Kernel()`}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  /// \throws Sweep_error naming the volume, cap or loop: no volume, a cap no volume uses, a
  /// source cap that has no mesh yet, caps whose loops do not fit their bindings or the volume's
  /// loops, a target cap without the source cap's connectivity, shared sides swept the other
  /// way round or with other layer counts, and everything sweep() throws for a volume.
  template <class NamedParameters = No_parameters>
  Assembly_result<Kernel> mesh(const NamedParameters& np = {}) const {
    check_sweep_traits_3<Kernel>();
    using Solver = typename internal::Parameter_type<internal_np::sparse_linear_solver_t, NamedParameters,
                                                     Default_sparse_solver>::type;
    return mesh_with<Solver>(internal::sweep_settings(np), internal::get_parameter<internal_np::geom_traits_t>(np, Kernel()),
                             internal::get_parameter<internal_np::sparse_linear_solver_t>(np, Solver()));
  }

  /// mesh() with its options read: what a compiled library instantiates once per kernel. Not
  /// for users: call mesh().
  template <class SolverTraits>
  Assembly_result<Kernel> mesh_with(const internal::Sweep_settings& settings, const Kernel& traits,
                                    const SolverTraits& solver) const;

private:
  struct Loop { std::string name; };
  struct Cap {
    std::string name;
    std::shared_ptr<const Mesh> mesh;  // null: projected
    std::vector<std::vector<Point_2>> uv_loops;
    std::vector<Loop_use> uses;
  };
  struct Volume {
    std::string name;
    Sweep_volume_3<Kernel> volume;
    std::size_t source, target;
  };
  void check_uses(const std::string& cap, const std::vector<Loop_use>& uses) const {
    if (uses.empty()) throw Sweep_error(Error_code::invalid_argument, "assembly: cap '" + cap + "' has no loop");
    for (const auto& u : uses)
      if (u.loop >= loops_.size())
        throw Sweep_error(Error_code::invalid_argument,
                          "assembly: cap '" + cap + "' refers to loop " + std::to_string(u.loop) +
                              ", the assembly has " + std::to_string(loops_.size()));
  }
  std::vector<Loop> loops_;
  std::vector<Cap> caps_;
  std::vector<Volume> volumes_;
};

template <class Kernel>
template <class SolverTraits>
Assembly_result<Kernel> Assembly_3<Kernel>::mesh_with(const internal::Sweep_settings& settings, const Kernel& traits,
                                                      const SolverTraits& solver) const {
  using Vertex = typename Mesh::Vertex_index;
  constexpr Index none = std::numeric_limits<Index>::max();
  const auto start = std::chrono::steady_clock::now();
  const auto fail = [](Error_code code, const std::string& m) { throw Sweep_error(code, "assembly: " + m); };
  if (volumes_.empty()) fail(Error_code::invalid_argument, "no volume");
  {
    std::vector<bool> used(caps_.size(), false);
    for (const auto& v : volumes_) used[v.source] = used[v.target] = true;
    for (std::size_t c = 0; c < caps_.size(); ++c)
      if (!used[c]) fail(Error_code::invalid_argument, "cap '" + caps_[c].name + "' is used by no volume");
  }

  Assembly_result<Kernel> result;
  auto& points = result.mesh.points;
  std::vector<std::int32_t> level;  // -1 until a volume places the node
  const auto new_node = [&](const Point_3& p, std::int32_t k) {
    if (points.size() >= std::size_t(none)) fail(Error_code::invalid_argument, "more than 2^32 - 1 nodes");
    points.push_back(p);
    level.push_back(k);
    return Index(points.size() - 1);
  };

  // Loops: node ids and points fixed by the first cap that binds them.
  std::vector<std::vector<Index>> loop_ids(loops_.size());
  std::vector<std::string> loop_owner(loops_.size());
  struct Cap_nodes {
    std::shared_ptr<const Mesh> mesh;
    std::vector<std::vector<Point_2>> uv_loops;
    std::vector<std::vector<Vertex>> matched;  // boundary vertices of each loop, in loop order
    std::vector<Index> node;                   // global id per vertex index
  };
  std::vector<Cap_nodes> caps(caps_.size());
  const auto entity = [](std::size_t i, std::size_t n, bool reversed) { return reversed ? (n - i) % n : i; };
  const auto bind_cap = [&](std::size_t c) {
    const Cap& cap = caps_[c];
    Cap_nodes& out = caps[c];
    const Mesh& m = *out.mesh;
    out.matched = match_boundary_loops<Kernel>(m, out.uv_loops);
    if (out.matched.size() != cap.uses.size())
      fail(Error_code::loop_mismatch, "cap '" + cap.name + "' has " + std::to_string(out.matched.size()) +
                                          " loops but " + std::to_string(cap.uses.size()) + " loop bindings");
    out.node.assign(vertex_index_bound<Kernel>(m), none);
    for (std::size_t l = 0; l < out.matched.size(); ++l) {
      const auto& seq = out.matched[l];
      const Loop_use& use = cap.uses[l];
      auto& ids = loop_ids[use.loop];
      const std::size_t n = seq.size();
      const std::string where = "cap '" + cap.name + "', loop " + std::to_string(l) + " (bound to loop '" +
                                loops_[use.loop].name + "')";
      if (ids.empty()) {
        ids.assign(n, none);
        for (std::size_t i = 0; i < n; ++i) ids[entity(i, n, use.reversed)] = new_node(m.point(seq[i]), -1);
        loop_owner[use.loop] = cap.name;
      } else {
        if (ids.size() != n)
          fail(Error_code::loop_mismatch, where + " has " + std::to_string(n) + " nodes, but cap '" +
                                              loop_owner[use.loop] + "' gave that loop " +
                                              std::to_string(ids.size()));
        // A binding check, not a merge: the nodes are the loop's whatever this cap computed.
        double extent = 1;
        for (Index id : ids)
          for (int a = 0; a < 3; ++a) extent = std::max(extent, std::abs(CGAL::to_double(points[id][a])));
        for (std::size_t i = 0; i < n; ++i) {
          const Point_3& p = m.point(seq[i]);
          const Point_3& q = points[ids[entity(i, n, use.reversed)]];
          double d = 0;
          for (int a = 0; a < 3; ++a) d = std::max(d, std::abs(CGAL::to_double(p[a]) - CGAL::to_double(q[a])));
          if (d > 1e-6 * extent)
            fail(Error_code::loop_mismatch,
                 where + ", node " + std::to_string(i) + " lies " + std::to_string(d) + " away from that loop's node " +
                     std::to_string(entity(i, n, use.reversed)) + " placed by cap '" + loop_owner[use.loop] +
                     "': the binding has the wrong loop, start or direction");
        }
      }
      for (std::size_t i = 0; i < n; ++i) out.node[std::size_t(seq[i])] = ids[entity(i, n, use.reversed)];
    }
    for (Vertex v : m.vertices())
      if (out.node[std::size_t(v)] == none) out.node[std::size_t(v)] = new_node(m.point(v), -1);
  };
  for (std::size_t c = 0; c < caps_.size(); ++c)
    if (caps_[c].mesh) {
      caps[c].mesh = caps_[c].mesh;
      caps[c].uv_loops = caps_[c].uv_loops;
      bind_cap(c);
    }

  // Linking sides, keyed by (source loop, target loop): rows 1..r-1 in assembly-loop order.
  struct Side {
    std::size_t volume;
    int layers;
    std::vector<Index> ids;  // (k - 1) n + j
  };
  std::map<std::pair<std::size_t, std::size_t>, Side> sides;
  std::vector<bool> on_a_volume_boundary;  // per global node: kept by the hex smoothing
  // The boundary groups: a cap by its name, a linking side by its two loops' names; one that
  // a second volume meets again is an interface, its faces those of the first volume's hexes.
  auto& groups = result.mesh.boundary_groups;
  std::map<std::tuple<std::size_t, std::size_t, std::size_t>, std::size_t> group_of;  // (kind, a, b, chain) below
  const auto add_group = [&](std::tuple<std::size_t, std::size_t, std::size_t> key, const std::string& name,
                             Boundary_group::Kind kind, std::vector<Hex_face> faces) {
    const auto found = group_of.find(key);
    if (found != group_of.end()) {
      groups[found->second].kind = Boundary_group::Kind::interface;
      return;
    }
    group_of.emplace(key, groups.size());
    groups.push_back({solver_name(name), kind, std::move(faces)});
  };
  constexpr std::size_t cap_key = std::numeric_limits<std::size_t>::max();

  for (std::size_t vi = 0; vi < volumes_.size(); ++vi) {
    const Volume& vol = volumes_[vi];
    const Sweep_volume_3<Kernel>& volume = vol.volume;
    const std::string name = "volume '" + vol.name + "'";
    Cap_nodes& S = caps[vol.source];
    Cap_nodes& T = caps[vol.target];
    if (!S.mesh)
      fail(Error_code::invalid_argument, name + ": its source cap '" + caps_[vol.source].name +
                                             "' has no mesh yet; add the volume that projects onto it first");
    const Mesh& source = *S.mesh;
    internal::Volume_sweep<Kernel, SolverTraits> pipeline(volume, source, settings, traits, solver);
    if (!T.mesh) {
      pipeline.project_target_cap();
      T.mesh = std::make_shared<const Mesh>(pipeline.target_mesh());
      T.uv_loops = volume.target.loops;
      bind_cap(vol.target);
    } else {
      pipeline.use_target_cap(*T.mesh, "assembly: " + name + ": its target cap '" + caps_[vol.target].name +
                                           "' does not have the connectivity of its source cap '" +
                                           caps_[vol.source].name + "'");
    }
    const Mesh& target = *T.mesh;
    const auto& source_seq = pipeline.matched_loops();
    const auto target_seq = match_boundary_loops<Kernel>(target, volume.target.loops);
    for (std::size_t l = 0; l < source_seq.size(); ++l) {
      if (l >= S.matched.size() || source_seq[l] != S.matched[l] || l >= T.matched.size() ||
          target_seq[l] != T.matched[l])
        fail(Error_code::loop_mismatch, name + ": its loop " + std::to_string(l) +
                                            " is not loop " + std::to_string(l) + " of its caps '" +
                                            caps_[vol.source].name + "' and '" + caps_[vol.target].name + "'");
      if (source_seq[l] != target_seq[l])
        fail(Error_code::loop_mismatch, name + ", loop " + std::to_string(l) +
                                            ": the target loop's nodes are not the images of the source loop's");
    }
    if (S.matched.size() != source_seq.size() || T.matched.size() != source_seq.size())
      fail(Error_code::loop_mismatch, name + " has " + std::to_string(source_seq.size()) +
                                          " loops, its caps a different number");

    // The caps' nodes are the assembly's: loops bound to a loop placed before keep its points.
    const std::size_t n = pipeline.number_of_nodes();
    for (std::size_t c = 0; c < n; ++c) {
      const std::size_t v = std::size_t(pipeline.vertex(c));
      pipeline.source_nodes()[c] = points[S.node[v]];
      pipeline.target_nodes()[c] = points[T.node[v]];
    }

    Assembly_volume_statistics stats;
    stats.name = vol.name;
    stats.cap_quads = source.number_of_faces();
    if (pipeline.closed() || internal::caps_coincide(pipeline.source_nodes(), pipeline.target_nodes()))
      internal::refuse_closed_sweep("Assembly_3, " + name);
    pipeline.mesh_linking_sides();
    auto& level_loops = pipeline.level_loops();
    const int r = volume.levels.layers();
    stats.layers = r;

    // Shared sides replace this volume's rows; new sides take them.
    const std::size_t slots = level_loops.points[0].size();
    std::vector<const Side*> slot_side(slots, nullptr);
    std::vector<std::size_t> slot_column(slots, 0), slot_loop_size(slots, 0);
    std::size_t offset = 0;
    for (std::size_t l = 0; l < source_seq.size(); ++l) {
      const Loop_use& su = caps_[vol.source].uses[l];
      const Loop_use& tu = caps_[vol.target].uses[l];
      const std::size_t m = source_seq[l].size();
      const std::string side_name = "the side between loops '" + loops_[su.loop].name + "' and '" +
                                    loops_[tu.loop].name + "'";
      if (su.reversed != tu.reversed)
        fail(Error_code::loop_mismatch, name + ", loop " + std::to_string(l) + ": its caps bind " +
                                            side_name + " in opposite directions");
      const auto key = std::make_pair(su.loop, tu.loop);
      if (sides.count(std::make_pair(tu.loop, su.loop)))
        fail(Error_code::invalid_argument, name + " sweeps " + side_name + " the other way round from volume '" +
                                               volumes_[sides.at(std::make_pair(tu.loop, su.loop)).volume].name +
                                               "'; shared sides must be swept in one direction");
      auto found = sides.find(key);
      if (found != sides.end()) {
        const Side& side = found->second;
        if (side.layers != r)
          fail(Error_code::loop_mismatch, name + " has " + std::to_string(r) + " layers, but " + side_name +
                                              " that it shares with volume '" + volumes_[side.volume].name +
                                              "' has " + std::to_string(side.layers));
        for (int k = 1; k < r; ++k)
          for (std::size_t i = 0; i < m; ++i)
            level_loops.points[k][offset + i] = points[side.ids[std::size_t(k - 1) * m + entity(i, m, su.reversed)]];
        ++stats.shared_sides;
      } else {
        Side side{vi, r, std::vector<Index>(std::size_t(std::max(r - 1, 0)) * m)};
        for (int k = 1; k < r; ++k)
          for (std::size_t j = 0; j < m; ++j)
            side.ids[std::size_t(k - 1) * m + j] = new_node(level_loops.points[k][offset + entity(j, m, su.reversed)], k);
        found = sides.emplace(key, std::move(side)).first;
      }
      for (std::size_t i = 0; i < m; ++i) {
        slot_side[offset + i] = &found->second;
        slot_column[offset + i] = entity(i, m, su.reversed);
        slot_loop_size[offset + i] = m;
      }
      offset += m;
    }

    Bulk_vector<Point_3> local;
    pipeline.generate_levels(local);

    // Global id of local node (k, c).
    const auto& loop_slot = pipeline.loop_slot();
    std::vector<Index> global(std::size_t(r + 1) * n);
    for (std::size_t c = 0; c < n; ++c) {
      const std::size_t v = std::size_t(pipeline.vertex(c));
      global[c] = S.node[v];
      global[std::size_t(r) * n + c] = T.node[v];
      if (level[S.node[v]] < 0) level[S.node[v]] = 0;
      if (level[T.node[v]] < 0) level[T.node[v]] = r;
    }
    for (int k = 1; k < r; ++k)
      for (std::size_t c = 0; c < n; ++c) {
        const std::size_t slot = loop_slot[c];
        global[std::size_t(k) * n + c] =
            slot != not_on_a_loop
                ? slot_side[slot]->ids[std::size_t(k - 1) * slot_loop_size[slot] + slot_column[slot]]
                : new_node(local[std::size_t(k) * n + c], k);
      }

    // Hexes as sweep() makes them, renumbered.
    const auto hexes_start = std::chrono::steady_clock::now();
    pipeline.orient_quads(local);
    auto& mesh = result.mesh;
    const std::size_t first_hex = mesh.hexes.size();
    for (int k = 0; k < r; ++k) {
      const Index* below = global.data() + std::size_t(k) * n;
      const Index* above = below + n;
      for (const auto& q : pipeline.quads()) {
        mesh.hexes.push_back({below[q[0]], below[q[1]], below[q[2]], below[q[3]],
                              above[q[0]], above[q[1]], above[q[2]], above[q[3]]});
        mesh.hex_layer.push_back(k);
        mesh.hex_volume.push_back(std::int32_t(vi));
      }
    }
    on_a_volume_boundary.resize(points.size(), false);
    auto volume_groups = pipeline.boundary_groups();
    for (auto& group : volume_groups)
      for (Hex_face& f : group.faces) {
        f.hex += std::uint32_t(first_hex);
        for (int i : outward_hex_faces[f.face]) on_a_volume_boundary[mesh.hexes[f.hex][std::size_t(i)]] = true;
      }
    add_group({cap_key, vol.source, 0}, caps_[vol.source].name, Boundary_group::Kind::source_cap,
              std::move(volume_groups[0].faces));
    add_group({cap_key, vol.target, 0}, caps_[vol.target].name, Boundary_group::Kind::target_cap,
              std::move(volume_groups[1].faces));
    for (std::size_t l = 0, g = 2; l < volume.chain_starts.size(); ++l) {
      const std::size_t a = caps_[vol.source].uses[l].loop, b = caps_[vol.target].uses[l].loop;
      const std::size_t chains = volume.chain_starts[l].size();
      for (std::size_t c = 0; c < chains; ++c, ++g)
        add_group({a, b, c}, "side_" + loops_[a].name + "_" + loops_[b].name + (chains > 1 ? "_" + std::to_string(c) : ""),
                  Boundary_group::Kind::linking_side, std::move(volume_groups[g].faces));
    }
    result.mesh.volume_names.push_back(solver_name(vol.name));
    pipeline.statistics().seconds_hexes = internal::seconds_since(hexes_start);
    if (settings.compute_quality) {
      pipeline.measure_linking_sides();
      pipeline.measure_cap_deviation();
    }
    stats.hexes = std::size_t(r) * pipeline.quads().size();
    stats.statistics = pipeline.statistics();
    result.volumes.push_back(stats);
  }

  result.mesh.node_level.resize(level.size());
  for (std::size_t v = 0; v < level.size(); ++v) result.mesh.node_level[v] = std::max(level[v], 0);
  result.seconds_meshing = internal::seconds_since(start);
  if (settings.compute_quality) {
    settings.tell("quality");
    result.report = quality_report<Kernel>(result.mesh, parameters::geom_traits(traits));
    result.boundary = check_boundary(result.mesh);
  }
  if (settings.corrected()) {
    bool needed = false;
    if (settings.compute_quality) {
      needed = result.report.inverted > 0 || result.report.min_scaled_jacobian < settings.hex_smoothing_threshold;
    } else {
      for (const auto& h : result.mesh.hexes) {
        std::array<Point_3, 8> p;
        for (int i = 0; i < 8; ++i) p[std::size_t(i)] = points[h[std::size_t(i)]];
        if (Sweep_mesher_3::hex_scaled_jacobian(p) < settings.hex_smoothing_threshold) { needed = true; break; }
      }
    }
    if (needed) {
      settings.tell("hex smoothing");
      const auto smoothing_start = std::chrono::steady_clock::now();
      const Quality_report before =
          settings.compute_quality ? result.report : quality_report<Kernel>(result.mesh, parameters::geom_traits(traits));
      auto smoothing = smooth_hex_mesh<Kernel>(result.mesh, on_a_volume_boundary, before, parameters::geom_traits(traits));
      result.smoothed_hexes = true;
      result.inverted_before_smoothing = before.inverted;
      result.min_scaled_jacobian_before_smoothing = before.min_scaled_jacobian;
      if (settings.compute_quality) result.report = std::move(smoothing.after);
      result.seconds_meshing += internal::seconds_since(smoothing_start);
    }
  }
  if (settings.compute_quality) result.report.seconds = result.seconds_meshing;
  return result;
}

} // namespace Sweep_mesher_3

#endif
