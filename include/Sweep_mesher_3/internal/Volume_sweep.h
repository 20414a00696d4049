// SPDX-License-Identifier: GPL-3.0-or-later
// The per-volume pipeline: the paper's steps 2-5 for one sweep volume, with the stages as
// members and what they share computed once (the loop correspondence, the node numbering, the
// affine map psi0 of the (u,v) loops, the residual correction's factorization, each level's
// maps). sweep(), Assembly_3 and the solid front-ends all run this class.
#ifndef SWEEP_MESHER_3_INTERNAL_VOLUME_SWEEP_H
#define SWEEP_MESHER_3_INTERNAL_VOLUME_SWEEP_H

#include <Sweep_mesher_3/Hex_mesh.h>
#include <Sweep_mesher_3/Named_parameters.h>
#include <Sweep_mesher_3/Sweep_statistics.h>
#include <Sweep_mesher_3/Sweep_traits_3.h>
#include <Sweep_mesher_3/Sweep_volume_3.h>
#include <Sweep_mesher_3/boundary_check.h>
#include <Sweep_mesher_3/generate_layers.h>
#include <Sweep_mesher_3/internal/side_fidelity.h>
#include <Sweep_mesher_3/mesh_linking_sides.h>
#include <Sweep_mesher_3/project_cap_mesh.h>
#include <Sweep_mesher_3/quality.h>
#include <Sweep_mesher_3/residual_correction.h>
#include <Sweep_mesher_3/smoothing.h>
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {
namespace internal {

/// The options of a sweep, read once from the named parameters and checked.
struct Sweep_settings {
  Sweep_method method = Sweep_method::corrected;
  Cap_projection cap_projection = Cap_projection::least_squares_uv;
  Edge_nodes edge_nodes = Edge_nodes::follow;
  Layer_fit layer_fit = Layer_fit::centred;
  Blend_weight blend_weight = Blend_weight::level_ratio;
  bool compute_quality = true;
  unsigned threads = 0;
  double cap_smoothing_threshold = 0.3, hex_smoothing_threshold = 0.2;
  double newton_tolerance = 1e-12;
  int newton_max_iterations = 50;
  Progress_callback progress;

  bool corrected() const { return method == Sweep_method::corrected; }
  void tell(const char* step, double fraction = 0.0) const {
    if (progress) progress(step, fraction);
  }
};

template <class NamedParameters>
Sweep_settings sweep_settings(const NamedParameters& np) {
  Sweep_settings s;
  s.method = get_parameter<internal_np::method_t>(np, s.method);
  // The published method fits in Knupp's co-ordinates; ours by the centred fit, exact for
  // every affine image of non-planar loops (a revolve's, for one).
  s.layer_fit = get_parameter<internal_np::layer_fit_t>(np, s.corrected() ? Layer_fit::centred : Layer_fit::knupp);
  s.cap_projection = get_parameter<internal_np::cap_projection_t>(np, s.cap_projection);
  s.edge_nodes = get_parameter<internal_np::edge_nodes_t>(np, s.edge_nodes);
  s.blend_weight = get_parameter<internal_np::blend_weight_t>(np, s.blend_weight);
  s.compute_quality = get_parameter<internal_np::compute_quality_t>(np, s.compute_quality);
  s.threads = get_parameter<internal_np::threads_t>(np, s.threads);
  s.cap_smoothing_threshold = get_parameter<internal_np::cap_smoothing_threshold_t>(np, s.cap_smoothing_threshold);
  s.hex_smoothing_threshold = get_parameter<internal_np::hex_smoothing_threshold_t>(np, s.hex_smoothing_threshold);
  s.newton_tolerance = get_parameter<internal_np::newton_tolerance_t>(np, s.newton_tolerance);
  s.newton_max_iterations = get_parameter<internal_np::newton_max_iterations_t>(np, s.newton_max_iterations);
  s.progress = get_parameter<internal_np::progress_t>(np, Progress_callback());
  if (!(s.newton_tolerance > 0) || s.newton_max_iterations < 1)
    throw Sweep_error(Error_code::invalid_argument,
                      "sweep: newton_tolerance must be > 0 and newton_max_iterations >= 1");
  return s;
}

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The pipeline of one volume. Nodes are numbered by their position among the source mesh's
/// vertices (node c of level k is k n + c in a local hex mesh); loop slots by the concatenation
/// of the matched loops. The stages run in the order of their declaration; a front-end may
/// replace the cap nodes (global positions) and the rows of shared linking sides in between.
template <class GeomTraits, class SolverTraits = Default_sparse_solver>
class Volume_sweep {
public:
  using FT = typename GeomTraits::FT;
  using Point_2 = typename GeomTraits::Point_2;
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_2 = typename GeomTraits::Vector_2;
  using Vector_3 = typename GeomTraits::Vector_3;
  using Mesh = Quad_mesh<GeomTraits>;
  using Vertex = typename Mesh::Vertex_index;
  using Quad = std::array<std::uint32_t, 4>;

  /// A side of a cap quad on the cap's border, with the loop and the chain (linking side) it
  /// lies on: the hex face 2 + side over it is a linking-side face in every layer.
  struct Border_side {
    std::uint32_t quad;
    std::uint8_t side;
    std::uint32_t loop, chain;
  };

  Volume_sweep(const Sweep_volume_3<GeomTraits>& volume, const Mesh& source_mesh, const Sweep_settings& settings,
               const GeomTraits& traits = GeomTraits(), const SolverTraits& solver = SolverTraits())
    : volume_(volume), source_(source_mesh), settings_(settings), traits_(traits)
  {
    check_loop_correspondence<GeomTraits>(volume.source.loops, volume.target.loops);
    check_all_quads<GeomTraits>(source_mesh, "the source cap mesh");
    check_surface_does_not_fold<GeomTraits>(source_mesh, volume.source.surface, "source");
    matched_ = match_boundary_loops<GeomTraits>(source_mesh, volume.source.loops);
    node_of_.assign(vertex_index_bound<GeomTraits>(source_mesh), 0);
    for (Vertex v : source_mesh.vertices()) {
      node_of_[std::size_t(v)] = vertex_of_.size();
      vertex_of_.push_back(v);
      source_nodes_.push_back(source_mesh.point(v));
    }
    loop_slot_.assign(vertex_of_.size(), not_on_a_loop);
    std::size_t slot = 0;
    for (const auto& loop : matched_)
      for (Vertex v : loop) loop_slot_[node(v)] = slot++;
    psi0_ = fit_affine_map_2<GeomTraits>(concatenated<GeomTraits>(volume.source.loops),
                                         concatenated<GeomTraits>(volume.target.loops));
    source_orientation_ = uv_orientation<GeomTraits>(source_mesh);
    if (settings.corrected()) correction_.emplace(source_mesh, matched_, solver);
    const int r = volume.levels.layers();
    if (std::size_t(r + 1) * vertex_of_.size() > std::numeric_limits<std::uint32_t>::max())
      throw Sweep_error(Error_code::invalid_argument, "the sweep would have more than 2^32 nodes");
  }

  std::size_t number_of_nodes() const { return vertex_of_.size(); }
  int layers() const { return volume_.levels.layers(); }
  /// Whether the sweep is closed (known after step 3): its levels are 0..r-1, layer r - 1
  /// ending on level 0.
  bool closed() const { return closed_; }
  /// The levels that have nodes of their own: r + 1, or r when closed.
  int stored_levels() const { return closed_ ? layers() : layers() + 1; }
  std::size_t node(Vertex v) const { return node_of_[std::size_t(v)]; }
  Vertex vertex(std::size_t node) const { return vertex_of_[node]; }
  const std::vector<std::vector<Vertex>>& matched_loops() const { return matched_; }
  const std::vector<std::size_t>& loop_slot() const { return loop_slot_; }
  const Sweep_settings& settings() const { return settings_; }
  const Sweep_statistics& statistics() const { return statistics_; }
  Sweep_statistics& statistics() { return statistics_; }

  /// The cap nodes, per node: the source mesh's points, and the target mesh's once step 2 ran.
  /// A front-end that holds the nodes' global positions may overwrite them before step 3.
  std::vector<Point_3>& source_nodes() { return source_nodes_; }
  std::vector<Point_3>& target_nodes() { return target_nodes_; }
  const std::vector<Point_3>& source_nodes() const { return source_nodes_; }
  const std::vector<Point_3>& target_nodes() const { return target_nodes_; }

  /// Step 2: the target cap by eq. (15), or the closest-point baseline; with the corrected
  /// method, psi0's misfit at the loops carried into the interior, then smoothing in (u,v) of
  /// a folded or poor cap towards the shapes of the source quads under psi0.
  void project_target_cap() {
    settings_.tell("target cap");
    const auto start = std::chrono::steady_clock::now();
    target_ = project_cap_mesh<GeomTraits>(source_, matched_, psi0_, volume_.target.loops, volume_.target.surface,
                                           settings_.cap_projection, settings_.newton_tolerance,
                                           settings_.newton_max_iterations);
    take_target_nodes();
    if (caps_coincide(source_nodes_, target_nodes_)) {
      close_ring();
      statistics_.seconds_target = seconds_since(start);
      return;
    }
    if (settings_.corrected()) statistics_.cap_residual = correct_cap_uv();
    statistics_.folded_target_quads_before = count_folded_quads_uv<GeomTraits>(*target_, source_orientation_, traits_);
    double worst = 1;
    for (auto f : target_->faces()) worst = std::min(worst, quad_quality(face_points(*target_, f)).scaled_jacobian);
    statistics_.folded_target_quads = statistics_.folded_target_quads_before;
    if (settings_.corrected() &&
        (statistics_.folded_target_quads_before > 0 || worst < settings_.cap_smoothing_threshold)) {
      smooth_cap_mesh<GeomTraits>(*target_, volume_.target.surface, border_vertices<GeomTraits>(*target_),
                                  parameters::reference_uv(affine_image_uv()));
      statistics_.smoothed_target_cap = true;
      statistics_.folded_target_quads = count_folded_quads_uv<GeomTraits>(*target_, source_orientation_, traits_);
    }
    take_target_nodes();
    statistics_.seconds_target = seconds_since(start);
  }

  /// Step 2 done before: `target` (a cap an assembly meshed once) must have the source mesh's
  /// connectivity, vertex v of one the image of vertex v of the other; `failure` is the
  /// message when it does not.
  void use_target_cap(const Mesh& target, const std::string& failure) {
    bool same = source_.number_of_vertices() == target.number_of_vertices() &&
                source_.number_of_faces() == target.number_of_faces() &&
                vertex_index_bound<GeomTraits>(source_) == vertex_index_bound<GeomTraits>(target);
    for (auto f = source_.faces().begin(); same && f != source_.faces().end(); ++f) {
      if (!target.has_valid_index(*f) || target.is_removed(*f)) { same = false; break; }
      auto a = source_.halfedge(*f), b = target.halfedge(*f);
      for (int i = 0; i < 4 && same; ++i, a = source_.next(a), b = target.next(b)) same = source_.target(a) == target.target(b);
    }
    if (!same) throw Sweep_error(Error_code::invalid_mesh, failure);
    target_ = target;
    statistics_.folded_target_quads_before = statistics_.folded_target_quads =
        count_folded_quads_uv<GeomTraits>(*target_, source_orientation_, traits_);
    take_target_nodes();
  }

  const Mesh& target_mesh() const { return *target_; }

  /// Step 3: the linking sides' structured meshes, whose rows are the level loops.
  void mesh_linking_sides() {
    settings_.tell("linking sides");
    const auto start = std::chrono::steady_clock::now();
    std::vector<Point_3> source_loop(loop_slots()), target_loop(loop_slots());
    for (std::size_t c = 0; c < number_of_nodes(); ++c)
      if (loop_slot_[c] != not_on_a_loop) {
        source_loop[loop_slot_[c]] = source_nodes_[c];
        target_loop[loop_slot_[c]] = target_nodes_[c];
      }
    if (!closed_ && caps_coincide(source_loop, target_loop))
      throw Sweep_error(Error_code::invalid_argument,
                        "the target cap's loops lie on the source cap's (a closed sweep) but its interior does not: "
                        "a closed sweep needs the same cap surface at both ends");
    level_loops_ = mesh_linking_sides_impl<GeomTraits>(volume_, source_loop, target_loop, settings_.edge_nodes, traits_);
    // The ring's last level is its first, exactly.
    if (closed_) level_loops_.points.back() = level_loops_.points.front();
    statistics_.folded_side_quads = level_loops_.folded_side_quads;
    // A layer that turns by 180 degrees or more would be meshed as another twist: refused.
    statistics_.layer_turn_degrees = layer_turns(volume_, level_loops_);
    check_layer_turns(statistics_.layer_turn_degrees);
    // Measured before an assembly replaces the rows of shared sides by another volume's.
    if (settings_.compute_quality) {
      statistics_.side_deviation = side_deviation(volume_, level_loops_);
      statistics_.max_side_deviation = *std::max_element(statistics_.side_deviation.begin(), statistics_.side_deviation.end());
    }
    statistics_.seconds_sides = seconds_since(start);
  }

  /// The level loops; an assembly overwrites the inner rows of sides another volume meshed.
  Level_loops<GeomTraits>& level_loops() { return level_loops_; }
  const Level_loops<GeomTraits>& level_loops() const { return level_loops_; }

  /// Step 4: the r + 1 levels of the n cap nodes (r when closed), level-major, by eq.
  /// (24)-(26); with the corrected method, the blend's misfit at each level's loops carried
  /// into the interior.
  template <class Points>
  void generate_levels(Points& points) {
    settings_.tell("layers");
    const auto start = std::chrono::steady_clock::now();
    const std::size_t n = number_of_nodes();
    const int r = layers();
    points.resize(std::size_t(stored_levels()) * n);
    std::copy(source_nodes_.begin(), source_nodes_.end(), points.begin());
    if (!closed_) std::copy(target_nodes_.begin(), target_nodes_.end(), points.begin() + std::size_t(r) * n);
    make_levels(1, r, points.data() + n);
    statistics_.seconds_layers = seconds_since(start);
  }

  /// The inner levels k in [first, last) (0 < first, last <= r), level k's n nodes at
  /// out + (k - first) n: generate_levels() makes them all at once, a streamed sweep a window
  /// at a time, with the same numbers. Each level's two maps are fitted once, in parallel; the
  /// corrections share one factorization, whose solves run one after another.
  void make_levels(int first, int last, Point_3* out) {
    const std::size_t n = number_of_nodes();
    const int r = layers();
    const auto& X = level_loops_.points;
    const bool correct = settings_.corrected();
    const std::size_t count = std::size_t(std::max(last - first, 0));
    std::vector<double> level_residual(count, 0.0);
    std::vector<std::vector<std::array<double, 3>>> residual(correct ? count : 0);
    std::atomic<std::size_t> fallbacks{0};
    std::mutex progress_mutex;
    for_each_level(first, last, n, settings_.threads, is_exact<GeomTraits>, [&](int k) {
      const Level_maps<GeomTraits> maps = fit_level_maps(level_loops_, k, settings_.layer_fit, settings_.blend_weight);
      fallbacks += maps.normal_constrained_fits;
      auto* level = out + std::size_t(k - first) * n;
      for (std::size_t v = 0; v < n; ++v)
        level[v] = loop_slot_[v] != not_on_a_loop ? X[k][loop_slot_[v]] : maps.blend(source_nodes_[v], target_nodes_[v]);
      if (correct) {
        auto& e = residual[std::size_t(k - first)];
        e.resize(loop_slots());
        double largest = 0;
        for (std::size_t s = 0; s < e.size(); ++s) {
          const Point_3 b = maps.blend(X[0][s], X[r][s]);
          e[s] = {CGAL::to_double(X[k][s].x() - b.x()), CGAL::to_double(X[k][s].y() - b.y()),
                  CGAL::to_double(X[k][s].z() - b.z())};
          largest = std::max(largest, std::sqrt(e[s][0] * e[s][0] + e[s][1] * e[s][1] + e[s][2] * e[s][2]));
        }
        level_residual[std::size_t(k - first)] = largest;
      }
      if (settings_.progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        settings_.progress("layers", double(++levels_done_) / double(r - 1));
      }
    });
    statistics_.normal_constrained_fits += fallbacks;
    if (!correct) return;
    for (int k = first; k < last; ++k) {
      const double largest = level_residual[std::size_t(k - first)];
      statistics_.level_residual = std::max(statistics_.level_residual, largest);
      if (negligible_residual<GeomTraits>(largest, X[0])) continue;
      const auto extension = correction_->template extend<3>(residual[std::size_t(k - first)]);
      auto* level = out + std::size_t(k - first) * n;
      for (std::size_t v = 0; v < n; ++v)
        if (loop_slot_[v] == not_on_a_loop)
          level[v] = level[v] + Vector_3(FT(extension[v][0]), FT(extension[v][1]), FT(extension[v][2]));
    }
  }

  /// Step 5, first part: the cap quads as node numbers, turned so that the hexes over them are
  /// positive: the source face's orientation is decided once for all by the majority of exact
  /// orientation tests of the first layer's corner 0 in `points` (step 4's output).
  template <class Points>
  void orient_quads(const Points& points) {
    const std::size_t n = number_of_nodes();
    quads_.clear();
    quads_.reserve(source_.number_of_faces());
    std::vector<std::array<bool, 4>> on_border;
    for (auto f : source_.faces()) {
      Quad q;
      std::array<bool, 4> border;
      auto h = source_.halfedge(f);
      for (int i = 0; i < 4; ++i, h = source_.next(h)) {
        q[i] = std::uint32_t(node(source_.target(h)));
        // Side i runs from q[i] to q[i+1]: the next halfedge.
        border[i] = source_.is_border(source_.opposite(source_.next(h)));
      }
      quads_.push_back(q);
      on_border.push_back(border);
    }
    const auto orientation = traits_.orientation_3_object();
    long balance = 0;
    for (const auto& q : quads_) {
      const auto o = orientation(points[q[0]], points[q[1]], points[q[3]], points[n + q[0]]);
      balance += o == CGAL::POSITIVE ? 1 : (o == CGAL::NEGATIVE ? -1 : 0);
    }
    statistics_.reversed_source_faces = balance < 0;
    border_sides_.clear();
    for (std::size_t f = 0; f < quads_.size(); ++f) {
      // Reversing (q0, q3, q2, q1) turns side i into side 3 - i.
      if (statistics_.reversed_source_faces) std::swap(quads_[f][1], quads_[f][3]);
      for (int i = 0; i < 4; ++i) {
        if (!on_border[f][std::size_t(i)]) continue;
        const std::uint8_t side = std::uint8_t(statistics_.reversed_source_faces ? 3 - i : i);
        const auto [a, b] = std::make_pair(quads_[f][side], quads_[f][(side + 1) % 4]);
        const auto [loop, chain] = chain_of(loop_slot_[a], loop_slot_[b]);
        border_sides_.push_back({std::uint32_t(f), side, loop, chain});
      }
    }
  }

  const std::vector<Quad>& quads() const { return quads_; }
  const std::vector<Border_side>& border_sides() const { return border_sides_; }

  /// Step 5: the hexes between consecutive levels in a mesh numbered locally (node c of level k
  /// is k n + c, hex f of layer k is k F + f; a closed sweep's last layer ends on level 0),
  /// with per-node levels and per-hex layers.
  template <class Mesh_3>
  void make_hexes(Mesh_3& mesh) const {
    settings_.tell("hexahedra");
    const int r = layers();
    const std::size_t n = number_of_nodes(), F = quads_.size();
    mesh.node_level.resize(mesh.points.size());
    for (int k = 0; k < stored_levels(); ++k)
      std::fill(mesh.node_level.begin() + std::size_t(k) * n, mesh.node_level.begin() + std::size_t(k + 1) * n, k);
    mesh.hexes.resize(std::size_t(r) * F);
    mesh.hex_layer.resize(mesh.hexes.size());
    mesh.hex_volume.assign(mesh.hexes.size(), 0);
    for (int k = 0; k < r; ++k) {
      const std::uint32_t below = std::uint32_t(std::size_t(k) * n);
      const std::uint32_t above = std::uint32_t(std::size_t(k + 1 < stored_levels() ? k + 1 : 0) * n);
      auto* out = mesh.hexes.data() + std::size_t(k) * F;
      for (const auto& q : quads_)
        *out++ = {below + q[0], below + q[1], below + q[2], below + q[3],
                  above + q[0], above + q[1], above + q[2], above + q[3]};
      std::fill(mesh.hex_layer.begin() + std::size_t(k) * F, mesh.hex_layer.begin() + std::size_t(k + 1) * F, k);
    }
  }

  /// The boundary of the local hex mesh as named groups: the source cap under layer 0, the
  /// target cap over layer r - 1 (neither when closed), then each linking side (loop l,
  /// chain c), layer by layer. Names from the volume's names, or "source", "target",
  /// "side_<l>_<c>".
  std::vector<Boundary_group> boundary_groups() const {
    const int r = layers();
    const std::size_t F = quads_.size();
    std::vector<Boundary_group> groups;
    if (!closed_) {
      groups.push_back({volume_.source_name.empty() ? "source" : solver_name(volume_.source_name),
                        Boundary_group::Kind::source_cap, {}});
      groups.push_back({volume_.target_name.empty() ? "target" : solver_name(volume_.target_name),
                        Boundary_group::Kind::target_cap, {}});
      for (std::size_t f = 0; f < F; ++f) {
        groups[0].faces.push_back({std::uint32_t(f), 0});
        groups[1].faces.push_back({std::uint32_t(std::size_t(r - 1) * F + f), 1});
      }
    }
    std::vector<std::vector<std::size_t>> side_group(volume_.chain_starts.size());
    for (std::size_t l = 0; l < volume_.chain_starts.size(); ++l)
      for (std::size_t c = 0; c < volume_.chain_starts[l].size(); ++c) {
        side_group[l].push_back(groups.size());
        groups.push_back({side_name(l, c), Boundary_group::Kind::linking_side, {}});
      }
    for (int k = 0; k < r; ++k)
      for (const Border_side& s : border_sides_)
        groups[side_group[s.loop][s.chain]].faces.push_back(
            {std::uint32_t(std::size_t(k) * F + s.quad), std::uint8_t(2 + s.side)});
    return groups;
  }

  /// The name of the group of chain c of loop l.
  std::string side_name(std::size_t l, std::size_t c) const {
    const bool named = l < volume_.loop_names.size() && !volume_.loop_names[l].empty();
    if (!named) return "side_" + std::to_string(l) + "_" + std::to_string(c);
    const std::string name = solver_name(volume_.loop_names[l]);
    return volume_.chain_starts[l].size() == 1 ? name : name + "_" + std::to_string(c);
  }

  /// All the boundary faces of the local hex mesh, the groups' faces one after another.
  std::vector<Hex_face> boundary_faces() const {
    std::vector<Hex_face> boundary;
    for (const auto& group : boundary_groups()) boundary.insert(boundary.end(), group.faces.begin(), group.faces.end());
    return boundary;
  }

  /// The caps' faces' deviation from the true cap surfaces, into the statistics (a ring has no
  /// caps).
  void measure_cap_deviation() {
    if (closed_) return;
    statistics_.max_cap_deviation =
        std::max(cap_deviation(source_, volume_.source.surface), cap_deviation(*target_, volume_.target.surface));
  }

  /// The worst linking-side quad's scaled Jacobian, into the statistics.
  void measure_linking_sides() {
    double side_min = std::numeric_limits<double>::infinity();
    for (const auto& quad : level_loops_.side_quads) {
      const std::array<Point_3, 4> corners{level_loops_.node(quad[0]), level_loops_.node(quad[1]),
                                           level_loops_.node(quad[2]), level_loops_.node(quad[3])};
      side_min = std::min(side_min, quad_quality(corners).scaled_jacobian);
    }
    if (!level_loops_.side_quads.empty()) statistics_.min_side_quad_scaled_jacobian = side_min;
  }

private:
  // A closed sweep: the projected target cap lies on the source cap, node for node, and becomes
  // it exactly; the ring needs three layers to enclose anything.
  void close_ring() {
    if (layers() < 3)
      throw Sweep_error(Error_code::invalid_argument,
                        "a closed sweep (the target cap lies on the source cap) needs at least 3 layers, it has " +
                            std::to_string(layers()));
    closed_ = true;
    statistics_.closed = true;
    target_nodes_ = source_nodes_;
    for (std::size_t c = 0; c < number_of_nodes(); ++c) target_->point(vertex_of_[c]) = source_nodes_[c];
  }

  std::size_t loop_slots() const {
    std::size_t total = 0;
    for (const auto& loop : matched_) total += loop.size();
    return total;
  }

  template <class Surface>
  static double cap_deviation(const Mesh& mesh, const Surface& surface) {
    const auto uv = uv_map<GeomTraits>(mesh);
    double worst = 0;
    for (auto f : mesh.faces()) {
      double x = 0, y = 0, z = 0, u = 0, v = 0, size = 0;
      auto h = mesh.halfedge(f);
      for (int i = 0; i < 4; ++i, h = mesh.next(h)) {
        const Point_3& p = mesh.point(mesh.target(h));
        x += CGAL::to_double(p.x()) / 4, y += CGAL::to_double(p.y()) / 4, z += CGAL::to_double(p.z()) / 4;
        u += CGAL::to_double(uv[mesh.target(h)].x()) / 4, v += CGAL::to_double(uv[mesh.target(h)].y()) / 4;
        size += std::sqrt(CGAL::to_double(CGAL::squared_distance(p, mesh.point(mesh.source(h))))) / 4;
      }
      const Point_3 s = surface(FT(u), FT(v));
      const double d = std::sqrt((x - CGAL::to_double(s.x())) * (x - CGAL::to_double(s.x())) +
                                 (y - CGAL::to_double(s.y())) * (y - CGAL::to_double(s.y())) +
                                 (z - CGAL::to_double(s.z())) * (z - CGAL::to_double(s.z())));
      if (size > 0) worst = std::max(worst, d / size);
    }
    return worst;
  }

  static std::array<Point_3, 4> face_points(const Mesh& mesh, typename Mesh::Face_index f) {
    std::array<Point_3, 4> q;
    int i = 0;
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) q[std::size_t(i++ & 3)] = mesh.point(v);
    return q;
  }

  void take_target_nodes() {
    target_nodes_.resize(number_of_nodes());
    for (std::size_t c = 0; c < number_of_nodes(); ++c) target_nodes_[c] = target_->point(vertex_of_[c]);
  }

  // The loop and chain of the border edge between loop slots a and b (adjacent on one loop).
  std::pair<std::uint32_t, std::uint32_t> chain_of(std::size_t a, std::size_t b) const {
    std::size_t offset = 0;
    for (std::size_t l = 0; l < matched_.size(); ++l) {
      const std::size_t m = matched_[l].size();
      if (a < offset + m) {
        // The edge starts at the node whose successor (cyclically) is the other one.
        const std::size_t i = a - offset, j = b - offset;
        const std::size_t first = (i + 1) % m == j ? i : j;
        const auto& starts = volume_.chain_starts[l];
        const auto c = std::upper_bound(starts.begin(), starts.end(), first) - starts.begin() - 1;
        return {std::uint32_t(l), std::uint32_t(c)};
      }
      offset += m;
    }
    throw Sweep_error(Error_code::invalid_mesh, "sweep: a border edge of the source cap is on no loop");
  }

  // The target cap of eq. (15) with psi0's residual at the target loop nodes carried into the
  // interior: u_T = psi0(u_S) + E(u_T^loop - psi0(u_S^loop)). Returns the largest residual.
  double correct_cap_uv() {
    const std::vector<Point_2> from = concatenated<GeomTraits>(volume_.source.loops);
    const std::vector<Point_2> to = concatenated<GeomTraits>(volume_.target.loops);
    std::vector<std::array<double, 2>> residual(from.size());
    double largest = 0;
    for (std::size_t s = 0; s < from.size(); ++s) {
      const Vector_2 e = to[s] - psi0_(from[s]);
      residual[s] = {CGAL::to_double(e.x()), CGAL::to_double(e.y())};
      largest = std::max(largest, std::hypot(residual[s][0], residual[s][1]));
    }
    if (negligible_residual<GeomTraits>(largest, to)) return largest;  // affine loops: eq. (15) is exact
    const auto extension = correction_->template extend<2>(residual);
    const auto source_uv = uv_map<GeomTraits>(source_);
    auto target_uv = uv_map<GeomTraits>(*target_);
    for (std::size_t c = 0; c < number_of_nodes(); ++c) {
      if (loop_slot_[c] != not_on_a_loop) continue;
      const Vertex v = vertex_of_[c];
      const Point_2 uv = psi0_(source_uv[v]) + Vector_2(FT(extension[c][0]), FT(extension[c][1]));
      target_uv[v] = uv;
      target_->point(v) = volume_.target.surface(uv.x(), uv.y());
    }
    return largest;
  }

  // The source cap's (u,v) under psi0, per vertex index: a valid mesh when psi0 keeps or
  // reverses every orientation, whose shapes the target cap should have.
  std::vector<Point_2> affine_image_uv() const {
    const auto source_uv = uv_map<GeomTraits>(source_);
    std::vector<Point_2> image(vertex_index_bound<GeomTraits>(source_));
    for (Vertex v : source_.vertices()) image[std::size_t(v)] = psi0_(source_uv[v]);
    return image;
  }

  const Sweep_volume_3<GeomTraits>& volume_;
  const Mesh& source_;
  Sweep_settings settings_;
  GeomTraits traits_;
  std::vector<std::vector<Vertex>> matched_;
  std::vector<std::size_t> node_of_;  // per vertex index
  std::vector<Vertex> vertex_of_;     // per node
  std::vector<std::size_t> loop_slot_;
  std::vector<Point_3> source_nodes_, target_nodes_;
  Affine_map_2<GeomTraits> psi0_;
  CGAL::Orientation source_orientation_ = CGAL::LEFT_TURN;
  std::optional<Residual_correction<GeomTraits, SolverTraits>> correction_;
  std::optional<Mesh> target_;
  Level_loops<GeomTraits> level_loops_;
  std::vector<Quad> quads_;
  std::vector<Border_side> border_sides_;
  Sweep_statistics statistics_;
  bool closed_ = false;
  int levels_done_ = 0;  // for the progress callback
};

} // namespace internal
} // namespace Sweep_mesher_3

#endif
