// SPDX-License-Identifier: GPL-3.0-or-later
// A ParametricSurface_3 over a triangulated disk with holes: CGAL's mean-value-coordinates map
// (outer boundary on a circle by arc length, holes filled by fans for the solve only) of a
// double copy gives each vertex a (u,v); phi interpolates the stored points barycentrically in FT.
#ifndef SWEEP_MESHER_3_TRIANGLE_MESH_SURFACE_3_H
#define SWEEP_MESHER_3_TRIANGLE_MESH_SURFACE_3_H

#include <Sweep_mesher_3/surfaces/Parameter_domain.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Square_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {

namespace internal {

inline std::string uv_to_string(double u, double v) {
  return "(" + std::to_string(u) + ", " + std::to_string(v) + ")";
}

} // namespace internal

/// \ingroup PkgSweepMesher3Surfaces
/// Checks that `mesh` is a triangulated disk with holes, as Triangle_mesh_surface_3 needs it:
/// faces, all triangles, none degenerate, no isolated or non-manifold vertex, a boundary, one
/// connected component, genus 0.
/// \throws Sweep_error (`Error_code::invalid_mesh`), the message starting with `what`, naming
/// the face or vertex.
template <class Kernel>
void check_triangle_disk_mesh(const CGAL::Surface_mesh<typename Kernel::Point_3>& mesh, const std::string& what) {
  using Mesh = CGAL::Surface_mesh<typename Kernel::Point_3>;
  const auto fail = [&](const std::string& m) { throw Sweep_error(Error_code::invalid_mesh, what + ": " + m); };
  if (mesh.number_of_faces() == 0) fail("the mesh has no faces");
  std::vector<std::size_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
  {
    std::size_t next = 0;
    for (auto v : mesh.vertices()) index[std::size_t(v)] = next++;
  }
  std::size_t f_number = 0;
  for (auto f : mesh.faces()) {
    const auto n = mesh.degree(f);
    if (n != 3)
      fail("face " + std::to_string(f_number) + " has " + std::to_string(n) +
           " vertices; only triangles are accepted (triangulate the mesh first)");
    const auto h = mesh.halfedge(f);
    if (CGAL::collinear(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                        mesh.point(mesh.target(mesh.next(h)))))
      fail("face " + std::to_string(f_number) + " is degenerate: its three corners are collinear");
    ++f_number;
  }
  for (auto v : mesh.vertices()) {
    if (mesh.is_isolated(v)) fail("vertex " + std::to_string(index[std::size_t(v)]) + " belongs to no face");
    int border = 0;
    for (auto h : CGAL::halfedges_around_target(v, mesh)) border += mesh.is_border(h) ? 1 : 0;
    if (border > 1)
      fail("vertex " + std::to_string(index[std::size_t(v)]) +
           " is non-manifold: the faces around it form several fans");
  }
  std::size_t border_loops = 0;
  {
    std::vector<bool> seen(mesh.number_of_halfedges() + mesh.number_of_removed_halfedges(), false);
    for (auto h : mesh.halfedges())
      if (mesh.is_border(h) && !seen[std::size_t(h)]) {
        ++border_loops;
        for (auto g : CGAL::halfedges_around_face(h, mesh)) seen[std::size_t(g)] = true;
      }
  }
  if (border_loops == 0) fail("the mesh is a closed surface (it has no boundary); a cap must be a disk, possibly with holes");
  // Connected components by a flood over the faces.
  std::size_t components = 0;
  {
    std::vector<bool> seen(mesh.number_of_faces() + mesh.number_of_removed_faces(), false);
    std::vector<typename Mesh::Face_index> stack;
    for (auto f : mesh.faces()) {
      if (seen[std::size_t(f)]) continue;
      ++components;
      seen[std::size_t(f)] = true;
      stack.push_back(f);
      while (!stack.empty()) {
        const auto g = stack.back();
        stack.pop_back();
        for (auto h : CGAL::halfedges_around_face(mesh.halfedge(g), mesh)) {
          const auto o = mesh.face(mesh.opposite(h));
          if (o != Mesh::null_face() && !seen[std::size_t(o)]) { seen[std::size_t(o)] = true; stack.push_back(o); }
        }
      }
    }
  }
  if (components > 1)
    fail("the mesh has " + std::to_string(components) + " connected components; a cap must be one piece");
  // V - E + F = 2 - 2g - b for a connected surface of genus g with b boundary loops.
  const long chi = long(mesh.number_of_vertices()) - long(mesh.number_of_edges()) + long(mesh.number_of_faces());
  const long twice_genus = 2 - long(border_loops) - chi;
  if (twice_genus != 0)
    fail("the mesh is not a disk with holes: Euler characteristic " + std::to_string(chi) + " with " +
         std::to_string(border_loops) + " boundary loops means " + std::to_string(twice_genus / 2) + " handle(s)");
}

