// SPDX-License-Identifier: GPL-3.0-or-later
// A Sweep_volume_3 between two triangulated caps: loops matched (outer to outer, holes by
// nearest centroid), resampled to equal node counts by arc length from corresponding starts,
// linking sides ruled between corresponding nodes or carried along a path by its frames.
#ifndef SWEEP_MESHER_3_CAP_TO_CAP_VOLUME_3_H
#define SWEEP_MESHER_3_CAP_TO_CAP_VOLUME_3_H

#include <Sweep_mesher_3/Named_parameters.h>
#include <Sweep_mesher_3/Sweep_traits_3.h>
#include <Sweep_mesher_3/Sweep_volume_3.h>
#include <Sweep_mesher_3/mesh_cap_unstructured.h>
#include <Sweep_mesher_3/paths/Rotation_minimizing_frame.h>
#include <Sweep_mesher_3/paths/Sweep_path.h>
#include <Sweep_mesher_3/surfaces/Triangle_mesh_surface_3.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Volumes
/// What make_cap_to_cap_volume() returns: the sweep volume between two triangulated caps and
/// how their loops were matched.
/// \tparam Kernel a model of `SweepTraits_3`
template <class Kernel>
struct Cap_to_cap_volume_3 {
  /// The volume, its caps make_any_surface() of the two Triangle_mesh_surface_3.
  Sweep_volume_3<Kernel> volume;
  double element_size = 0;            ///< for the source cap mesh: given, or the mean boundary edge
  bool target_mirrored = false;       ///< target loops walked the other way round (see note)
  std::vector<std::size_t> target_loop;    ///< per source loop, the matched target loop
  std::vector<double> target_start;        ///< per source loop, arc length of target node 0 on its loop
  std::string note;                   ///< what was matched and how, for the user
};

namespace internal {

template <class Kernel>
Path_point to_xyz(const typename Kernel::Point_3& p) {
  return Path_point(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

// Arc-length-weighted centroid of loop l of `s` in 3D.
template <class Kernel>
Path_point loop_centroid(const Triangle_mesh_surface_3<Kernel>& s, std::size_t l) {
  const auto loop = s.loop_vertices(l);
  Path_vector sum(0, 0, 0);
  double length = 0;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const Path_point a = to_xyz<Kernel>(s.point(loop[k])), b = to_xyz<Kernel>(s.point(loop[(k + 1) % loop.size()]));
    const double e = std::sqrt(CGAL::squared_distance(a, b));
    sum = sum + e * (CGAL::midpoint(a, b) - CGAL::ORIGIN);
    length += e;
  }
  return CGAL::ORIGIN + sum / length;
}

// The vector area of the surface, from its boundary by Stokes: 1/2 sum of p_k x p_k+1.
template <class Kernel>
Path_vector vector_area(const Triangle_mesh_surface_3<Kernel>& s) {
  Path_vector sum(0, 0, 0);
  for (std::size_t l = 0; l < s.number_of_loops(); ++l) {
    const auto loop = s.loop_vertices(l);
    for (std::size_t k = 0; k < loop.size(); ++k)
      sum = sum + CGAL::cross_product(to_xyz<Kernel>(s.point(loop[k])) - CGAL::ORIGIN,
                                      to_xyz<Kernel>(s.point(loop[(k + 1) % loop.size()])) - CGAL::ORIGIN);
  }
  return 0.5 * sum;
}

// Arc length from the loop's first vertex to the point of loop l nearest to `p`.
template <class Kernel>
double nearest_arc_length(const Triangle_mesh_surface_3<Kernel>& s, std::size_t l, const Path_point& p) {
  const auto loop = s.loop_vertices(l);
  double best = HUGE_VAL, at = 0, walked = 0;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const Path_point a = to_xyz<Kernel>(s.point(loop[k])), b = to_xyz<Kernel>(s.point(loop[(k + 1) % loop.size()]));
    const Path_vector e = b - a;
    const double len2 = e.squared_length();
    const double f = std::clamp(((p - a) * e) / len2, 0.0, 1.0);
    const double d = CGAL::squared_distance(p, a + f * e);
    if (d < best) { best = d; at = walked + f * std::sqrt(len2); }
    walked += std::sqrt(len2);
  }
  return at;
}

template <class Kernel>
typename Kernel::Point_3 xyz_to_kernel(const Path_point& p) {
  using FT = typename Kernel::FT;
  return typename Kernel::Point_3(FT(p.x()), FT(p.y()), FT(p.z()));
}

inline std::array<double, 3> frame_coordinates(const Rotation_minimizing_frame::Frame& f, const Path_vector& d) {
  return {d * f.N, d * f.B, d * f.T};
}

} // namespace internal

