// SPDX-License-Identifier: GPL-3.0-or-later
// The Brep_view of a closed triangle mesh, the second model of the view beside OpenCASCADE's:
// faces from CGAL's segmentation by sharp edges, vertices where three faces meet or a feature
// curve turns sharply, edges as the feature polylines between them, a seam cut along the
// shortest path across every curved face with two loops (a cylinder's side; a domed ring only
// when not asked to stay a cap), and per face its own triangle submesh with the submesh vertex
// of every sample of every coedge.
#ifndef SWEEP_MESHER_3_TRIANGLE_MESH_BREP_H
#define SWEEP_MESHER_3_TRIANGLE_MESH_BREP_H

#include <Sweep_mesher_3/Brep_view.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <queue>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace Sweep_mesher_3 {

using Triangle_solid_kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle_solid_mesh = CGAL::Surface_mesh<Triangle_solid_kernel::Point_3>;

struct Triangle_brep_options {
  // Edges whose two triangles' normals differ by more than this (degrees) bound faces; a
  // feature curve turning by more than it at a vertex has a corner there. 40: a hexagonal
  // prism's 60-degree edges are sharp, a cylinder of ten or more segments is one smooth face.
  double feature_angle = 40;
  // Curved faces with two nested loops (Triangle_brep_model::annular) left whole, as caps with
  // a hole, instead of cut by a seam like a linking face.
  std::vector<std::size_t> uncut_faces;
};

// A segmented triangle mesh: the view, and per view face its triangles as a submesh whose
// vertex numbers (in the order of submesh.vertices()) the coedges' samples refer to.
struct Triangle_brep_model {
  struct Face_part {
    Triangle_solid_mesh submesh;
    // Per loop, per coedge: the submesh vertex at each sample of the coedge's edge, in the
    // edge's direction (a seam's two coedges name the two copies of its vertices).
    std::vector<std::vector<std::vector<std::size_t>>> coedge_vertices;
  };
  Brep_view view;
  std::vector<Face_part> faces;
  Triangle_solid_mesh mesh;  // the input, outward oriented
  std::size_t seams = 0;     // faces cut by a seam
  // The curved faces with two loops of which one lies inside the other seen along the face's
  // normal (a cone's frustum, a domed ring): a linking face or a cap with a hole, which only the
  // sweep tells; cut by a seam unless in Triangle_brep_options::uncut_faces.
  std::vector<std::size_t> annular;
};

namespace internal {

inline std::string point_to_string(const Triangle_solid_kernel::Point_3& p) {
  std::ostringstream o;
  o << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return o.str();
}

// Refuses what the segmentation and the sweep cannot take, naming it and where.
inline void check_closed_triangle_mesh(const Triangle_solid_mesh& mesh) {
  using Mesh = Triangle_solid_mesh;
  const auto fail = [](const std::string& m) { throw Sweep_error(Error_code::invalid_mesh, "triangle solid: " + m); };
  const auto vertex = [&](Mesh::Vertex_index v) { return "vertex " + std::to_string(std::size_t(v)) + " " + point_to_string(mesh.point(v)); };
  if (mesh.number_of_faces() == 0) fail("the mesh has no triangles");
  // Surface_mesh::remove_face() without the Euler operations leaves halfedges on a removed face.
  if (!CGAL::is_valid_polygon_mesh(mesh))
    fail("the mesh is not a valid halfedge structure (CGAL::is_valid_polygon_mesh fails): edit it with CGAL::Euler operations");
  for (auto f : mesh.faces())
    if (mesh.degree(f) != 3)
      fail("face " + std::to_string(std::size_t(f)) + " has " + std::to_string(mesh.degree(f)) + " vertices; only triangles are accepted");
  for (auto h : mesh.halfedges())
    if (mesh.is_border(h))
      fail("the surface is open: the edge from " + vertex(mesh.source(h)) + " to " + vertex(mesh.target(h)) +
           " bounds one triangle only; a solid needs a closed surface");
  for (auto v : mesh.vertices()) {
    if (mesh.is_isolated(v)) fail(vertex(v) + " belongs to no triangle");
    if (CGAL::Polygon_mesh_processing::is_non_manifold_vertex(v, mesh))
      fail("the surface is non-manifold at " + vertex(v) + ": the triangles around it form several fans");
  }
  for (auto f : mesh.faces()) {
    const auto h = mesh.halfedge(f);
    if (CGAL::collinear(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)), mesh.point(mesh.target(mesh.next(h)))))
      fail("triangle " + std::to_string(std::size_t(f)) + " at " + point_to_string(mesh.point(mesh.source(h))) + " is degenerate");
  }
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> crossing;
  CGAL::Polygon_mesh_processing::self_intersections(mesh, std::back_inserter(crossing));
  if (!crossing.empty()) {
    const auto [f, g] = crossing.front();
    fail("the surface intersects itself: triangles " + std::to_string(std::size_t(f)) + " (at " +
         point_to_string(mesh.point(mesh.source(mesh.halfedge(f)))) + ") and " + std::to_string(std::size_t(g)) + " (at " +
         point_to_string(mesh.point(mesh.source(mesh.halfedge(g)))) + ") cross (" + std::to_string(crossing.size()) +
         " pairs in all)");
  }
}