/// \ingroup PkgSweepMesher3Surfaces
/// A `ParametricSurface_3` over a triangulated disk with holes, a cap given as triangles:
/// CGAL's mean-value-coordinates parameterization (outer boundary on a circle by arc length,
/// holes filled by fans for the solve only) of a double copy gives each vertex a (u,v); phi
/// interpolates the stored points barycentrically in FT, exactly for an exact FT. A value type;
/// copies share the parameterization.
/// \tparam Kernel a model of `SweepTraits_3`
template <class Kernel>
class Triangle_mesh_surface_3 {
public:
  using FT = typename Kernel::FT;  ///< the number type
  using Point_2 = typename Kernel::Point_2;  ///< a point in (u,v)
  using Point_3 = typename Kernel::Point_3;  ///< a point in space
  using Vector_3 = typename Kernel::Vector_3;  ///< a vector in space
  using Mesh = CGAL::Surface_mesh<Point_3>;  ///< the triangle mesh type

  /// Parameterizes `mesh` (checked by check_triangle_disk_mesh). Loop 0, the outer loop, is
  /// the boundary loop whose vector area points most along the mesh's (the sum of its
  /// triangles'), so the loop that the others lie inside seen along it (the longest loop when
  /// that sum vanishes), mapped to the circle of centre (1/2, 1/2) and radius 1/2. A (u,v)
  /// farther than `outside_tolerance` times the domain's size from every triangle is outside.
  /// \throws Sweep_error when the mesh is not a triangulated disk with holes, the tolerance is
  /// negative, or the parameterization fails or folds a triangle (`Error_code::invalid_surface`).
  explicit Triangle_mesh_surface_3(const Mesh& mesh, double outside_tolerance = 1e-9)
    : data_(std::make_shared<Data>())
  {
    check_triangle_disk_mesh<Kernel>(mesh, "triangle-mesh surface");
    if (!(outside_tolerance >= 0) || !std::isfinite(outside_tolerance))
      throw Sweep_error(Error_code::invalid_argument, "triangle-mesh surface: the outside tolerance must be >= 0");
    Data& d = *data_;
    d.tolerance = outside_tolerance;
    build(mesh, d, nullptr);
  }

  /// Parameterizes a triangulated disk (one boundary loop) onto the unit square, the vertices
  /// `corners` (numbers in the order of mesh.vertices(), in the loop's order) at its corners and
  /// the rest of the boundary by arc length between them: a topological quadrilateral, such as a
  /// linking face of a sweep, on which transfinite interpolation works as on a CAD face.
  /// \throws Sweep_error as the other constructor, and when the mesh has more than one boundary
  /// loop or a corner is not on it.
  Triangle_mesh_surface_3(const Mesh& mesh, const std::array<std::size_t, 4>& corners, double outside_tolerance = 1e-9)
    : data_(std::make_shared<Data>())
  {
    check_triangle_disk_mesh<Kernel>(mesh, "triangle-mesh surface");
    if (!(outside_tolerance >= 0) || !std::isfinite(outside_tolerance))
      throw Sweep_error(Error_code::invalid_argument, "triangle-mesh surface: the outside tolerance must be >= 0");
    data_->tolerance = outside_tolerance;
    build(mesh, *data_, &corners);
  }

