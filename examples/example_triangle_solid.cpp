// SPDX-License-Identifier: GPL-3.0-or-later
// A CGAL application's closed Surface_mesh meshed with hexahedra: an L-shaped extrusion built
// as triangles, its sweep found automatically (source, target, linking faces), the report
// printed and the mesh written with one boundary group per face of the segmentation.
#include <Sweep_mesher_3/IO/write_hex_mesh.h>
#include <Sweep_mesher_3/mesh_triangle_solid.h>

#include <CGAL/Polygon_mesh_processing/extrude.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <iostream>

namespace SM = Sweep_mesher_3;
namespace PMP = CGAL::Polygon_mesh_processing;

int main() {
  // Any closed, outward- or inward-oriented triangle mesh will do; here an L extruded by 1.
  SM::Triangle_solid_mesh ell, part;
  std::vector<SM::Triangle_solid_mesh::Vertex_index> corners;
  for (auto [x, y] : {std::pair{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}})
    corners.push_back(ell.add_vertex(SM::Triangle_solid_kernel::Point_3(x, y, 0)));
  ell.add_face(corners);
  PMP::triangulate_faces(ell);
  PMP::extrude_mesh(ell, part, SM::Triangle_solid_kernel::Vector_3(0, 0, 1));

  SM::Triangle_solid_options options;
  options.element_size = 0.25;  // 0: a twentieth of the bounding-box diagonal
  options.feature_angle = 40;   // edges sharper than this (degrees) bound the faces
  try {
    SM::Cad_mesh_result r = SM::mesh_triangle_mesh_solid(part, options);
    std::cout << SM::to_text(r);
    SM::write_hex_mesh("triangle_solid.vtu", r.mesh);  // groups face_0, face_1, ...
    return r.quality.inverted == 0 ? 0 : 1;
  } catch (const SM::Sweep_error& e) {  // not closed, self-intersecting, not sweepable, ...
    std::cerr << e.what() << "\n";
    return 1;
  }
}