// Per triangle, the number of its connected component (by shared edges), numbered in the order
// of their first triangles; and how many there are.
inline std::pair<std::vector<std::size_t>, std::size_t> triangle_mesh_components(const Triangle_solid_mesh& mesh) {
  using Mesh = Triangle_solid_mesh;
  std::vector<std::size_t> component(mesh.number_of_faces(), std::size_t(-1));
  std::size_t components = 0;
  for (auto f : mesh.faces()) {
    if (component[std::size_t(f)] != std::size_t(-1)) continue;
    std::vector<Mesh::Face_index> stack{f};
    component[std::size_t(f)] = components;
    while (!stack.empty()) {
      const auto g = stack.back();
      stack.pop_back();
      for (auto h : CGAL::halfedges_around_face(mesh.halfedge(g), mesh)) {
        const auto o = mesh.face(mesh.opposite(h));
        if (component[std::size_t(o)] == std::size_t(-1)) { component[std::size_t(o)] = components; stack.push_back(o); }
      }
    }
    ++components;
  }
  return {std::move(component), components};
}

inline double corner_angle(const Triangle_solid_kernel::Point_3& at, const Triangle_solid_kernel::Point_3& a,
                           const Triangle_solid_kernel::Point_3& b) {
  const auto u = a - at, w = b - at;
  return std::atan2(std::sqrt(CGAL::cross_product(u, w).squared_length()), u * w);
}

} // namespace internal