  /// Takes the parameterization as given: `uv[i]` for vertex i (in the order of
  /// mesh.vertices()), such as the co-ordinates of a planar face in its own plane.
  /// \throws Sweep_error as the other constructors, and when `uv` has the wrong size or folds a
  /// triangle.
  Triangle_mesh_surface_3(const Mesh& mesh, const std::vector<Point_2>& uv, double outside_tolerance = 1e-9)
    : data_(std::make_shared<Data>())
  {
    check_triangle_disk_mesh<Kernel>(mesh, "triangle-mesh surface");
    if (!(outside_tolerance >= 0) || !std::isfinite(outside_tolerance))
      throw Sweep_error(Error_code::invalid_argument, "triangle-mesh surface: the outside tolerance must be >= 0");
    if (uv.size() != mesh.number_of_vertices())
      throw Sweep_error(Error_code::invalid_argument, "triangle-mesh surface: " + std::to_string(uv.size()) + " (u,v) for " +
                                                         std::to_string(mesh.number_of_vertices()) + " vertices");
    data_->tolerance = outside_tolerance;
    build(mesh, *data_, nullptr, &uv);
  }

  /// phi(u, v): the point at (u,v)'s barycentric co-ordinates in the triangle that holds it.
  /// \throws Sweep_error (`Error_code::invalid_surface`) when (u,v) is not finite or lies outside.
  Point_3 operator()(const FT& u, const FT& v) const {
    const Location l = locate(u, v);
    const auto& t = data_->triangles[l.triangle];
    const Point_3& a = data_->points[t[0]];
    const Point_3& b = data_->points[t[1]];
    const Point_3& c = data_->points[t[2]];
    return Point_3(l.b[0] * a.x() + l.b[1] * b.x() + l.b[2] * c.x(),
                   l.b[0] * a.y() + l.b[1] * b.y() + l.b[2] * c.y(),
                   l.b[0] * a.z() + l.b[1] * b.z() + l.b[2] * c.z());
  }
  /// d phi / du of the triangle that holds (u,v) (one of them on an edge).
  Vector_3 du(const FT& u, const FT& v) const { return derivative(locate(u, v).triangle, 0); }
  /// d phi / dv of the triangle that holds (u,v) (one of them on an edge).
  Vector_3 dv(const FT& u, const FT& v) const { return derivative(locate(u, v).triangle, 1); }
  /// The bounding box of the vertices' (u,v).
  const Parameter_domain<FT>& domain() const { return mirrored_ ? data_->mirrored_domain : data_->domain; }

  /// The same surface with u negated: the boundary loops then turn the other way on the mesh
  /// (outer loop still counter-clockwise in (u,v)), which flips the cap relative to a sweep.
  Triangle_mesh_surface_3 mirrored() const {
    Triangle_mesh_surface_3 s(*this);
    s.mirrored_ = !mirrored_;
    return s;
  }
  bool is_mirrored() const { return mirrored_; }  ///< whether u is negated

  std::size_t number_of_vertices() const { return data_->points.size(); }  ///< the mesh's vertices
  /// Vertex i in the order of mesh.vertices().
  const Point_3& point(std::size_t i) const { return data_->points[i]; }
  Point_2 uv(std::size_t i) const { return to_user(data_->uv[i]); }  ///< the (u,v) of vertex i