/// \ingroup PkgSweepMesher3Volumes
/// The sweep volume from the triangulated cap `source` to `target` with `layers` uniform
/// layers (the tool's triangle-mesh caps). Steps, each noted in the result's `note`:
/// - frames: the rotation-minimising frame of the path (the segment between the outer loops'
///   centroids without one); offsets at the source are compared in the frame at t = 0, at the
///   target in the frame at t = 1;
/// - orientation: the target is mirrored (Triangle_mesh_surface_3::mirrored) when its vector
///   area points the other way along the sweep than the source's, so that corresponding loops
///   turn the same way about the sweep direction;
/// - loops: outer to outer, each source hole to the unmatched target hole whose centroid offset
///   from the outer centroid (in frame co-ordinates) is nearest;
/// - nodes: per loop, the given count or the mean 3D length over element_size, made even (at
///   least 4, or 6 with holes); the source loop starts at its first vertex, the target loop at
///   the point nearest to the source start carried into the target frame about the loops'
///   centroids; both evenly by arc length;
/// - sides: one per loop, s = k/n at the nodes, t along the sweep. Without a path the ruled
///   surface (1-t) X_S(s) + t X_T(s) between the loops' node polygons (exact in FT); with a path
///   (1-t) C_t(X_S(s)) + t C_t(X_T(s)), C_t placing a point's frame co-ordinates (taken at its
///   end) at c(t) in the frame at t;
/// - spine: the path, or the segment between the outer loops' centroids.
///
/// mesh_source_cap() then meshes the source cap at the volume's element size.
///
/// \tparam Kernel a model of `SweepTraits_3`
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{element_size}
///     \cgalParamDescription{the boundary node spacing, in the caps' units: each loop gets its
///       mean 3D length (source and target) over it, made even; needed unless `loop_nodes` is given}
///     \cgalParamType{a number > 0}
///     \cgalParamDefault{`0`: none}
///   \cgalParamNEnd
///   \cgalParamNBegin{loop_nodes}
///     \cgalParamDescription{the node count of each source loop (outer first), overriding
///       `element_size`}
///     \cgalParamType{`std::vector<std::size_t>`, one even count of at least 4 per loop}
///     \cgalParamDefault{empty: from `element_size`}
///   \cgalParamNEnd
///   \cgalParamNBegin{path}
///     \cgalParamDescription{a polyline from cap to cap, interpolated by a natural cubic spline
///       (Sweep_path::spline), along which the linking sides are carried by its
///       rotation-minimising frame}
///     \cgalParamType{`std::vector<Path_kernel::Point_3>`, at least 2 points}
///     \cgalParamDefault{empty: the segment between the outer loops' centroids, ruled sides}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \throws Sweep_error naming the problem: caps with different loop counts, neither a positive
/// element size nor a node count per loop, a node count that is odd or below 4, caps whose
/// outer loops have the same centroid without a path, a cap edge-on to the sweep direction,
/// `layers` < 1, or loops that do not correspond after matching.
template <class Kernel, class NamedParameters = No_parameters>
Cap_to_cap_volume_3<Kernel> make_cap_to_cap_volume(const Triangle_mesh_surface_3<Kernel>& source,
                                                   const Triangle_mesh_surface_3<Kernel>& target_in, int layers,
                                                   const NamedParameters& np = {})
{
  check_sweep_traits_3<Kernel>();
  struct {
    double element_size;
    std::vector<std::size_t> loop_nodes;
    std::vector<Path_kernel::Point_3> path;
  } const options{internal::get_parameter<internal_np::element_size_t>(np, 0.0),
                  internal::get_parameter<internal_np::loop_nodes_t>(np, std::vector<std::size_t>()),
                  internal::get_parameter<internal_np::path_t>(np, std::vector<Path_kernel::Point_3>())};
  using FT = typename Kernel::FT;
  using Point_2 = typename Kernel::Point_2;
  using Point_3 = typename Kernel::Point_3;
  using internal::Path_point;
  using internal::Path_vector;
  const auto fail = [](const std::string& m, Error_code code = Error_code::invalid_argument) {
    throw Sweep_error(code, "cap-to-cap volume: " + m);
  };
  const Level_distribution levels = Level_distribution::uniform(layers);
  const std::size_t loops = source.number_of_loops();
  if (target_in.number_of_loops() != loops)
    fail("the source cap has " + std::to_string(loops) + " boundary loop(s), the target cap " +
         std::to_string(target_in.number_of_loops()), Error_code::loop_mismatch);
  if (!options.loop_nodes.empty() && options.loop_nodes.size() != loops)
    fail(std::to_string(options.loop_nodes.size()) + " node counts given for " + std::to_string(loops) + " loops");
  if (options.loop_nodes.empty() && !(options.element_size > 0 && std::isfinite(options.element_size)))
    fail("give a positive element size or a node count per loop");

  Cap_to_cap_volume_3<Kernel> result;
  std::ostringstream note;
  const Path_point source_centre = internal::loop_centroid(source, 0), target_centre = internal::loop_centroid(target_in, 0);
  Sweep_path path;
  if (options.path.empty()) {
    if (!(std::sqrt(CGAL::squared_distance(source_centre, target_centre)) > 1e-12 * source.loop_length(0)))
      fail("the caps' outer boundaries have the same centroid; give a path");
    path = Sweep_path::segment(source_centre, target_centre);
  } else {
    path = Sweep_path::spline(options.path);
  }
  const Rotation_minimizing_frame rmf(path);
  const auto f0 = rmf(0.0), f1 = rmf(1.0);

  // Orientation.
  Triangle_mesh_surface_3<Kernel> target = target_in;
  {
    const Path_vector as = internal::vector_area(source), at = internal::vector_area(target);
    const double ds = as * f0.T, dt = at * f1.T;
    if (!(std::abs(ds) > 1e-3 * std::sqrt(as.squared_length())))
      fail("the source cap is edge-on to the sweep direction (its area vector is orthogonal to it)");
    if (!(std::abs(dt) > 1e-3 * std::sqrt(at.squared_length())))
      fail("the target cap is edge-on to the sweep direction (its area vector is orthogonal to it)");
    if ((ds > 0) != (dt > 0)) {
      target = target.mirrored();
      result.target_mirrored = true;
      note << "the target mesh faces the other way along the sweep than the source: its loops are walked in "
              "reverse (mirrored (u,v)); ";
    }
  }

  // Loops.
  result.target_loop.assign(loops, 0);
  {
    std::vector<std::array<double, 3>> hs, ht;
    for (std::size_t l = 1; l < loops; ++l) {
      hs.push_back(internal::frame_coordinates(f0, internal::loop_centroid(source, l) - source_centre));
      ht.push_back(internal::frame_coordinates(f1, internal::loop_centroid(target, l) - target_centre));
    }
    struct Pair { double d; std::size_t s, t; };
    std::vector<Pair> pairs;
    for (std::size_t i = 0; i < hs.size(); ++i)
      for (std::size_t j = 0; j < ht.size(); ++j)
        pairs.push_back({std::hypot(hs[i][0] - ht[j][0], hs[i][1] - ht[j][1]), i + 1, j + 1});
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
    std::vector<bool> s_done(loops, false), t_done(loops, false);
    for (const Pair& p : pairs)
      if (!s_done[p.s] && !t_done[p.t]) {
        s_done[p.s] = t_done[p.t] = true;
        result.target_loop[p.s] = p.t;
      }
    for (std::size_t l = 1; l < loops; ++l)
      note << "source hole " << l << " -> target hole " << result.target_loop[l] << "; ";
  }

  // Nodes.
  std::vector<std::vector<Point_2>> source_loops, target_loops;
  std::vector<std::size_t> counts(loops);
  double total_length = 0;
  std::size_t total_nodes = 0;
  result.target_start.assign(loops, 0.0);
  for (std::size_t l = 0; l < loops; ++l) {
    const std::size_t lt = result.target_loop[l];
    const double ls = source.loop_length(l), lt_length = target.loop_length(lt);
    const std::string name = l == 0 ? "the outer loop" : "hole loop " + std::to_string(l);
    std::size_t n;
    if (!options.loop_nodes.empty()) {
      n = options.loop_nodes[l];
      if (n < 4 || n % 2 != 0)
        fail(name + ": " + std::to_string(n) + " nodes; an even number of at least 4 is needed for an all-quad cap");
    } else {
      const std::size_t minimum = loops > 1 ? 6 : 4;
      n = 2 * std::size_t(std::lround(0.25 * (ls + lt_length) / options.element_size));
      n = std::max(n, minimum);
    }
    counts[l] = n;
    const Path_point cs = internal::loop_centroid(source, l), ct = internal::loop_centroid(target, lt);
    const Path_point start_point = internal::to_xyz<Kernel>(source.point(source.loop_vertices(l)[0]));
    const auto c = internal::frame_coordinates(f0, start_point - cs);
    const Path_point carried = ct + (c[0] * f1.N + c[1] * f1.B);
    result.target_start[l] = internal::nearest_arc_length(target, lt, carried);
    source_loops.push_back(source.resample_loop(l, n, 0.0));
    target_loops.push_back(target.resample_loop(lt, n, result.target_start[l]));
    total_length += ls;
    total_nodes += n;
    note << name << ": " << n << " nodes (source length " << ls << ", target " << lt_length
         << "), target node 0 at arc length " << result.target_start[l] << " of its loop; ";
  }
  result.element_size = options.element_size > 0 ? options.element_size : total_length / double(total_nodes);

  // Volume.
  auto& volume = result.volume;
  volume.source = Cap_3<Kernel, Function_surface_3<Kernel>>{make_any_surface<Kernel>(source), source_loops};
  volume.target = Cap_3<Kernel, Function_surface_3<Kernel>>{make_any_surface<Kernel>(target), target_loops};
  volume.levels = levels;
  for (std::size_t l = 0; l < loops; ++l) {
    const std::size_t n = counts[l];
    auto nodes = std::make_shared<std::array<std::vector<Point_3>, 2>>();
    for (const auto& p : source_loops[l]) (*nodes)[0].push_back(source(p.x(), p.y()));
    for (const auto& p : target_loops[l]) (*nodes)[1].push_back(target(p.x(), p.y()));
    // The point at s of the node polygon of end e: node i + fraction (node i+1 - node i).
    const auto chain = [nodes, n](int e, const FT& s) -> Point_3 {
      const double pos = CGAL::to_double(s) * double(n);
      const std::size_t i = pos <= 0 ? 0 : std::min(std::size_t(pos), n - 1);
      const FT a = s * FT(double(n)) - FT(double(i));
      const Point_3& p = (*nodes)[e][i];
      const Point_3& q = (*nodes)[e][(i + 1) % n];
      return Point_3(p.x() + a * (q.x() - p.x()), p.y() + a * (q.y() - p.y()), p.z() + a * (q.z() - p.z()));
    };
    typename Function_surface_3<Kernel>::Point_function side;
    if (options.path.empty()) {
      side = [chain](const FT& s, const FT& t) -> Point_3 {
        const Point_3 a = chain(0, s), b = chain(1, s);
        return Point_3(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()), a.z() + t * (b.z() - a.z()));
      };
    } else {
      auto frame = std::make_shared<const Rotation_minimizing_frame>(rmf);
      side = [chain, frame](const FT& s, const FT& t) -> Point_3 {
        const double td = CGAL::to_double(t);
        const Sweep_path& c = frame->path();
        const auto ft = (*frame)(td);
        const auto carry = [&](int e) {
          const double end = e == 0 ? 0.0 : 1.0;
          const auto coords = internal::frame_coordinates((*frame)(end), internal::to_xyz<Kernel>(chain(e, s)) - c.point(end));
          return c.point(td) + (coords[0] * ft.N + coords[1] * ft.B + coords[2] * ft.T);
        };
        const Path_point a = carry(0), b = carry(1);
        return internal::xyz_to_kernel<Kernel>(a + td * (b - a));
      };
    }
    std::vector<FT> s;
    for (std::size_t k = 0; k <= n; ++k) s.push_back(FT(double(k)) / FT(double(n)));
    s.front() = FT(0);
    s.back() = FT(1);
    volume.chain_starts.push_back({0});
    volume.sides.push_back({Linking_side_3<Kernel>{
        Function_surface_3<Kernel>(side, Parameter_domain<FT>{FT(0), FT(1), FT(0), FT(1)}), s, s}});
  }
  volume.spine = [path](double t) { return internal::xyz_to_kernel<Kernel>(path.point(t)); };
  check_loop_correspondence<Kernel>(volume.source.loops, volume.target.loops);
  note << (options.path.empty() ? "sides ruled between corresponding nodes, spine the segment between the outer loops' centroids"
                                : "sides carried along the path by its rotation-minimising frame, spine the path");
  result.note = note.str();
  return result;
}

/// \ingroup PkgSweepMesher3Volumes
/// The source cap's all-quad mesh at the volume's element size (mesh_cap_unstructured()): the
/// `source_mesh` of sweep() for the volume `v`.
template <class Kernel>
Quad_mesh<Kernel> mesh_source_cap(const Cap_to_cap_volume_3<Kernel>& v) {
  return mesh_cap_unstructured<Kernel>(v.volume.source.surface, v.volume.source.loops, v.element_size);
}

} // namespace Sweep_mesher_3

#endif