// Segments `input` (closed, manifold, consistently oriented, without self-intersections: else
// Sweep_error(invalid_mesh) naming the vertex or triangles) into the view of one solid.
inline Triangle_brep_model make_triangle_brep(const Triangle_solid_mesh& input, const Triangle_brep_options& options = {}) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Mesh = Triangle_solid_mesh;
  using Vertex = Mesh::Vertex_index;
  using Halfedge = Mesh::Halfedge_index;
  using Face = Mesh::Face_index;
  using Point = Triangle_solid_kernel::Point_3;
  if (!(options.feature_angle > 0 && options.feature_angle < 180))
    throw Sweep_error(Error_code::invalid_argument, "the feature angle must lie in (0, 180) degrees");
  Triangle_brep_model model;
  Mesh& mesh = model.mesh;
  mesh = input;
  // What PMP::triangulate_faces and other editing leave removed; the numbers in messages are
  // those of the mesh without them.
  mesh.collect_garbage();
  internal::check_closed_triangle_mesh(mesh);
  const std::size_t components = internal::triangle_mesh_components(mesh).second;
  if (components > 1)
    throw Sweep_error(Error_code::invalid_mesh, "triangle solid: the surface has " + std::to_string(components) +
                                                    " connected components; make_triangle_brep takes one solid "
                                                    "(mesh_triangle_mesh_solid meshes each component as its own)");
  if (PMP::volume(mesh) < 0) PMP::reverse_face_orientations(mesh);  // normals out of the solid

  auto feature_map = mesh.add_property_map<Mesh::Edge_index, bool>("e:sweep_feature", false).first;
  auto patch_map = mesh.add_property_map<Face, std::size_t>("f:sweep_patch", 0).first;
  const std::size_t patches = PMP::sharp_edges_segmentation(mesh, options.feature_angle, feature_map, patch_map,
                                                                  CGAL::parameters::first_index(0));
  if (patches < 2) {
    std::ostringstream m;
    m << "solid 0 is one smooth face (no edge is sharper than the feature angle of " << options.feature_angle
      << " degrees); a sweep needs a source, a target and at least one linking face";
    throw Sweep_error(Error_code::not_sweepable, m.str());
  }
  const auto patch = [&](Halfedge h) { return patch_map[mesh.face(h)]; };
  // A feature edge separates two faces; a sharp edge inside one face (a crease that closes no
  // region) is not one.
  const auto feature = [&](Halfedge h) { return patch(h) != patch(mesh.opposite(h)); };
  const auto to_array = [](const Point& p) { return Brep_view::Point{p.x(), p.y(), p.z()}; };
  const std::size_t nv = mesh.number_of_vertices();

  // Corners: three or more feature edges, or a sharp turn of one feature curve.
  std::vector<bool> is_vertex(nv, false);
  const double turn_limit = options.feature_angle * 3.14159265358979323846 / 180;
  for (Vertex v : mesh.vertices()) {
    std::vector<Vertex> ends;
    for (Halfedge h : CGAL::halfedges_around_target(v, mesh))
      if (feature(h)) ends.push_back(mesh.source(h));
    if (ends.size() >= 3) is_vertex[std::size_t(v)] = true;
    else if (ends.size() == 2) {
      const auto a = mesh.point(v) - mesh.point(ends[0]), b = mesh.point(ends[1]) - mesh.point(v);
      if (std::atan2(std::sqrt(CGAL::cross_product(a, b).squared_length()), a * b) > turn_limit) is_vertex[std::size_t(v)] = true;
    }
  }

  // Each patch's loops: cycles of the halfedges on its boundary (patch on their left, seen
  // from outside), the next one found by turning about the target.
  std::vector<std::vector<std::vector<Halfedge>>> loops(patches);
  {
    std::vector<bool> seen(mesh.number_of_halfedges(), false);
    for (Halfedge h : mesh.halfedges()) {
      if (!feature(h) || seen[std::size_t(h)]) continue;
      std::vector<Halfedge> cycle;
      Halfedge g = h;
      do {
        seen[std::size_t(g)] = true;
        cycle.push_back(g);
        Halfedge n = mesh.next(g);
        while (!feature(n)) n = mesh.next(mesh.opposite(n));
        g = n;
      } while (g != h && cycle.size() <= mesh.number_of_halfedges());
      loops[patch(h)].push_back(std::move(cycle));
    }
  }

  // Planarity, area, centroid and area-weighted normal per patch.
  std::vector<double> area(patches, 0);
  std::vector<std::array<double, 3>> centroid(patches, {0, 0, 0}), normal(patches, {0, 0, 0});
  for (Face f : mesh.faces()) {
    const Halfedge h = mesh.halfedge(f);
    const Point &a = mesh.point(mesh.source(h)), &b = mesh.point(mesh.target(h)), &c = mesh.point(mesh.target(mesh.next(h)));
    const auto n = CGAL::cross_product(b - a, c - a);
    const double A = std::sqrt(n.squared_length()) / 2;
    const std::size_t p = patch_map[f];
    area[p] += A;
    for (int i = 0; i < 3; ++i) {
      centroid[p][i] += A * (a[i] + b[i] + c[i]) / 3;
      normal[p][i] += n[i] / 2;
    }
  }
  const auto box = CGAL::Polygon_mesh_processing::bbox(mesh);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  std::vector<bool> planar(patches, true), directed(patches, true);  // directed: a normal of its own
  for (std::size_t p = 0; p < patches; ++p) {
    for (int i = 0; i < 3; ++i) centroid[p][i] /= area[p];
    const double len = std::sqrt(normal[p][0] * normal[p][0] + normal[p][1] * normal[p][1] + normal[p][2] * normal[p][2]);
    if (!(len > 1e-6 * area[p])) planar[p] = directed[p] = false;
    else
      for (int i = 0; i < 3; ++i) normal[p][i] /= len;
  }
  for (Vertex v : mesh.vertices())
    for (Halfedge h : CGAL::halfedges_around_target(v, mesh)) {
      const std::size_t p = patch(h);
      if (!planar[p]) continue;
      const Point& q = mesh.point(v);
      const double d = (q.x() - centroid[p][0]) * normal[p][0] + (q.y() - centroid[p][1]) * normal[p][1] +
                       (q.z() - centroid[p][2]) * normal[p][2];
      if (std::abs(d) > 1e-6 * diagonal) planar[p] = false;
    }

  // Seams: a curved patch with two loops wraps around (or is a ring left whole on request);
  // cut it along the shortest path of its inner edges from one loop to the other, from and to
  // vertices already chosen if any.
  std::vector<std::vector<Halfedge>> seam_of(patches);  // the path's halfedges, loop 0 to loop 1
  std::vector<bool> on_seam_edge(mesh.number_of_edges(), false);
  for (std::size_t p = 0; p < patches; ++p) {
    if (planar[p] || loops[p].size() != 2) continue;
    if (directed[p]) {
      std::array<double, 2> along{0, 0};
      for (int l = 0; l < 2; ++l) {
        const Point& o = mesh.point(mesh.source(loops[p][std::size_t(l)][0]));
        for (Halfedge h : loops[p][std::size_t(l)]) {
          const auto a = CGAL::cross_product(mesh.point(mesh.source(h)) - o, mesh.point(mesh.target(h)) - o);
          along[std::size_t(l)] += a.x() * normal[p][0] + a.y() * normal[p][1] + a.z() * normal[p][2];
        }
      }
      if ((along[0] > 0) != (along[1] > 0)) {  // the inner loop turns the other way seen along the normal
        model.annular.push_back(p);
        if (std::find(options.uncut_faces.begin(), options.uncut_faces.end(), p) != options.uncut_faces.end()) continue;
      }
    }
    std::vector<int> loop_of(nv, -1);
    for (int l = 0; l < 2; ++l)
      for (Halfedge h : loops[p][std::size_t(l)]) loop_of[std::size_t(mesh.source(h))] = l;
    const auto chosen_on = [&](int l) {
      std::vector<Vertex> c;
      for (Halfedge h : loops[p][std::size_t(l)])
        if (is_vertex[std::size_t(mesh.source(h))]) c.push_back(mesh.source(h));
      if (c.empty())
        for (Halfedge h : loops[p][std::size_t(l)]) c.push_back(mesh.source(h));
      return c;
    };
    std::vector<double> distance(nv, HUGE_VAL);
    std::vector<Halfedge> reached_by(nv, Mesh::null_halfedge());
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (Vertex v : chosen_on(0)) { distance[std::size_t(v)] = 0; queue.push({0, std::size_t(v)}); }
    std::vector<bool> goal(nv, false);
    for (Vertex v : chosen_on(1)) goal[std::size_t(v)] = true;
    std::size_t end = nv;
    while (!queue.empty()) {
      const auto [d, i] = queue.top();
      queue.pop();
      if (d > distance[i]) continue;
      if (goal[i]) { end = i; break; }
      if (loop_of[i] != -1 && reached_by[i] != Mesh::null_halfedge()) continue;  // a path touches a loop only at its ends
      for (Halfedge h : CGAL::halfedges_around_source(Vertex(Mesh::size_type(i)), mesh)) {
        if (patch(h) != p || patch(mesh.opposite(h)) != p) continue;
        const std::size_t j = std::size_t(mesh.target(h));
        if (loop_of[j] == 0) continue;
        const double e = d + std::sqrt(CGAL::squared_distance(mesh.point(mesh.source(h)), mesh.point(mesh.target(h))));
        if (e < distance[j]) { distance[j] = e; reached_by[j] = h; queue.push({e, j}); }
      }
    }
    if (end == nv)
      throw Sweep_error(Error_code::invalid_mesh, "triangle solid: face " + std::to_string(p) +
                                                      " wraps around, but no path of its inner edges joins its two loops to cut a seam");
    for (std::size_t i = end; reached_by[i] != Mesh::null_halfedge(); i = std::size_t(mesh.source(reached_by[i])))
      seam_of[p].push_back(reached_by[i]);
    std::reverse(seam_of[p].begin(), seam_of[p].end());
    for (Halfedge h : seam_of[p]) on_seam_edge[std::size_t(mesh.edge(h))] = true;
    is_vertex[std::size_t(mesh.source(seam_of[p].front()))] = true;
    is_vertex[std::size_t(mesh.target(seam_of[p].back()))] = true;
    ++model.seams;
  }
  for (std::size_t f : options.uncut_faces)
    if (std::find(model.annular.begin(), model.annular.end(), f) == model.annular.end())
      throw Sweep_error(Error_code::invalid_argument, "face " + std::to_string(f) +
                                                          " is not a curved face with two nested loops; only those can be left uncut");

  Brep_view& view = model.view;
  std::vector<std::size_t> view_vertex(nv, std::size_t(-1));
  const auto vertex_of = [&](Vertex v) {
    std::size_t& i = view_vertex[std::size_t(v)];
    if (i == std::size_t(-1)) {
      i = view.vertices.size();
      view.vertices.push_back({to_array(mesh.point(v))});
    }
    return i;
  };
  // Edges: each feature curve walked from a vertex to the next; a closed curve with no vertex
  // gets one at its lowest-numbered mesh vertex. edge_of[h]: the edge and whether h runs along it.
  std::vector<std::pair<std::size_t, bool>> edge_of(mesh.number_of_halfedges(), {std::size_t(-1), false});
  std::vector<std::vector<Vertex>> edge_vertices;  // mesh vertices along each edge
  const auto next_on_curve = [&](Halfedge h) {  // the feature halfedge after h along its curve
    for (Halfedge g : CGAL::halfedges_around_source(mesh.target(h), mesh))
      if (feature(g) && mesh.edge(g) != mesh.edge(h)) return g;
    return Mesh::null_halfedge();
  };
  const auto walk = [&](Halfedge h) {
    const std::size_t e = view.edges.size();
    Brep_view::Edge edge;
    edge.source = vertex_of(mesh.source(h));
    std::vector<Vertex> along{mesh.source(h)};
    while (true) {
      edge_of[std::size_t(h)] = {e, true};
      edge_of[std::size_t(mesh.opposite(h))] = {e, false};
      along.push_back(mesh.target(h));
      if (is_vertex[std::size_t(mesh.target(h))]) break;
      h = next_on_curve(h);
    }
    edge.target = vertex_of(along.back());
    for (Vertex v : along) edge.samples.push_back(to_array(mesh.point(v)));
    for (std::size_t k = 1; k < along.size(); ++k)
      edge.length += std::sqrt(CGAL::squared_distance(mesh.point(along[k - 1]), mesh.point(along[k])));
    view.edges.push_back(std::move(edge));
    edge_vertices.push_back(std::move(along));
  };
  for (Vertex v : mesh.vertices())
    if (is_vertex[std::size_t(v)])
      for (Halfedge h : CGAL::halfedges_around_source(v, mesh))
        if (feature(h) && edge_of[std::size_t(h)].first == std::size_t(-1)) walk(h);
  for (Vertex v : mesh.vertices())
    for (Halfedge h : CGAL::halfedges_around_source(v, mesh))
      if (feature(h) && edge_of[std::size_t(h)].first == std::size_t(-1)) {
        is_vertex[std::size_t(v)] = true;
        walk(h);
      }
  std::vector<std::size_t> seam_edge(patches, std::size_t(-1));
  for (std::size_t p = 0; p < patches; ++p) {
    if (seam_of[p].empty()) continue;
    seam_edge[p] = view.edges.size();
    Brep_view::Edge edge;
    edge.source = vertex_of(mesh.source(seam_of[p].front()));
    edge.target = vertex_of(mesh.target(seam_of[p].back()));
    edge.samples.push_back(to_array(mesh.point(mesh.source(seam_of[p].front()))));
    for (Halfedge h : seam_of[p]) {
      edge.samples.push_back(to_array(mesh.point(mesh.target(h))));
      edge.length += std::sqrt(CGAL::squared_distance(mesh.point(mesh.source(h)), mesh.point(mesh.target(h))));
    }
    view.edges.push_back(std::move(edge));
  }

  // Faces.
  Brep_view::Solid solid;
  model.faces.resize(patches);
  view.faces.resize(patches);
  for (std::size_t p = 0; p < patches; ++p) {
    Brep_view::Face& face = view.faces[p];
    Triangle_brep_model::Face_part& part = model.faces[p];
    face.id = p;
    face.planar = planar[p];
    face.surface_type = planar[p] ? "plane" : "curved";
    face.area = area[p];
    face.centroid = {centroid[p][0], centroid[p][1], centroid[p][2]};
    solid.faces.push_back(p);

    // The submesh: one copy of each vertex, two of a seam's; at a seam vertex a triangle takes
    // the copy of its side, found by turning about the vertex from the seam's own triangles.
    std::map<std::pair<std::size_t, Face>, int> side;  // (seam vertex, triangle) -> 0 left, 1 right
    if (!seam_of[p].empty()) {
      std::vector<Vertex> seam_vertices{mesh.source(seam_of[p].front())};
      for (Halfedge h : seam_of[p]) {
        seam_vertices.push_back(mesh.target(h));
        for (Vertex v : {mesh.source(h), mesh.target(h)}) {
          side[{std::size_t(v), mesh.face(h)}] = 0;
          side[{std::size_t(v), mesh.face(mesh.opposite(h))}] = 1;
        }
      }
      for (Vertex v : seam_vertices)
        for (bool changed = true; changed;) {
          changed = false;
          for (Halfedge h : CGAL::halfedges_around_target(v, mesh)) {
            if (patch(h) != p || patch(mesh.opposite(h)) != p || on_seam_edge[std::size_t(mesh.edge(h))]) continue;
            const auto a = side.find({std::size_t(v), mesh.face(h)}), b = side.find({std::size_t(v), mesh.face(mesh.opposite(h))});
            if (a != side.end() && b == side.end()) { side[{std::size_t(v), mesh.face(mesh.opposite(h))}] = a->second; changed = true; }
            if (a == side.end() && b != side.end()) { side[{std::size_t(v), mesh.face(h)}] = b->second; changed = true; }
          }
        }
    }
    std::map<std::pair<std::size_t, int>, std::size_t> copy;  // (mesh vertex, side) -> submesh vertex
    const auto sub_vertex = [&](Vertex v, Face f) {
      const auto s = side.find({std::size_t(v), f});
      const std::pair<std::size_t, int> key{std::size_t(v), s == side.end() ? 0 : s->second};
      const auto it = copy.find(key);
      if (it != copy.end()) return it->second;
      const std::size_t i = std::size_t(part.submesh.add_vertex(mesh.point(v)));
      copy.emplace(key, i);
      return i;
    };
    for (Face f : mesh.faces()) {
      if (patch_map[f] != p) continue;
      std::array<Vertex, 3> t;
      int k = 0;
      for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) t[k++] = Vertex(Mesh::size_type(sub_vertex(v, f)));
      if (part.submesh.add_face(t[0], t[1], t[2]) == Mesh::null_face())
        throw Sweep_error(Error_code::invalid_mesh, "triangle solid: face " + std::to_string(p) +
                                                        " is not a disk with holes (its triangles pinch at " +
                                                        internal::point_to_string(mesh.point(mesh.source(mesh.halfedge(f)))) + ")");
    }

    // Loops as coedges, each starting at a vertex; the cut patch's two loops and its seam as one.
    const auto as_coedges = [&](std::vector<Halfedge> cycle, std::size_t start_vertex,
                                std::vector<Brep_view::Coedge>& coedges, std::vector<std::vector<std::size_t>>& vertices) {
      std::size_t first = cycle.size();
      for (std::size_t i = 0; i < cycle.size(); ++i)
        if (start_vertex == std::size_t(-1) ? is_vertex[std::size_t(mesh.source(cycle[i]))]
                                            : std::size_t(mesh.source(cycle[i])) == start_vertex) { first = i; break; }
      std::rotate(cycle.begin(), cycle.begin() + std::ptrdiff_t(first), cycle.end());
      for (std::size_t i = 0; i < cycle.size();) {
        const auto [e, along] = edge_of[std::size_t(cycle[i])];
        std::size_t j = i;
        std::vector<std::size_t> subs{sub_vertex(mesh.source(cycle[i]), mesh.face(cycle[i]))};
        for (; j < cycle.size() && edge_of[std::size_t(cycle[j])].first == e; ++j)
          subs.push_back(sub_vertex(mesh.target(cycle[j]), mesh.face(cycle[j])));
        if (!along) std::reverse(subs.begin(), subs.end());
        coedges.push_back({e, !along, 0});
        vertices.push_back(std::move(subs));
        i = j;
      }
    };
    if (seam_of[p].empty()) {
      for (const auto& cycle : loops[p]) {
        face.loops.emplace_back();
        part.coedge_vertices.emplace_back();
        as_coedges(cycle, std::size_t(-1), face.loops.back().coedges, part.coedge_vertices.back());
      }
      // The outer loop: the one whose vector area points most along the face's, as
      // Triangle_mesh_surface_3 chooses it (the holes' point against it when the loops nest
      // seen along it); the longest when the face has no direction.
      if (face.loops.size() > 1) {
        std::size_t outer = 0;
        double best = -HUGE_VAL;
        for (std::size_t l = 0; l < loops[p].size(); ++l) {
          CGAL::Vector_3<Triangle_solid_kernel> a(0, 0, 0);
          double length = 0;
          const Point& o = mesh.point(mesh.source(loops[p][l][0]));
          for (Halfedge h : loops[p][l]) {
            a = a + CGAL::cross_product(mesh.point(mesh.source(h)) - o, mesh.point(mesh.target(h)) - o);
            length += std::sqrt(CGAL::squared_distance(mesh.point(mesh.source(h)), mesh.point(mesh.target(h))));
          }
          const double along = directed[p] ? a.x() * normal[p][0] + a.y() * normal[p][1] + a.z() * normal[p][2] : length;
          if (along > best) { best = along; outer = l; }
        }
        std::swap(face.loops[0], face.loops[outer]);
        std::swap(part.coedge_vertices[0], part.coedge_vertices[outer]);
      }
    } else {
      const Vertex s = mesh.source(seam_of[p].front()), t = mesh.target(seam_of[p].back());
      const std::size_t a = std::find_if(loops[p][0].begin(), loops[p][0].end(), [&](Halfedge h) { return mesh.source(h) == s; }) !=
                                    loops[p][0].end() ? 0 : 1;
      face.loops.emplace_back();
      part.coedge_vertices.emplace_back();
      auto& coedges = face.loops[0].coedges;
      auto& vertices = part.coedge_vertices[0];
      as_coedges(loops[p][a], std::size_t(s), coedges, vertices);
      std::vector<std::size_t> up{sub_vertex(s, mesh.face(seam_of[p].front()))}, down{sub_vertex(s, mesh.face(mesh.opposite(seam_of[p].front())))};
      for (Halfedge h : seam_of[p]) {
        up.push_back(sub_vertex(mesh.target(h), mesh.face(h)));
        down.push_back(sub_vertex(mesh.target(h), mesh.face(mesh.opposite(h))));
      }
      coedges.push_back({seam_edge[p], false, 0});
      vertices.push_back(up);
      as_coedges(loops[p][1 - a], std::size_t(t), coedges, vertices);
      coedges.push_back({seam_edge[p], true, 0});
      vertices.push_back(down);
    }

    // Interior angles: the sum of the submesh's triangle angles at the coedge's first vertex.
    std::vector<double> angle_sum(part.submesh.number_of_vertices(), 0);
    for (auto f : part.submesh.faces()) {
      const auto h = part.submesh.halfedge(f);
      const auto hs = {h, part.submesh.next(h), part.submesh.prev(h)};
      for (auto g : hs)
        angle_sum[std::size_t(part.submesh.target(g))] +=
            internal::corner_angle(part.submesh.point(part.submesh.target(g)), part.submesh.point(part.submesh.source(g)),
                                   part.submesh.point(part.submesh.target(part.submesh.next(g))));
    }
    for (std::size_t l = 0; l < face.loops.size(); ++l)
      for (std::size_t c = 0; c < face.loops[l].coedges.size(); ++c) {
        const auto& subs = part.coedge_vertices[l][c];
        face.loops[l].coedges[c].angle = angle_sum[face.loops[l].coedges[c].reversed ? subs.back() : subs.front()];
      }
  }
  view.solids.push_back(solid);
  check_brep_view(view);
  return model;
}

} // namespace Sweep_mesher_3

#endif