  std::size_t number_of_loops() const { return data_->loops.size(); }  ///< the boundary loops
  /// Loop l as vertex numbers, walking with the surface on the left in (u,v): loop 0 counter-
  /// clockwise, the holes clockwise.
  std::vector<std::size_t> loop_vertices(std::size_t l) const {
    std::vector<std::size_t> loop = data_->loops.at(l);
    if (mirrored_) std::reverse(loop.begin() + 1, loop.end());
    return loop;
  }
  /// The (u,v) of the boundary vertices, loop by loop, as Cap_3 wants them.
  std::vector<std::vector<Point_2>> boundary_loops() const {
    std::vector<std::vector<Point_2>> loops;
    for (std::size_t l = 0; l < number_of_loops(); ++l) {
      loops.emplace_back();
      for (std::size_t i : loop_vertices(l)) loops.back().push_back(uv(i));
    }
    return loops;
  }
  /// The 3D length of loop l.
  double loop_length(std::size_t l) const {
    const auto loop = loop_vertices(l);
    double length = 0;
    for (std::size_t k = 0; k < loop.size(); ++k) length += distance(loop[k], loop[(k + 1) % loop.size()]);
    return length;
  }

  /// `n` nodes along loop l, evenly spaced by 3D arc length, the first at arc length `start`
  /// from the loop's first vertex (in the loop's direction). Each node lies on a boundary edge
  /// in (u,v); its image is the point at that fraction of the edge.
  /// \throws Sweep_error (`Error_code::invalid_argument`) when there is no loop l, n < 3, or
  /// `start` is not finite.
  std::vector<Point_2> resample_loop(std::size_t l, std::size_t n, double start = 0) const {
    if (l >= number_of_loops())
      throw Sweep_error(Error_code::invalid_argument, "triangle-mesh surface: no boundary loop " + std::to_string(l));
    if (n < 3) throw Sweep_error(Error_code::invalid_argument, "triangle-mesh surface: a loop needs at least 3 nodes");
    const auto loop = loop_vertices(l);
    const std::size_t m = loop.size();
    std::vector<double> cumulative(m + 1, 0.0);
    for (std::size_t k = 0; k < m; ++k) cumulative[k + 1] = cumulative[k] + distance(loop[k], loop[(k + 1) % m]);
    const double total = cumulative[m];
    if (!std::isfinite(start))
      throw Sweep_error(Error_code::invalid_argument, "triangle-mesh surface: the resampling start is not finite");
    std::vector<Point_2> nodes;
    for (std::size_t k = 0; k < n; ++k) {
      double s = std::fmod(start + total * double(k) / double(n), total);
      if (s < 0) s += total;
      std::size_t e = std::size_t(std::upper_bound(cumulative.begin(), cumulative.end(), s) - cumulative.begin());
      e = std::min(std::max<std::size_t>(e, 1), m) - 1;
      const double a = (s - cumulative[e]) / (cumulative[e + 1] - cumulative[e]);
      const Point_2 p = uv(loop[e]), q = uv(loop[(e + 1) % m]);
      // Within rounding of a vertex: the vertex itself, so its image is exact.
      if (a < 1e-12) nodes.push_back(p);
      else if (a > 1 - 1e-12) nodes.push_back(q);
      else nodes.push_back(p + FT(a) * (q - p));
    }
    return nodes;
  }

private:
  using Double_kernel = CGAL::Simple_cartesian<double>;
  using Double_mesh = CGAL::Surface_mesh<Double_kernel::Point_3>;
  struct Data {
    std::vector<Point_3> points;
    std::vector<Point_2> uv;
    std::vector<std::array<double, 2>> uv_double;
    std::vector<std::array<std::size_t, 3>> triangles;  // counter-clockwise in (u,v)
    std::vector<std::vector<std::size_t>> loops;
    Parameter_domain<FT> domain, mirrored_domain;
    double tolerance = 1e-9, extent = 1;
    // A uniform grid over the domain, each cell listing the triangles whose box (grown by the
    // tolerance) meets it.
    std::size_t cells = 1;
    double u0 = 0, v0 = 0, cell_size = 1;
    std::vector<std::vector<std::size_t>> grid;
  };
  struct Location {
    std::size_t triangle;
    std::array<FT, 3> b;  // barycentric co-ordinates
  };

  Point_2 to_user(const Point_2& p) const { return mirrored_ ? Point_2(-p.x(), p.y()) : p; }

  double distance(std::size_t i, std::size_t j) const {
    const Point_3& p = data_->points[i];
    const Point_3& q = data_->points[j];
    return std::sqrt(CGAL::to_double(CGAL::squared_distance(p, q)));
  }

  static void build(const Mesh& mesh, Data& d, const std::array<std::size_t, 4>* corners,
                    const std::vector<Point_2>* given = nullptr) {
    using DPoint_3 = Double_kernel::Point_3;
    using DPoint_2 = Double_kernel::Point_2;
    using Halfedge = typename Double_mesh::Halfedge_index;
    // The double copy, vertex i = the i-th of mesh.vertices().
    Double_mesh copy;
    std::vector<std::size_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
    for (auto v : mesh.vertices()) {
      index[std::size_t(v)] = d.points.size();
      d.points.push_back(mesh.point(v));
      const auto& p = mesh.point(v);
      copy.add_vertex(DPoint_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())));
    }
    for (auto f : mesh.faces()) {
      std::array<std::size_t, 3> t;
      int k = 0;
      for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) t[k++] = index[std::size_t(v)];
      d.triangles.push_back(t);
      copy.add_face(typename Double_mesh::Vertex_index(std::uint32_t(t[0])), typename Double_mesh::Vertex_index(std::uint32_t(t[1])),
                    typename Double_mesh::Vertex_index(std::uint32_t(t[2])));
    }
    const std::size_t n = d.points.size();

    // Boundary loops walking with the mesh on the left: against the border halfedges.
    std::vector<std::vector<Halfedge>> borders;
    {
      std::vector<bool> seen(copy.number_of_halfedges(), false);
      for (Halfedge h : copy.halfedges()) {
        if (!copy.is_border(h) || seen[std::size_t(h)]) continue;
        borders.emplace_back();
        d.loops.emplace_back();
        Halfedge g = h;
        do {
          seen[std::size_t(g)] = true;
          borders.back().push_back(g);
          d.loops.back().push_back(std::size_t(copy.target(g)));
          g = copy.prev(g);
        } while (g != h);
      }
    }
    // The outer loop: the one whose vector area, walked with the mesh on its left, points most
    // along the mesh's own (the holes' point against it when the loops nest seen along it);
    // the longest one when the mesh has no direction (a tube, whose loops' areas cancel).
    std::size_t outer = 0;
    {
      std::array<double, 3> normal = {0, 0, 0};
      double area = 0;
      for (auto f : copy.faces()) {
        const Halfedge h = copy.halfedge(f);
        const auto n = CGAL::cross_product(copy.point(copy.target(h)) - copy.point(copy.source(h)),
                                           copy.point(copy.target(copy.next(h))) - copy.point(copy.source(h)));
        for (int i = 0; i < 3; ++i) normal[i] += n[i] / 2;
        area += std::sqrt(n.squared_length()) / 2;
      }
      const bool directed = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]) > 1e-6 * area;
      double best = -HUGE_VAL;
      for (std::size_t l = 0; l < borders.size(); ++l) {
        double score = 0;
        const auto& o = copy.point(copy.target(borders[l][0]));
        for (Halfedge h : borders[l]) {
          if (!directed) {
            score += std::sqrt(CGAL::squared_distance(copy.point(copy.source(h)), copy.point(copy.target(h))));
            continue;
          }
          // The loop runs against its border halfedges: from target to source.
          const auto a = CGAL::cross_product(copy.point(copy.target(h)) - o, copy.point(copy.source(h)) - o);
          score += (a.x() * normal[0] + a.y() * normal[1] + a.z() * normal[2]) / 2;
        }
        if (score > best) { best = score; outer = l; }
      }
    }
    std::swap(d.loops[0], d.loops[outer]);
    std::swap(borders[0], borders[outer]);
    const Halfedge outer_border = borders[0][0];

    // Fill each hole by a fan from its centroid: the filled mesh is a disk, and positive
    // mean-value weights with a convex border give a one-to-one map (Floater's theorem).
    for (std::size_t l = 1; l < borders.size(); ++l) {
      double c[3] = {0, 0, 0};
      for (Halfedge h : borders[l]) {
        const auto& p = copy.point(copy.target(h));
        c[0] += p.x(); c[1] += p.y(); c[2] += p.z();
      }
      const double k = double(borders[l].size());
      const auto centre = copy.add_vertex(DPoint_3(c[0] / k, c[1] / k, c[2] / k));
      for (Halfedge h : borders[l])
        if (copy.add_face(copy.source(h), copy.target(h), centre) == Double_mesh::null_face())
          throw Sweep_error(Error_code::invalid_mesh, "triangle-mesh surface: could not fill hole " + std::to_string(l) +
                                                      " for the parameterization");
    }

    namespace SMP = CGAL::Surface_mesh_parameterization;
    using Solver = CGAL::Eigen_solver_traits<Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType, Eigen::COLAMDOrdering<int>>>;
    auto uv_pm = copy.add_property_map<typename Double_mesh::Vertex_index, DPoint_2>("v:uv", DPoint_2(0, 0)).first;
    SMP::Error_code status = SMP::OK;
    if (given) {
      for (std::size_t i = 0; i < n; ++i)
        uv_pm[typename Double_mesh::Vertex_index(std::uint32_t(i))] =
            DPoint_2(CGAL::to_double((*given)[i].x()), CGAL::to_double((*given)[i].y()));
    } else if (corners) {
      if (borders.size() != 1)
        throw Sweep_error(Error_code::invalid_mesh, "triangle-mesh surface: a square parameterization needs one boundary loop, not " +
                                                       std::to_string(borders.size()));
      std::array<typename Double_mesh::Vertex_index, 4> c;
      for (int k = 0; k < 4; ++k) {
        const std::size_t i = (*corners)[k];
        if (i >= n || std::find(d.loops[0].begin(), d.loops[0].end(), i) == d.loops[0].end())
          throw Sweep_error(Error_code::invalid_argument, "triangle-mesh surface: corner vertex " + std::to_string(i) +
                                                             " is not on the boundary");
        c[k] = typename Double_mesh::Vertex_index(std::uint32_t(i));
      }
      using Border = SMP::Square_border_arc_length_parameterizer_3<Double_mesh>;
      using Parameterizer = SMP::Mean_value_coordinates_parameterizer_3<Double_mesh, Border, Solver>;
      status = SMP::parameterize(copy, Parameterizer(Border(c[0], c[1], c[2], c[3])), outer_border, uv_pm);
    } else {
      using Parameterizer = SMP::Mean_value_coordinates_parameterizer_3<
          Double_mesh, SMP::Circular_border_arc_length_parameterizer_3<Double_mesh>, Solver>;
      status = SMP::parameterize(copy, Parameterizer(), outer_border, uv_pm);
    }
    if (status != SMP::OK)
      throw Sweep_error(Error_code::invalid_surface, std::string("triangle-mesh surface: the parameterization failed: ") +
                                                       SMP::get_error_message(status));

    d.uv_double.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const DPoint_2 p = uv_pm[typename Double_mesh::Vertex_index(std::uint32_t(i))];
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
        throw Sweep_error(Error_code::invalid_surface, "triangle-mesh surface: the parameterization of vertex " +
                                                         std::to_string(i) + " is not finite");
      d.uv_double[i] = {p.x(), p.y()};
    }
    // Faces counter-clockwise in (u,v): mirror u = 1 - u if the map came out clockwise.
    double area2 = 0;
    for (const auto& t : d.triangles) area2 += cross2(d.uv_double, t);
    if (area2 < 0)
      for (auto& p : d.uv_double) p[0] = 1 - p[0];
    for (const auto& p : d.uv_double) d.uv.emplace_back(FT(p[0]), FT(p[1]));
    for (std::size_t f = 0; f < d.triangles.size(); ++f) {
      const auto& t = d.triangles[f];
      if (CGAL::orientation(d.uv[t[0]], d.uv[t[1]], d.uv[t[2]]) != CGAL::COUNTERCLOCKWISE)
        throw Sweep_error(Error_code::invalid_surface, "triangle-mesh surface: triangle " + std::to_string(f) +
                                                         " folds in the parameterization (its (u,v) image is not "
                                                         "counter-clockwise); the mesh may have near-degenerate triangles");
    }

    double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
    for (const auto& p : d.uv_double)
      for (int i = 0; i < 2; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
    d.domain = {FT(lo[0]), FT(hi[0]), FT(lo[1]), FT(hi[1])};
    d.mirrored_domain = {FT(-hi[0]), FT(-lo[0]), FT(lo[1]), FT(hi[1])};
    d.extent = std::max(hi[0] - lo[0], hi[1] - lo[1]);

    d.cells = std::max<std::size_t>(1, std::size_t(std::sqrt(double(d.triangles.size()))));
    d.cell_size = d.extent / double(d.cells) * (1 + 1e-9);
    d.u0 = lo[0];
    d.v0 = lo[1];
    d.grid.assign(d.cells * d.cells, {});
    const double grow = d.tolerance * d.extent;
    for (std::size_t f = 0; f < d.triangles.size(); ++f) {
      double a[2] = {HUGE_VAL, HUGE_VAL}, b[2] = {-HUGE_VAL, -HUGE_VAL};
      for (std::size_t i : d.triangles[f])
        for (int c = 0; c < 2; ++c) a[c] = std::min(a[c], d.uv_double[i][c]), b[c] = std::max(b[c], d.uv_double[i][c]);
      const std::size_t i0 = cell(d, a[0] - grow, d.u0), i1 = cell(d, b[0] + grow, d.u0);
      const std::size_t j0 = cell(d, a[1] - grow, d.v0), j1 = cell(d, b[1] + grow, d.v0);
      for (std::size_t i = i0; i <= i1; ++i)
        for (std::size_t j = j0; j <= j1; ++j) d.grid[j * d.cells + i].push_back(f);
    }
  }

  static double cross2(const std::vector<std::array<double, 2>>& uv, const std::array<std::size_t, 3>& t) {
    const auto& a = uv[t[0]];
    const auto& b = uv[t[1]];
    const auto& c = uv[t[2]];
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  }
  static std::size_t cell(const Data& d, double x, double origin) {
    const double k = std::floor((x - origin) / d.cell_size);
    return k <= 0 ? 0 : std::min(std::size_t(k), d.cells - 1);
  }

  // The triangle holding (u,v) by exact orientation tests, else the nearest one within the
  // tolerance; barycentric co-ordinates in FT (exact for an exact FT).
  Location locate(const FT& user_u, const FT& v) const {
    const Data& d = *data_;
    const FT u = mirrored_ ? FT(-user_u) : user_u;
    const double ud = CGAL::to_double(u), vd = CGAL::to_double(v);
    const auto outside = [&]() -> Sweep_error {
      return Sweep_error(Error_code::invalid_surface,
                         "triangle-mesh surface: (u,v) = " + internal::uv_to_string(CGAL::to_double(user_u), vd) +
                             " lies outside the parameter domain (the image of the mesh)");
    };
    if (!std::isfinite(ud) || !std::isfinite(vd))
      throw Sweep_error(Error_code::invalid_surface, "triangle-mesh surface: (u,v) = " +
                                                       internal::uv_to_string(CGAL::to_double(user_u), vd) + " is not finite");
    const double grow = d.tolerance * d.extent;
    if (ud < d.u0 - grow || vd < d.v0 - grow || ud > d.u0 + d.extent + grow || vd > d.v0 + d.extent + grow) throw outside();
    const auto& candidates = d.grid[cell(d, vd, d.v0) * d.cells + cell(d, ud, d.u0)];
    const Point_2 x(u, v);
    std::size_t nearest = d.triangles.size();
    double nearest_distance = HUGE_VAL;
    for (std::size_t f : candidates) {
      const auto& t = d.triangles[f];
      const Point_2 &a = d.uv[t[0]], &b = d.uv[t[1]], &c = d.uv[t[2]];
      if (CGAL::orientation(a, b, x) != CGAL::CLOCKWISE && CGAL::orientation(b, c, x) != CGAL::CLOCKWISE &&
          CGAL::orientation(c, a, x) != CGAL::CLOCKWISE)
        return barycentric(f, x);
      const double dist = distance_to_triangle(f, ud, vd);
      if (dist < nearest_distance) { nearest_distance = dist; nearest = f; }
    }
    if (nearest == d.triangles.size() || nearest_distance > grow) throw outside();
    return barycentric(nearest, x);
  }

  Location barycentric(std::size_t f, const Point_2& x) const {
    const auto& t = data_->triangles[f];
    const Point_2 &a = data_->uv[t[0]], &b = data_->uv[t[1]], &c = data_->uv[t[2]];
    const FT e1x = b.x() - a.x(), e1y = b.y() - a.y(), e2x = c.x() - a.x(), e2y = c.y() - a.y();
    const FT xx = x.x() - a.x(), xy = x.y() - a.y();
    const FT det = e1x * e2y - e1y * e2x;
    // Same expressions as det at the corners, so a vertex gets exactly (1,0,0) and the like.
    const FT b1 = (xx * e2y - xy * e2x) / det;
    const FT b2 = (e1x * xy - e1y * xx) / det;
    const FT b0 = FT(1) - b1 - b2;
    return Location{f, {b0, b1, b2}};
  }

  double distance_to_triangle(std::size_t f, double u, double v) const {
    const auto& t = data_->triangles[f];
    double best = HUGE_VAL;
    for (int k = 0; k < 3; ++k) {
      const auto& p = data_->uv_double[t[k]];
      const auto& q = data_->uv_double[t[(k + 1) % 3]];
      const double ex = q[0] - p[0], ey = q[1] - p[1];
      const double s = std::clamp(((u - p[0]) * ex + (v - p[1]) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
      best = std::min(best, std::hypot(u - p[0] - s * ex, v - p[1] - s * ey));
    }
    return best;
  }

  // d phi / du (which = 0) or d phi / dv (which = 1) on triangle f, in the user's (u,v).
  Vector_3 derivative(std::size_t f, int which) const {
    const auto& t = data_->triangles[f];
    const Point_2 &a = data_->uv[t[0]], &b = data_->uv[t[1]], &c = data_->uv[t[2]];
    const FT e1x = b.x() - a.x(), e1y = b.y() - a.y(), e2x = c.x() - a.x(), e2y = c.y() - a.y();
    const FT det = e1x * e2y - e1y * e2x;
    const Vector_3 p1 = data_->points[t[1]] - data_->points[t[0]];
    const Vector_3 p2 = data_->points[t[2]] - data_->points[t[0]];
    if (which == 0) {
      const Vector_3 g = (e2y / det) * p1 - (e1y / det) * p2;
      return mirrored_ ? -g : g;
    }
    return (e1x / det) * p2 - (e2x / det) * p1;
  }

  std::shared_ptr<Data> data_;
  bool mirrored_ = false;
};

} // namespace Sweep_mesher_3

#endif
